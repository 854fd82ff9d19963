// robosandbox gltf [--robot toy_arm|FILE.urdf] [--qpos Q] -o FILE.glb
// robosandbox gltf OUT/SCENE [--case C] -o FILE.glb
// The robot's visuals as one binary glTF 2.0 file, at q or animated along a logged case with the scene's free
// bodies (the drawing module writes it: drawing::writeGltf).
#include <filesystem>
#include <iostream>
#include <memory>

#include "robot/builtin_robots.h"
#include "robot/collision_visuals.h"
#include "robot/kinematics.h"
#include "scenes/pose_log_reader.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/render_module_loader.h"
#include "tools/scene_summary.h"

namespace tools {
namespace {

// a robot without visuals exported from its collision shapes, as `render` draws it
robot::Model withVisuals(const robot::Model& loaded) {
  if (!robot::hasOnlyCollisions(loaded)) return loaded;
  std::cerr << "warning: robot '" << loaded.name() << "' has no visuals; exported from its collision shapes\n";
  return robot::withCollisionsAsVisuals(loaded);
}

std::string robotFolder(const std::string& robot) {
  return robot::findBuiltinRobot(robot) ? "" : std::filesystem::absolute(robot).parent_path().string();
}

}  // namespace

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
      Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
      try {
        if (!o->qpos.empty()) q = parseQpos(o->qpos, model);
        model.checkConfiguration(q);
      } catch (const robot::ModelError& e) {
        throw UsageError(std::string("--qpos: ") + e.what());
      }
      job.model = &model;
      job.robot_folder = robotFolder(o->robot.robot);
      job.X_WL = robot::computeLinkPoses(model, q);
      const std::size_t bytes = renderModule().write_gltf(job, o->out);
      std::cout << "wrote " << o->out << " (" << bytes << " bytes, " << model.links().size() << " links at q = "
                << robot::formatQpos(q) << ")\n";
      return 0;
    }
    if (cmd->count("--robot")) throw UsageError("--robot: not with a scene folder (its summary.json names the robot)");
    if (!o->qpos.empty()) throw UsageError("--qpos: not with a scene folder (its poses.csv gives the poses)");
    const std::string summary_path = o->folder + "/summary.json";
    const nlohmann::json summary = readSceneSummary(o->folder);
    RobotSpec spec = o->robot;
    spec.robot = summary["robot"].get<std::string>();
    const robot::Model model = withVisuals(loadRobot(spec));
    job.model = &model;
    job.robot_folder = robotFolder(spec.robot);
    job.bodies = summaryBodies(summary, summary_path);
    const std::string poses = o->folder + "/poses.csv";
    try {
      const std::string case_name = chooseLoggedCase(poses, o->case_name);
      const scenes::CaseTrack track = scenes::readCaseTrack(poses, case_name);
      if (track.times.empty()) throw UsageError(poses + ": case '" + case_name + "' logs no step");
      for (const robot::Link& l : model.links()) {
        const int i = track.find(l.name);
        if (i < 0)
          throw UsageError(poses + ": case '" + case_name + "' logs no pose of link '" + l.name +
                           "' (an export needs every link: run the scene without output.links)");
        job.link_names.push_back(i);
        job.X_WL.push_back(track.poses.front()[static_cast<std::size_t>(i)]);
      }
      for (const scenes::BodyDef& b : job.bodies) {
        const int i = track.find("body/" + b.name);
        if (i < 0) throw UsageError(poses + ": case '" + case_name + "' logs no pose of body '" + b.name + "'");
        job.body_names.push_back(i);
        job.X_WB.push_back(track.poses.front()[static_cast<std::size_t>(i)]);
      }
      job.track = &track;
      job.animation_name = case_name;
      const std::size_t bytes = renderModule().write_gltf(job, o->out);
      std::cout << "wrote " << o->out << " (" << bytes << " bytes, case '" << case_name << "': "
                << model.links().size() << " links and " << job.bodies.size()
                << (job.bodies.size() == 1 ? " body" : " bodies") << " at " << track.times.size()
                << " logged times over " << track.times.back() << " s)\n";
    } catch (const scenes::PoseLogError& e) {
      throw UsageError(e.what());
    }
    return 0;
  };
}

}  // namespace tools
