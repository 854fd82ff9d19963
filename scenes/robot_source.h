// The robot a scene names: a built-in robot (its generated URDF read back through the loader) or a URDF file.
#pragma once

#include <string>

#include "robot/model.h"

namespace scenes {

/// True for the names of the built-in robots ("toy_arm").
bool isBuiltinRobot(const std::string& spec);
/// The URDF text of a robot: the generated URDF of a built-in one, else the file's bytes.
/// @throws robot::ModelError naming the file if it cannot be read.
std::string robotUrdfText(const std::string& spec);
/// Loads the robot: a built-in name or a URDF path, with every check of the URDF loader.
/// @throws robot::ModelError naming the file and the problem.
robot::Model loadSceneRobot(const std::string& spec);

}  // namespace scenes
