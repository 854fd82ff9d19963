#include "scenes/batch_loading.h"

#include <filesystem>

#include "robot/kinematics/lowest_point.h"
#include "scenes/drive_expectation.h"
#include "scenes/robot_source.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"
#include "sim/hull_solid.h"

namespace scenes {

robot::Model prepareRun(SceneDef& scene, const robot::Model& loaded, const sim::MeshVertexReader& mesh_vertices) {
  std::vector<std::string> assumed;  // inertials of kinematics-only links, for the simulation
  robot::Model model = sim::withSimulatedInertials(loaded, mesh_vertices, assumed, !scene.world.fixed_base);
  scene.robot_warnings.insert(scene.robot_warnings.end(), assumed.begin(), assumed.end());
  checkSceneAgainstModel(scene, model);
  if (scene.base_auto)
    scene.X_WR = robot::liftOntoGround(model, scene.X_WR, Eigen::VectorXd::Zero(model.dof()),
                                       scene.world.ground.height, mesh_vertices);
  if (scene.world.solver_iterations == 0) scene.world.solver_iterations = sim::defaultSolverIterations(model);
  const sim::WorldConfig config = worldConfigOf(scene, mesh_vertices);
  for (CaseDef& c : scene.cases) {
    if (c.mode != CaseMode::Drive) continue;
    c.drive_time = driveTime(model, c.start, c.q, config);
    if (!c.length_given) c.steps = defaultDriveSteps(c.drive_time, config.timestep);
  }
  return model;
}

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
  p.model = std::make_unique<robot::Model>(prepareRun(p.scene, *p.model, options.mesh_vertices));
  p.inputs = inputsFingerprint(text, robot_text, options.tolerance);
  return p;
}

}  // namespace scenes
