#include "scenes/robot_source.h"

#include "robot/toy_arm.h"
#include "robot/urdf_loader.h"
#include "robot/urdf_writer.h"
#include "robot/xml_guard.h"

namespace scenes {

bool isBuiltinRobot(const std::string& spec) { return spec == "toy_arm"; }

namespace {

// the built-in robot's URDF and its model as loaded from it, made once per process (a batch of scenes of the toy
// arm would otherwise build, write and parse it twice a scene)
const std::string& builtinUrdf() {
  static const std::string text = robot::writeUrdf(robot::toyArmModel());
  return text;
}

const robot::Model& builtinModel() {
  static const robot::Model model = robot::loadUrdfString(builtinUrdf(), "toy_arm.urdf");
  return model;
}

}  // namespace

std::string robotUrdfText(const std::string& spec) {
  if (isBuiltinRobot(spec)) return builtinUrdf();
  return robot::readRobotFile(spec, robot::UrdfLoadOptions{}.max_bytes);
}

robot::Model loadSceneRobot(const std::string& spec, const std::vector<std::string>& package_paths, bool strict,
                            std::vector<std::string>* warnings) {
  if (isBuiltinRobot(spec)) return builtinModel();
  robot::UrdfLoadOptions options;
  options.strict = strict;
  options.packages.package_paths = package_paths;
  std::vector<robot::UrdfWarning> found;
  robot::Model model = robot::loadUrdfFile(spec, options, &found);
  if (warnings)
    for (const robot::UrdfWarning& w : found) warnings->push_back(robot::formatWarning(spec, w));
  return model;
}

}  // namespace scenes
