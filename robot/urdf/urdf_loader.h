// Loading URDF robot descriptions (through urdfdom) into the immutable robot::Model.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/urdf/resource_path.h"

namespace robot {

/// A problem the loader worked around: the robot is built with the fallback the message states.
struct UrdfWarning {
  int line = 0;                  ///< line of the element at fault; 0 when none is known
  std::string message;           ///< what was found and the fallback taken
  bool changes_physics = false;  ///< the fallback changes the simulated dynamics (a clamped inertia)
};

/// How a robot file is read.
struct UrdfLoadOptions {
  std::size_t max_bytes = 64u << 20;  ///< largest file accepted, bytes
  int max_depth = 100;                ///< deepest XML element nesting accepted (the root element is level 1)
  /// Every finding that would be a warning is an error instead (the file must be plain, complete URDF).
  bool strict = false;
  /// Where package:// mesh names are looked up (see resolveResource).
  PackageSearch packages;
  /// The folder relative mesh names resolve against; loadUrdfFile uses the file's folder when this is empty.
  std::string folder;
};

/// "SOURCE:LINE: warning: MESSAGE" (or "SOURCE: warning: MESSAGE"), as warnings are printed.
std::string formatWarning(const std::string& source, const UrdfWarning& w);

/// Loads the URDF file at `path` into a Model (lengths in metres, angles in radians, masses in kg). Problems the
/// robot can be built despite (an undefined material, a missing inertia term, an empty robot name, lower > upper
/// on a revolute joint, a slightly negative inertia moment, PyBullet's <capsule> and <plane>, a mesh file not
/// found) are added to `warnings` (when given) with the fallback taken, unless options.strict makes them errors.
/// Mesh file names are resolved (Geometry::mesh_path) through options.packages.
/// @throws ModelError "PATH:LINE: message" (or "PATH: message" when no line is known) naming the element at fault.
Model loadUrdfFile(const std::string& path, const UrdfLoadOptions& options = {},
                   std::vector<UrdfWarning>* warnings = nullptr);

/// Loads URDF text into a Model; `source` names the text in error and warning messages.
/// @throws ModelError "SOURCE:LINE: message" (or "SOURCE: message") naming the element at fault.
Model loadUrdfString(const std::string& xml, const std::string& source = "<string>",
                     const UrdfLoadOptions& options = {}, std::vector<UrdfWarning>* warnings = nullptr);

}  // namespace robot
