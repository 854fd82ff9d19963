#include "tools/case_gltf.h"

#include <filesystem>
#include <iostream>

#include "robot/builtin/builtin_robots.h"
#include "robot/model/collision_visuals.h"
#include "tools/scene_summary.h"

namespace tools {

robot::Model withVisuals(const robot::Model& loaded) {
  if (!robot::hasOnlyCollisions(loaded)) return loaded;
  std::cerr << "warning: robot '" << loaded.name() << "' has no visuals; exported from its collision shapes\n";
  return robot::withCollisionsAsVisuals(loaded);
}

std::string robotFolder(const std::string& robot) {
  return robot::findBuiltinRobot(robot) ? "" : std::filesystem::absolute(robot).parent_path().string();
}

std::unique_ptr<CaseGltf> loadCaseGltf(const std::string& folder, const std::string& case_name, RobotSpec spec) {
  const std::string summary_path = folder + "/summary.json";
  const nlohmann::json summary = readSceneSummary(folder);
  spec.robot = summary["robot"].get<std::string>();
  auto c = std::make_unique<CaseGltf>(withVisuals(loadRobot(spec)));
  if (summary.contains("scene") && summary["scene"].is_string()) c->scene = summary["scene"].get<std::string>();
  drawing::GltfJob& job = c->job;
  job.model = &c->model;
  job.robot_folder = robotFolder(spec.robot);
  job.bodies = summaryBodies(summary, summary_path);
  const std::string poses = folder + "/poses.csv";
  try {
    c->case_name = chooseLoggedCase(poses, case_name);
    c->track = scenes::readCaseTrack(poses, c->case_name);
  } catch (const scenes::PoseLogError& e) {
    throw UsageError(e.what());
  }
  const scenes::CaseTrack& track = c->track;
  if (track.times.empty()) throw UsageError(poses + ": case '" + c->case_name + "' logs no step");
  for (const robot::Link& l : c->model.links()) {
    const int i = track.find(l.name);
    if (i < 0)
      throw UsageError(poses + ": case '" + c->case_name + "' logs no pose of link '" + l.name +
                       "' (an export needs every link: run the scene without output.links)");
    job.link_names.push_back(i);
    job.X_WL.push_back(track.poses.front()[static_cast<std::size_t>(i)]);
  }
  for (const world::BodyDef& b : job.bodies) {
    const int i = track.find("body/" + b.name);
    if (i < 0) throw UsageError(poses + ": case '" + c->case_name + "' logs no pose of body '" + b.name + "'");
    job.body_names.push_back(i);
    job.X_WB.push_back(track.poses.front()[static_cast<std::size_t>(i)]);
  }
  job.track = &track;
  job.animation_name = c->case_name;
  return c;
}

}  // namespace tools
