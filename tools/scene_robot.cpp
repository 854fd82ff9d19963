#include "tools/scene_robot.h"

#include "robot/builtin/builtin_robots.h"
#include "scenes/batch_loading.h"
#include "scenes/scene_loader.h"

namespace tools {

SceneRobot loadSceneRobot(const std::string& scene_path, const RobotSpec& spec, bool robot_given) {
  SceneRobot r;
  if (!scene_path.empty() && !robot_given) {
    scenes::PreparedScene p = scenes::prepareScene(scenes::SceneSource{scene_path, ""}, scenes::LoadOptions{});
    r.scene = std::move(p.scene);
    r.model = std::move(p.model);
    return r;
  }
  if (!scene_path.empty()) r.scene = scenes::loadSceneFile(scene_path);
  r.scene.robot = spec.robot;
  r.scene.package_paths = spec.package_paths;
  r.model = std::make_unique<robot::Model>(scenes::prepareRun(r.scene, loadRobot(spec), &mesh::readMeshVertices));
  return r;
}

std::vector<robot::DisabledCollision> srdfPairs(const std::string& srdf, const scenes::SceneDef& scene,
                                                const robot::Model& model, std::vector<std::string>* warnings,
                                                std::string* used) {
  std::string path = srdf;
  if (path.empty() && !robot::findBuiltinRobot(scene.robot)) path = robot::findSrdfBeside(scene.robot);
  if (path == "none") path.clear();
  if (used) *used = path;
  return path.empty() ? std::vector<robot::DisabledCollision>{}
                      : robot::readSrdfDisabledCollisions(path, model, warnings);
}

}  // namespace tools
