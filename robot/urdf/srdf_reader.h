// MoveIt's semantic robot description (SRDF): the link pairs whose collisions it turns off, and where a robot
// package keeps the file.
#pragma once

#include <string>
#include <vector>

#include "robot/model/model.h"

namespace robot {

/// A pair of links a collision check leaves out (an SRDF <disable_collisions>, or one found by sampling).
struct DisabledCollision {
  std::string link1, link2;  ///< link names of the model
  std::string reason;        ///< MoveIt's words: "Adjacent", "Never", "Always", "Default", "User", ...
};

/// Reads the <disable_collisions link1=".." link2=".." reason=".."/> elements of the SRDF at `path` (other
/// elements are skipped). A pair naming a link `model` lacks is left out, with a "PATH:LINE: warning: ..." in
/// `warnings` (an SRDF written for another version of the robot).
/// @throws ModelError "PATH:LINE: ..." for a file that cannot be read, is not XML, or whose root is not <robot>,
/// and for a <disable_collisions> without link1 or link2.
std::vector<DisabledCollision> readSrdfDisabledCollisions(const std::string& path, const Model& model,
                                                          std::vector<std::string>* warnings = nullptr);

/// The SRDF a robot package ships for the URDF at `urdf_path`: STEM.srdf in the URDF's folder, else in
/// ../srdf/ beside it (as example-robot-data and MoveIt configurations lay them out); "" if neither exists.
std::string findSrdfBeside(const std::string& urdf_path);

/// SRDF text disabling `pairs`, for the robot `robot_name` (what `robosandbox collide --write-srdf` writes).
std::string writeSrdf(const std::string& robot_name, const std::vector<DisabledCollision>& pairs);

}  // namespace robot
