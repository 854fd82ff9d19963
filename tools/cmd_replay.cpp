// robosandbox replay OUT/SCENE [--case C] [--camera NAME] --video FILE.mp4 [--fps N] [--no-shadows]
// A logged case drawn again from its pose log, without simulating: what the scene's summary.json says it drew (the
// robot, its cameras, free bodies and ground) at the poses of poses.csv, one frame per 1/fps s.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "robot/builtin/builtin_robots.h"
#include "scenes/pose_log_reader.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/stop_signals.h"
#include "tools/render_module_loader.h"
#include "tools/scene_summary.h"

namespace tools {

CommandAction addReplayCommand(CLI::App& app) {
  struct Options {
    std::string folder, case_name, camera, video;
    int fps = 30;
    bool no_shadows = false;
    RobotSpec robot;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Draw a logged case again from its pose log (no simulation): a video of OUT/SCENE's case");
  cmd->add_option("folder", o->folder, "A scene's output folder (OUT/SCENE, with its summary.json and poses.csv)")
      ->required()
      ->check(nonEmpty("a folder"));
  cmd->add_option("--case", o->case_name, "The case (default: the only case the log holds)")->check(nonEmpty("a case"));
  cmd->add_option("--camera", o->camera, "A camera of the scene (default: its first)")->check(nonEmpty("a camera"));
  cmd->add_option("--video", o->video, "The MP4 file to write (H.264)")->required()->check(nonEmpty("a file name"));
  cmd->add_option("--fps", o->fps, "Frames per second of simulated time")->capture_default_str()->transform(wholeNumber(1, 240));
  cmd->add_flag("--no-shadows", o->no_shadows, "Draw without the shadow map");
  addGlOption(cmd);
  addLoadOptions(cmd, o->robot);
  return [o] {
    const std::string summary_path = o->folder + "/summary.json";
    const nlohmann::json summary = readSceneSummary(o->folder);
    RobotSpec spec = o->robot;
    spec.robot = summary["robot"].get<std::string>();
    const robot::Model model = loadRobot(spec);

    const std::vector<world::CameraDef> cameras = summaryCameras(summary, summary_path);
    world::CameraDef camera = cameras.empty() ? world::CameraDef{} : cameras.front();
    if (!o->camera.empty()) {
      std::string names;
      bool found = false;
      for (const world::CameraDef& c : cameras) {
        names += (names.empty() ? "" : ", ") + c.name;
        if (c.name == o->camera) camera = c, found = true;
      }
      if (!found)
        throw UsageError("--camera: the scene has no camera '" + o->camera + "'" +
                         (names.empty() ? std::string(" (it has none)") : " (its cameras: " + names + ")"));
    }

    const std::string poses = o->folder + "/poses.csv";
    std::string case_name;
    try {
      case_name = chooseLoggedCase(poses, o->case_name);
      const scenes::CaseTrack track = scenes::readCaseTrack(poses, case_name);
      drawing::ReplayJob job;
      job.model = &model;
      if (!robot::findBuiltinRobot(spec.robot))
        job.robot_folder = std::filesystem::path(spec.robot).parent_path().string();
      job.camera = camera;
      job.bodies = summaryBodies(summary, summary_path);
      if (summary.contains("ground") && summary["ground"].is_number()) job.ground_height = summary["ground"].get<double>();
      job.track = &track;
      for (const robot::Link& l : model.links()) {
        const int i = track.find(l.name);
        if (i < 0)
          throw UsageError(poses + ": case '" + case_name + "' logs no pose of link '" + l.name +
                           "' (a replay needs every link: run the scene without output.links)");
        job.link_names.push_back(i);
      }
      for (const world::BodyDef& b : job.bodies) {
        const int i = track.find("body/" + b.name);
        if (i < 0) throw UsageError(poses + ": case '" + case_name + "' logs no pose of body '" + b.name + "'");
        job.body_names.push_back(i);
      }
      job.fps = o->fps;
      job.shadows = !o->no_shadows;
      job.out = o->video;
      StopSignals signals;  // SIGINT or SIGTERM abandons the video: nothing is left of it
      job.stop = &StopSignals::stopRequested();
      const long frames = renderModule().replay_video(job);
      if (frames < 0) return StopSignals::exitCode();
      std::cout << "wrote " << o->video << " (" << frames << " frames at " << o->fps << " fps, case '" << case_name
                << "' from camera '" << camera.name << "')\n";
    } catch (const scenes::PoseLogError& e) {
      throw UsageError(e.what());
    }
    return 0;
  };
}

}  // namespace tools
