// Loading URDF robot descriptions (through urdfdom) into the immutable robot::Model.
#pragma once

#include <cstddef>
#include <string>

#include "robot/model.h"

namespace robot {

/// Limits applied to a robot file before it is parsed.
struct UrdfLoadOptions {
  std::size_t max_bytes = 64u << 20;  ///< largest file accepted, bytes
  int max_depth = 100;                ///< deepest XML element nesting accepted (the root element is level 1)
};

/// Loads the URDF file at `path` into a Model (lengths in metres, angles in radians, masses in kg).
/// @throws ModelError "PATH:LINE: message" (or "PATH: message" when no line is known) naming the element at fault.
Model loadUrdfFile(const std::string& path, const UrdfLoadOptions& options = {});

/// Loads URDF text into a Model; `source` names the text in error messages.
/// @throws ModelError "SOURCE:LINE: message" (or "SOURCE: message") naming the element at fault.
Model loadUrdfString(const std::string& xml, const std::string& source = "<string>",
                     const UrdfLoadOptions& options = {});

}  // namespace robot
