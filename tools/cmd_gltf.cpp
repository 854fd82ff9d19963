// robosandbox gltf [--robot toy_arm|FILE.urdf] [--qpos Q] -o FILE.glb
// robosandbox gltf OUT/SCENE [--case C] -o FILE.glb
// The robot's visuals as one binary glTF 2.0 file, at q or animated along a logged case with the scene's free
// bodies (the drawing module writes it: drawing::writeGltf).
#include <algorithm>
#include <iostream>
#include <memory>

#include "robot/kinematics/kinematics.h"
#include "tools/case_gltf.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/pose_output.h"
#include "tools/render_module_loader.h"

namespace tools {

CommandAction addGltfCommand(CLI::App& app) {
  struct Options {
    std::string folder, case_name, qpos, out;
    RobotSpec robot;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "gltf", "Export the robot's visuals as binary glTF 2.0 (.glb): at --qpos, or a scene's logged case animated");
  cmd->add_option("folder", o->folder,
                  "A finished scene's output folder (OUT/SCENE, with its summary.json and poses.csv): its case "
                  "animated, with its free bodies")
      ->check(nonEmpty("a folder"));
  cmd->add_option("--case", o->case_name, "With a folder: the case (default: the only case the log holds)")
      ->check(nonEmpty("a case"));
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file (meshes resolved against its folder); not with a folder");
  cmd->add_option("--qpos", o->qpos,
                  "Joint values, movable joints in file order (rad or m; pi expressions; default: all 0); not with "
                  "a folder");
  cmd->add_option("-o,--out", o->out, "The .glb file to write")->required()->check(nonEmpty("a file name"));
  return [o, cmd] {
    drawing::GltfJob job;
    if (o->folder.empty()) {
      if (!o->case_name.empty()) throw UsageError("--case: only with a scene's output folder");
      const robot::Model model = withVisuals(loadRobot(o->robot));
      // without --qpos: every joint at 0, or at the limit nearest 0 when 0 is outside its limits
      Eigen::VectorXd q = model.neutralConfiguration();
      for (int ji : model.movableJoints()) {
        const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
        if (j.limited()) q[j.q_index] = std::clamp(0.0, j.lower, j.upper);
      }
      try {
        if (!o->qpos.empty()) q = parseQpos(o->qpos, model);
        model.checkConfiguration(q);
      } catch (const robot::ModelError& e) {
        throw UsageError(std::string("--qpos: ") + e.what());
      }
      job.model = &model;
      job.robot_folder = robotFolder(o->robot.robot);
      job.X_WL = robot::computeLinkPoses(model, q);
      checkFinitePoses(model, job.X_WL);  // glTF has no inf: a pose that overflowed would be written as null
      const std::size_t bytes = renderModule().write_gltf(job, o->out);
      std::cout << "wrote " << o->out << " (" << bytes << " bytes, " << model.links().size() << " links at q = "
                << robot::formatQpos(q) << ")\n";
      return 0;
    }
    if (cmd->count("--robot")) throw UsageError("--robot: not with a scene folder (its summary.json names the robot)");
    if (!o->qpos.empty()) throw UsageError("--qpos: not with a scene folder (its poses.csv gives the poses)");
    const std::unique_ptr<CaseGltf> c = loadCaseGltf(o->folder, o->case_name, o->robot);
    const std::size_t bytes = renderModule().write_gltf(c->job, o->out);
    std::cout << "wrote " << o->out << " (" << bytes << " bytes, case '" << c->case_name << "': "
              << c->model.links().size() << " links and " << c->job.bodies.size()
              << (c->job.bodies.size() == 1 ? " body" : " bodies") << " at " << c->track.times.size()
              << " logged times over " << c->track.times.back() << " s)\n";
    return 0;
  };
}

}  // namespace tools
