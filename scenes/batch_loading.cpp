#include "scenes/batch_loading.h"

#include <filesystem>

#include "scenes/robot_source.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"
#include "sim/hull_solid.h"

namespace scenes {

PreparedScene prepareScene(const SceneSource& source, const LoadOptions& options, std::string* name) {
  PreparedScene p;
  std::string text = source.text;
  p.scene = text.empty() ? loadSceneFile(source.path, &text) : loadSceneString(text, source.path, ".");
  if (p.scene.name.empty()) p.scene.name = std::filesystem::path(source.path).stem().string();
  if (name) *name = p.scene.name;
  if (options.tolerance >= 0)
    for (CaseDef& c : p.scene.cases) c.tolerance = options.tolerance;
  std::string robot_text;
  try {
    robot_text = robotUrdfText(p.scene.robot);
    p.model = std::make_unique<robot::Model>(loadSceneRobotText(p.scene.robot, robot_text, p.scene.package_paths,
                                                                p.scene.strict, &p.scene.robot_warnings));
  } catch (const robot::ModelError& e) {  // the robot's own error, placed at the scene's `urdf:` key
    throw SceneError(p.scene.source, p.scene.robot_mark, e.what());
  }
  std::vector<std::string> assumed;  // inertials of kinematics-only links, for the simulation
  p.model = std::make_unique<robot::Model>(
      sim::withSimulatedInertials(*p.model, options.mesh_vertices, assumed, !p.scene.world.fixed_base));
  p.scene.robot_warnings.insert(p.scene.robot_warnings.end(), assumed.begin(), assumed.end());
  checkSceneAgainstModel(p.scene, *p.model);  // before the lift, which builds a world the robot must fit
  if (p.scene.base_auto) p.scene.X_WR = sim::liftOntoGround(*p.model, worldConfigOf(p.scene, options.mesh_vertices));
  p.inputs = inputsFingerprint(text, robot_text, options.tolerance);
  return p;
}

}  // namespace scenes
