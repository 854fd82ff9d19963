// The robot a scene names: a built-in robot (its generated URDF read back through the loader) or a URDF file.
#pragma once

#include <string>
#include <vector>

#include "robot/model/model.h"

namespace scenes {

/// True for the name of a built-in robot (robot/builtin/builtin_robots.h).
bool isBuiltinRobot(const std::string& spec);
/// The URDF text of a robot: the generated URDF of a built-in one, else the file's bytes.
/// @throws robot::ModelError naming the file if it cannot be read.
std::string robotUrdfText(const std::string& spec);
/// Loads the robot: a built-in name or a URDF path, with every check of the URDF loader; package:// names are
/// looked up in `package_paths` first; `strict` makes every loader warning an error; the warnings are added to
/// `warnings` (when given) as "FILE:LINE: warning: ...".
/// @throws robot::ModelError naming the file and the problem.
robot::Model loadSceneRobot(const std::string& spec, const std::vector<std::string>& package_paths = {},
                            bool strict = false, std::vector<std::string>* warnings = nullptr);

/// loadSceneRobot of a robot whose URDF text (robotUrdfText) is already read, so that a file is read once.
/// @throws robot::ModelError naming the file and the problem.
robot::Model loadSceneRobotText(const std::string& spec, const std::string& urdf_text,
                                const std::vector<std::string>& package_paths = {}, bool strict = false,
                                std::vector<std::string>* warnings = nullptr);

}  // namespace scenes
