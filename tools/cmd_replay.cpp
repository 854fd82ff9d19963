// robosandbox replay OUT/SCENE [--case C] [--camera NAME] --video FILE.mp4 [--fps N] [--no-shadows]
// A logged case drawn again from its pose log, without simulating: what the scene's summary.json says it drew (the
// robot, its cameras, free bodies and ground) at the poses of poses.csv, one frame per 1/fps s.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "robot/builtin_robots.h"
#include "scenes/pose_log_reader.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/render_module_loader.h"

namespace tools {
namespace {

Eigen::Vector3d vector3(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw UsageError(what + ": expected three numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// the scene's cameras as its summary lists them
std::vector<scenes::SceneCamera> camerasOf(const nlohmann::json& summary, const std::string& where) {
  std::vector<scenes::SceneCamera> cameras;
  if (!summary.contains("cameras")) return cameras;  // a summary of an older run: the default camera
  for (const nlohmann::json& c : summary["cameras"]) {
    scenes::SceneCamera camera;
    try {
      camera.name = c.at("name").get<std::string>();
      camera.position = vector3(c.at("position"), where + ": camera position");
      camera.look_at = vector3(c.at("look_at"), where + ": camera look_at");
      camera.up = vector3(c.at("up"), where + ": camera up");
      camera.fov_deg = c.at("fov_deg").get<double>();
      camera.width = c.at("width").get<int>();
      camera.height = c.at("height").get<int>();
    } catch (const nlohmann::json::exception& e) {
      throw UsageError(where + ": a camera it lists is malformed: " + e.what());
    }
    cameras.push_back(camera);
  }
  return cameras;
}

std::vector<scenes::BodyDef> bodiesOf(const nlohmann::json& summary, const std::string& where) {
  std::vector<scenes::BodyDef> bodies;
  if (!summary.contains("bodies")) return bodies;
  for (const nlohmann::json& b : summary["bodies"]) {
    scenes::BodyDef body;
    try {
      body.name = b.at("name").get<std::string>();
      const std::string shape = b.at("shape").get<std::string>();
      if (shape == "box") body.geometry = robot::Geometry::box(vector3(b.at("size"), where + ": body size"));
      else if (shape == "sphere") body.geometry = robot::Geometry::sphere(b.at("radius").get<double>());
      else if (shape == "cylinder")
        body.geometry = robot::Geometry::cylinder(b.at("radius").get<double>(), b.at("length").get<double>());
      else if (shape == "capsule")
        body.geometry = robot::Geometry::capsule(b.at("radius").get<double>(), b.at("length").get<double>());
      else throw UsageError(where + ": body '" + body.name + "' has an unknown shape '" + shape + "'");
      const nlohmann::json& c = b.at("color");
      body.rgba = Eigen::Vector4d(c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>(),
                                  c.at(3).get<double>());
    } catch (const nlohmann::json::exception& e) {
      throw UsageError(where + ": a body it lists is malformed: " + e.what());
    }
    bodies.push_back(body);
  }
  return bodies;
}

}  // namespace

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
  addLoadOptions(cmd, o->robot);
  return [o] {
    const std::string summary_path = o->folder + "/summary.json";
    std::ifstream in(summary_path);
    if (!in) throw UsageError(o->folder + ": no summary.json (not the output folder of a finished scene)");
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      throw UsageError(summary_path + ": not JSON");
    }
    if (!summary.is_object() || !summary.contains("robot") || !summary["robot"].is_string())
      throw UsageError(summary_path + ": names no robot");
    RobotSpec spec = o->robot;
    spec.robot = summary["robot"].get<std::string>();
    const robot::Model model = loadRobot(spec);

    const std::vector<scenes::SceneCamera> cameras = camerasOf(summary, summary_path);
    scenes::SceneCamera camera = cameras.empty() ? scenes::SceneCamera{} : cameras.front();
    if (!o->camera.empty()) {
      std::string names;
      bool found = false;
      for (const scenes::SceneCamera& c : cameras) {
        names += (names.empty() ? "" : ", ") + c.name;
        if (c.name == o->camera) camera = c, found = true;
      }
      if (!found)
        throw UsageError("--camera: the scene has no camera '" + o->camera + "'" +
                         (names.empty() ? std::string(" (it has none)") : " (its cameras: " + names + ")"));
    }

    const std::string poses = o->folder + "/poses.csv";
    std::string case_name = o->case_name;
    try {
      if (case_name.empty()) {
        const std::vector<std::string> cases = scenes::loggedCases(poses);
        if (cases.size() != 1) {
          std::string names;
          for (const std::string& c : cases) names += (names.empty() ? "" : ", ") + c;
          throw UsageError("--case is required: the log holds " + std::to_string(cases.size()) + " cases (" + names +
                           ")");
        }
        case_name = cases.front();
      }
      const scenes::CaseTrack track = scenes::readCaseTrack(poses, case_name);
      ReplayJob job;
      job.model = &model;
      if (!robot::findBuiltinRobot(spec.robot))
        job.robot_folder = std::filesystem::path(spec.robot).parent_path().string();
      job.camera = camera;
      job.bodies = bodiesOf(summary, summary_path);
      if (summary.contains("ground") && summary["ground"].is_number()) job.ground_height = summary["ground"].get<double>();
      job.track = &track;
      for (const robot::Link& l : model.links()) {
        const int i = track.find(l.name);
        if (i < 0)
          throw UsageError(poses + ": case '" + case_name + "' logs no pose of link '" + l.name +
                           "' (a replay needs every link: run the scene without output.links)");
        job.link_names.push_back(i);
      }
      for (const scenes::BodyDef& b : job.bodies) {
        const int i = track.find("body/" + b.name);
        if (i < 0) throw UsageError(poses + ": case '" + case_name + "' logs no pose of body '" + b.name + "'");
        job.body_names.push_back(i);
      }
      job.fps = o->fps;
      job.shadows = !o->no_shadows;
      job.out = o->video;
      const long frames = renderModule().replay_video(job);
      std::cout << "wrote " << o->video << " (" << frames << " frames at " << o->fps << " fps, case '" << case_name
                << "' from camera '" << camera.name << "')\n";
    } catch (const scenes::PoseLogError& e) {
      throw UsageError(e.what());
    }
    return 0;
  };
}

}  // namespace tools
