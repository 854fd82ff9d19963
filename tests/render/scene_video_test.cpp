// Videos of scene cases: one frame per 1/fps s of simulated time from the case's camera, each frame the still
// render of the logged poses at its time; listed in the summary, taken back with an unfinished scene, one per
// case with `run --video`; bad video requests refused where they are written.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../tools/cli_runner.h"
#include "render/renderer.h"
#include "robot/builtin/builtin_robots.h"
#include "scenes/batch_runner.h"
#include "drawing/scene_snapshots.h"
#include "drawing/scene_video.h"
#include "scenes/scene_loader.h"
#include "tests/image/video_probe.h"
#include "tests/io/io_test_util.h"

namespace fs = std::filesystem;

namespace {

const char* kScene =
    "name: film\nrobot: {urdf: toy_arm}\nworld: {ground: {height: 0}}\n"
    "bodies:\n  - {name: crate, shape: box, size: [0.5, 0.5, 0.5], mass: 2, position: [2.5, -1.5, 1.5]}\n"
    "cameras:\n  - {name: side, position: [8, -7, 5], look_at: [0, 0, 1.2], width: 160, height: 120}\n"
    "cases:\n  - {name: reach, drive: [1.2, 0.5, 0.4], duration: 1.0, log_every: 24, video: {camera: side, fps: 10}}\n"
    "  - {name: hold, set: [0, 0, 0], steps: 24}\n";

// every link's and body's pose logged at `step` of `case_name` (poses.csv rows), by name
std::map<std::string, robot::Pose> loggedPoses(const std::string& csv_path, const std::string& case_name, long step) {
  std::map<std::string, robot::Pose> out;
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() < 12 || f[1] != case_name || std::stol(f[2]) != step) continue;
    const Eigen::Quaterniond q(std::stod(f[8]), std::stod(f[9]), std::stod(f[10]), std::stod(f[11]));
    out[f[4]] = robot::Pose::fromQuaternion(q, Eigen::Vector3d(std::stod(f[5]), std::stod(f[6]), std::stod(f[7])));
  }
  return out;
}

}  // namespace

TEST_CASE("a case's video has a frame per 1/fps s, each the still render of the logged poses at its time",
          "[render][scenes][video]") {
  tools_test::TempDir dir;
  const std::string scene_path = dir.write("film.yaml", kScene);
  scenes::BatchOptions options;
  options.out_dir = dir.path() + "/out";
  options.videos = drawing::makeVideoWriter;
  const scenes::BatchReport r = scenes::runBatch({{scene_path, ""}}, options);
  REQUIRE(r.exitCode() == 0);
  const std::string folder = options.out_dir + "/film", video = folder + "/reach_side.mp4";
  REQUIRE(fs::exists(video));
  CHECK_FALSE(fs::exists(folder + "/hold_side.mp4"));  // only the case that asks
  const auto info = video_test::probe(video);
  CHECK(info.at("codec_name") == "h264");
  CHECK(info.at("pix_fmt") == "yuv420p");
  CHECK(info.at("r_frame_rate") == "10/1");
  CHECK(info.at("nb_read_frames") == "11");  // t = 0, 0.1, ..., 1.0 s
  CHECK(video_test::indexAtFront(io_test::readText(video)));
  const nlohmann::json summary = nlohmann::json::parse(io_test::readText(folder + "/summary.json"));
  CHECK(summary["videos"] == nlohmann::json::array({"reach_side.mp4"}));

  // frame 5 is t = 0.5 s, step 120: the renderer's image of the poses logged there
  const scenes::SceneDef scene = scenes::loadSceneFile(scene_path);
  const robot::Model& model = robot::builtinRobotModel(*robot::findBuiltinRobot("toy_arm"));
  const auto poses = loggedPoses(folder + "/poses.csv", "reach", 120);
  std::vector<robot::Pose> X_WL, X_WB;
  for (const robot::Link& l : model.links()) X_WL.push_back(poses.at(l.name));
  X_WB.push_back(poses.at("body/crate"));
  render::Renderer renderer(model, scene.bodies);
  render::CameraDef def;
  def.position = {8, -7, 5}, def.look_at = {0, 0, 1.2}, def.width = 160, def.height = 120;
  render::Frame still;
  renderer.render(X_WL, X_WB, render::Camera::create(def), render::RenderOutputs{}, still);
  const image::RgbImage decoded = video_test::decodeFrame(video, 5, 160, 120);
  REQUIRE(decoded.width == 160);
  CHECK(video_test::meanAbsDifference(decoded, still.colour) < 3.0);
  // and not the image of another time: frame 0 is the arm at its start
  CHECK(video_test::meanAbsDifference(video_test::decodeFrame(video, 0, 160, 120), still.colour) > 3.0);
}

TEST_CASE("a scene stopped while it films leaves no video behind", "[render][scenes][video]") {
  tools_test::TempDir dir;
  const std::string scene = dir.write(
      "film.yaml", "name: film\nrobot: {urdf: toy_arm}\n"
                   "cameras:\n  - {name: cam, position: [8, -7, 5], look_at: [0, 0, 1.2], width: 64, height: 48}\n"
                   "cases:\n  - {name: a, set: [0.3, 0.2, 0.1], steps: 100000, video: {fps: 120}}\n");
  std::atomic<bool> stop{false};
  scenes::BatchOptions options;
  options.out_dir = dir.path() + "/out";
  options.stop = &stop;
  int frames = 0;
  options.videos = [&](const scenes::SceneDef& s, const robot::Model& m, const std::string& folder) {
    scenes::VideoFn writer = drawing::makeVideoWriter(s, m, folder);
    return scenes::VideoFn([&, writer](const scenes::CaseDef& c, long frame, const std::vector<robot::Pose>& X_WL,
                                       const std::vector<robot::Pose>& X_WB) {
      writer(c, frame, X_WL, X_WB);
      if (++frames == 10) stop = true;
    });
  };
  const scenes::BatchReport r = scenes::runBatch({{scene, ""}}, options);
  CHECK(r.scenes[0].status == scenes::SceneStatus::Interrupted);
  CHECK(frames >= 10);
  CHECK_FALSE(fs::exists(options.out_dir + "/film"));  // no video, no temporary, no folder
}

TEST_CASE("run --video films every case from the scene's first camera", "[render][scenes][video][cli]") {
  tools_test::TempDir dir;
  const std::string scene = dir.write(
      "two.yaml", "name: two\nrobot: {urdf: toy_arm}\n"
                  "cameras:\n  - {name: front, position: [8, -7, 5], look_at: [0, 0, 1.2], width: 64, height: 48}\n"
                  "cases:\n  - {name: a, set: [0.3, 0.2, 0.1], steps: 24}\n"
                  "  - {name: b, set: [0.5, 0, 0], steps: 48}\n");
  const tools_test::CliResult r = tools_test::runCli({"run", scene, "--out", dir.path() + "/out", "--video"});
  REQUIRE(r.exit_code == 0);
  CHECK(video_test::probe(dir.path() + "/out/two/a_front.mp4").at("nb_read_frames") == "4");  // 0.1 s at 30 fps
  CHECK(video_test::probe(dir.path() + "/out/two/b_front.mp4").at("nb_read_frames") == "7");  // 0.2 s
}

TEST_CASE("a video asking for a missing camera, an odd image or more frames than steps is refused where written",
          "[render][scenes][video]") {
  const std::string head = "robot: {urdf: toy_arm}\ncameras:\n  - {name: odd, width: 63, height: 48}\ncases:\n";
  CHECK_THROWS_WITH(scenes::loadSceneString(head + "  - {name: a, set: [0, 0, 0], video: {camera: top}}\n", "s.yaml", "."),
                    Catch::Contains("s.yaml:5:") && Catch::Contains("no camera 'top'") &&
                        Catch::Contains("the cameras are"));
  CHECK_THROWS_WITH(scenes::loadSceneString(head + "  - {name: a, set: [0, 0, 0], video: true}\n", "s.yaml", "."),
                    Catch::Contains("63x48") && Catch::Contains("even"));
  CHECK_THROWS_WITH(
      scenes::loadSceneString("robot: {urdf: toy_arm}\nworld: {timestep: 0.01}\ncases:\n"
                              "  - {name: a, set: [0, 0, 0], video: {fps: 200}}\n",
                              "s.yaml", "."),
      Catch::Contains("s.yaml:4:") && Catch::Contains("100 steps per second"));
}

TEST_CASE("replay draws a logged case again: each frame the still render of the logged poses at its time",
          "[render][scenes][video][cli]") {
  tools_test::TempDir dir;
  const std::string scene_path = dir.write("film.yaml", kScene);
  REQUIRE(tools_test::runCli({"run", scene_path, "--out", dir.path() + "/out"}).exit_code == 0);
  const std::string folder = dir.path() + "/out/film", video = dir.path() + "/replay.mp4";
  const tools_test::CliResult r =
      tools_test::runCli({"replay", folder, "--case", "reach", "--camera", "side", "--fps", "10", "--video", video});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("wrote " + video + " (11 frames at 10 fps") != std::string::npos);
  CHECK(video_test::probe(video).at("nb_read_frames") == "11");
  const scenes::SceneDef scene = scenes::loadSceneFile(scene_path);
  const robot::Model& model = robot::builtinRobotModel(*robot::findBuiltinRobot("toy_arm"));
  const auto poses = loggedPoses(folder + "/poses.csv", "reach", 120);
  std::vector<robot::Pose> X_WL, X_WB;
  for (const robot::Link& l : model.links()) X_WL.push_back(poses.at(l.name));
  X_WB.push_back(poses.at("body/crate"));
  render::RenderOptions options;
  options.ground_height = 0;
  render::Renderer renderer(model, scene.bodies, options);
  render::CameraDef def;
  def.position = {8, -7, 5}, def.look_at = {0, 0, 1.2}, def.width = 160, def.height = 120;
  render::Frame still;
  renderer.render(X_WL, X_WB, render::Camera::create(def), render::RenderOutputs{}, still);
  CHECK(video_test::meanAbsDifference(video_test::decodeFrame(video, 5, 160, 120), still.colour) < 3.0);
}

TEST_CASE("replay names what it lacks: the folder's summary, the case, the camera, a link's poses",
          "[render][scenes][video][cli]") {
  tools_test::TempDir dir;
  const std::string scene_path = dir.write(
      "part.yaml", "name: part\nrobot: {urdf: toy_arm}\ncases:\n  - {name: a, set: [0, 0, 0], steps: 10}\n"
                   "  - {name: b, set: [0, 0, 0], steps: 10}\noutput: {links: [base]}\n");
  REQUIRE(tools_test::runCli({"run", scene_path, "--out", dir.path() + "/out"}).exit_code == 0);
  const std::string folder = dir.path() + "/out/part";
  tools_test::CliResult r = tools_test::runCli({"replay", dir.path() + "/nowhere", "--video", "v.mp4"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no summary.json") != std::string::npos);
  r = tools_test::runCli({"replay", folder, "--video", dir.path() + "/v.mp4"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--case is required: the log holds 2 cases (a, b)") != std::string::npos);
  r = tools_test::runCli({"replay", folder, "--case", "a", "--camera", "top", "--video", dir.path() + "/v.mp4"});
  CHECK(r.err.find("no camera 'top'") != std::string::npos);
  r = tools_test::runCli({"replay", folder, "--case", "a", "--video", dir.path() + "/v.mp4"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("logs no pose of link 'joint1_frame'") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/v.mp4"));
}
