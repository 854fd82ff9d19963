#include "tools/case_replay.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "robot/builtin/builtin_robots.h"
#include "scenes/pose_log_reader.h"
#include "tools/cli_checks.h"
#include "tools/render_module_loader.h"
#include "tools/scene_summary.h"
#include "tools/stop_signals.h"

namespace tools {

ReplayResult replayCase(const ReplayRequest& request) {
  const std::string summary_path = request.folder + "/summary.json";
  const nlohmann::json summary = readSceneSummary(request.folder);
  RobotSpec spec = request.robot;
  spec.robot = summary["robot"].get<std::string>();
  const robot::Model model = loadRobot(spec);

  const std::vector<world::CameraDef> cameras = summaryCameras(summary, summary_path);
  world::CameraDef camera = cameras.empty() ? world::CameraDef{} : cameras.front();
  if (!request.camera.empty()) {
    std::string names;
    bool found = false;
    for (const world::CameraDef& c : cameras) {
      names += (names.empty() ? "" : ", ") + c.name;
      if (c.name == request.camera) camera = c, found = true;
    }
    if (!found)
      throw UsageError("--camera: the scene has no camera '" + request.camera + "'" +
                       (names.empty() ? std::string(" (it has none)") : " (its cameras: " + names + ")"));
  }

  const std::string poses = request.folder + "/poses.csv";
  ReplayResult out;
  out.camera = camera.name;
  try {
    out.case_name = chooseLoggedCase(poses, request.case_name);
    const scenes::CaseTrack track = scenes::readCaseTrack(poses, out.case_name);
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
        throw UsageError(poses + ": case '" + out.case_name + "' logs no pose of link '" + l.name +
                         "' (a replay needs every link: run the scene without output.links)");
      job.link_names.push_back(i);
    }
    for (const world::BodyDef& b : job.bodies) {
      const int i = track.find("body/" + b.name);
      if (i < 0) throw UsageError(poses + ": case '" + out.case_name + "' logs no pose of body '" + b.name + "'");
      job.body_names.push_back(i);
    }
    job.fps = request.fps;
    job.shadows = request.shadows;
    job.out = request.video;
    StopSignals signals;  // SIGINT or SIGTERM abandons the video: nothing is left of it
    job.stop = &StopSignals::stopRequested();
    out.frames = renderModule().replay_video(job);
  } catch (const scenes::PoseLogError& e) {
    throw UsageError(e.what());
  }
  return out;
}

}  // namespace tools
