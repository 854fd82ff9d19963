#include "scenes/robot_source.h"

#include "robot/toy_arm.h"
#include "robot/urdf_loader.h"
#include "robot/urdf_writer.h"
#include "robot/xml_guard.h"

namespace scenes {

bool isBuiltinRobot(const std::string& spec) { return spec == "toy_arm"; }

std::string robotUrdfText(const std::string& spec) {
  if (isBuiltinRobot(spec)) return robot::writeUrdf(robot::toyArmModel());
  return robot::readRobotFile(spec, robot::UrdfLoadOptions{}.max_bytes);
}

robot::Model loadSceneRobot(const std::string& spec) {
  if (isBuiltinRobot(spec)) return robot::loadUrdfString(robotUrdfText(spec), spec + ".urdf");
  return robot::loadUrdfFile(spec);
}

}  // namespace scenes
