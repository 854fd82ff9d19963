// Scene files: YAML (through yaml-cpp) read into the plain SceneDef, every problem reported with the file, line
// and column where it was written. scenes/README.md documents the schema.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/located_error.h"
#include "robot/model/model.h"
#include "scenes/scene_def.h"

namespace scenes {

/// A bad scene: one line "FILE:LINE:COLUMN: message" (1-based line and column), or "FILE: message" for a
/// problem with the file as a whole (missing, too large, not a regular file). Tools map it to exit code 2.
class SceneError : public io::LocatedError {
 public:
  using io::LocatedError::LocatedError;
  /// "SOURCE:LINE:COLUMN: ELEMENT: message" (ELEMENT: the key at fault, if named), or "SOURCE: message" when `at`
  /// has no line; location() holds them as fields.
  SceneError(const std::string& source, SourceMark at, const std::string& message, const std::string& element = "")
      : io::LocatedError(io::Location{source, at.line, at.line > 0 ? at.column : 0, element}, message) {}
};

/// The largest scene file accepted, bytes (16 MiB).
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t{16} << 20;
/// The most YAML nodes (scalars, sequences, mappings) one scene may hold; a real scene holds a few thousand.
inline constexpr long kMaxSceneNodes = 200000;

/// Parses a scene file; relative paths in it (a URDF robot) are resolved against the file's folder. The scene's
/// name defaults to the file's stem. The path is checked before it is opened: it must be a regular file (a
/// FIFO or device is refused, never read) of at most kMaxSceneFileBytes.
/// @throws SceneError naming the file, and the line and column of the value at fault.
/// `text`, if given, receives the file's bytes (for a fingerprint of the inputs), so that the file is read once.
SceneDef loadSceneFile(const std::string& path, std::string* text = nullptr);

/// Parses scene text; `source` names it in errors and gives the default name (its stem; "<built-in>" for the
/// built-in scene), `base_dir` resolves relative paths. Checks everything that does not need the robot model:
/// keys, types, sequence lengths, finite numbers, positive timestep, masses and sizes, non-negative friction,
/// required keys, unique names, exactly one mode per case, strictly increasing waypoint times, enumerations,
/// that a URDF file exists. @throws SceneError "SOURCE:LINE:COLUMN: message".
SceneDef loadSceneString(const std::string& yaml, const std::string& source, const std::string& base_dir);

/// Checks a scene against its loaded robot: the number of joint values of every configuration (q, start,
/// waypoints, qvel: "expected 3 joint values, got 2"), finite values within the joint limits, and that every
/// link of output.links exists. @throws SceneError at the value at fault (scene.source, its SourceMark).
void checkSceneAgainstModel(const SceneDef& scene, const robot::Model& model);

/// The q index of the movable joint named `joint` in `model`, or -1 (a drive's joint in `robot.drives`).
int driveIndex(const robot::Model& model, const std::string& joint);

}  // namespace scenes
