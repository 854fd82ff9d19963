#include "scenes/robot_source.h"

#include <filesystem>

#include "robot/builtin/builtin_robots.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/xml_guard.h"

namespace scenes {

bool isBuiltinRobot(const std::string& spec) { return robot::findBuiltinRobot(spec) != nullptr; }

std::string robotUrdfText(const std::string& spec) {
  if (const robot::BuiltinRobot* builtin = robot::findBuiltinRobot(spec)) return robot::builtinRobotUrdf(*builtin);
  return robot::readRobotFile(spec, robot::UrdfLoadOptions{}.max_bytes);
}

robot::Model loadSceneRobot(const std::string& spec, const std::vector<std::string>& package_paths, bool strict,
                            std::vector<std::string>* warnings) {
  if (const robot::BuiltinRobot* builtin = robot::findBuiltinRobot(spec)) return robot::builtinRobotModel(*builtin);
  return loadSceneRobotText(spec, robotUrdfText(spec), package_paths, strict, warnings);
}

robot::Model loadSceneRobotText(const std::string& spec, const std::string& urdf_text,
                                const std::vector<std::string>& package_paths, bool strict,
                                std::vector<std::string>* warnings) {
  if (const robot::BuiltinRobot* builtin = robot::findBuiltinRobot(spec)) return robot::builtinRobotModel(*builtin);
  robot::UrdfLoadOptions options;
  options.strict = strict;
  options.packages.package_paths = package_paths;
  options.folder = std::filesystem::absolute(spec).parent_path().string();
  std::vector<robot::UrdfWarning> found;
  robot::Model model = robot::loadUrdfString(urdf_text, spec, options, &found);
  if (warnings)
    for (const robot::UrdfWarning& w : found) warnings->push_back(robot::formatWarning(spec, w));
  return model;
}

}  // namespace scenes
