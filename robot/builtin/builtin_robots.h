// The robots the sandbox builds itself, named without a file (`--robot toy_arm`, `urdf: toy_arm` in a scene):
// their models, their generated URDFs and, where a robot has them, link poses in closed form.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/math/pose.h"

namespace robot {

/// World poses of some links of a robot in closed form, independent of the generic FK: the second opinion a
/// scene's check adds for a robot at the identity base.
struct ClosedFormPoses {
  std::vector<std::string> links;  ///< the links, by name, in the order `poses` fills them
  /// Writes X_WL of each of `links` at q (the model's q order) into X_WL, resized to links.size().
  void (*poses)(const Eigen::VectorXd& q, std::vector<Pose>& X_WL) = nullptr;
};

/// A robot the sandbox builds itself.
struct BuiltinRobot {
  std::string name;                      ///< what the command line and scene files call it
  std::string summary;                   ///< one line for help texts
  Model (*build)() = nullptr;            ///< the model as the project writes it
  ClosedFormPoses closed_form;           ///< empty links when the robot has no closed form
};

/// Every built-in robot, in a fixed order.
const std::vector<BuiltinRobot>& builtinRobots();

/// The built-in robot called `name`, or nullptr.
const BuiltinRobot* findBuiltinRobot(const std::string& name);

/// The names of the built-in robots, comma-separated ("toy_arm"), for messages.
std::string builtinRobotNames();

/// The URDF the project writes for `robot`, made once per process (thread-safe).
const std::string& builtinRobotUrdf(const BuiltinRobot& robot);

/// The model of `robot` as read back from its URDF through the loader (what users of the file get), made once
/// per process (thread-safe).
const Model& builtinRobotModel(const BuiltinRobot& robot);

}  // namespace robot
