// The batch runner: outputs complete or absent, deterministic for any number of workers, failures isolated,
// resumable, shardable and stoppable.
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "io/folder_lock.h"
#include "scenes/batch_plan.h"
#include "scenes/batch_runner.h"
#include "scenes/builtin_scene.h"
#include "scenes/scene_loader.h"

namespace fs = std::filesystem;

namespace {

struct TempDir {
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "robosandbox_scenes_XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path + "/" + name) << text;
    return path + "/" + name;
  }
  std::string path;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// a short toy-arm scene: a drive and a kinematic set, logged every 10 steps
std::string smallScene(const std::string& name, double q2) {
  return "name: " + name + "\nrobot:\n  urdf: toy_arm\ncases:\n  - name: reach\n    drive: [0.5, " +
         std::to_string(q2) + ", 0.2]\n    steps: 120\n    log_every: 10\n  - name: hold\n    set: [1, 0, 0]\n    steps: 5\n";
}

}  // namespace

TEST_CASE("the built-in scene drives the toy arm to Fig. 2 and writes complete logs", "[scenes][batch]") {
  TempDir out;
  scenes::BatchOptions options;
  options.out_dir = out.path;
  const scenes::BatchReport r = scenes::runBatch({{"<built-in>", scenes::builtinFig2Scene()}}, options);
  REQUIRE(r.scenes.size() == 1);
  const scenes::SceneReport& s = r.scenes[0];
  INFO(s.error);
  REQUIRE(s.status == scenes::SceneStatus::Passed);
  CHECK(r.exitCode() == 0);
  CHECK(s.cases == 5);
  CHECK(s.links_checked == 35);
  CHECK(s.position_error <= 1e-6);
  CHECK(s.rotation_error <= 1e-6);
  CHECK_THAT(s.figure, Catch::Matchers::StartsWith("Test with qpos: [0, 0, 0].\nLink base's pose is: "
                                                   "Pose([0, 0, 0], [1, 0, 0, 0]).\n"));
  CHECK_THAT(s.figure, Catch::Matchers::Contains(
                           "Link right_pad's pose is: Pose([1.80312, 3.40312, -0.2], [0.92388, 0, 0, -0.382683]).\n"));
  const std::string folder = out.path + "/" + s.name;
  CHECK_THAT(slurp(folder + "/poses.csv"), Catch::Matchers::StartsWith("scene,case,step,time,link,x,y,z,qw,qx,qy,qz,"));
  CHECK_THAT(slurp(folder + "/summary.json"), Catch::Matchers::Contains("\"passed\": true"));
}

TEST_CASE("a batch writes byte-identical logs with one worker and with two", "[scenes][batch]") {
  TempDir in, out1, out2;
  std::vector<scenes::SceneSource> sources;
  for (int i = 0; i < 4; ++i)
    sources.push_back({in.write("s" + std::to_string(i) + ".yaml", smallScene("s" + std::to_string(i), 0.1 * i)), ""});
  scenes::BatchOptions options;
  options.out_dir = out1.path;
  options.jobs = 1;
  REQUIRE(scenes::runBatch(sources, options).exitCode() == 0);
  options.out_dir = out2.path;
  options.jobs = 2;
  REQUIRE(scenes::runBatch(sources, options).exitCode() == 0);
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out1.path)) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = fs::relative(entry.path(), out1.path).string();
    INFO(rel);
    CHECK(slurp(entry.path().string()) == slurp(out2.path + "/" + rel));
    ++compared;
  }
  CHECK(compared == 4 * 4);  // poses.csv, poses.jsonl, joints.csv, summary.json per scene
}

TEST_CASE("a scene that cannot be run fails alone and the others complete", "[scenes][batch]") {
  TempDir in, out;
  const std::string good = in.write("good.yaml", smallScene("good", 0.2));
  const std::string bad = in.write("bad.yaml", "robot:\n  urdf: toy_arm\ncases:\n  - name: x\n    drive: [0, 0]\n");
  scenes::BatchOptions options;
  options.out_dir = out.path;
  const scenes::BatchReport r = scenes::runBatch({{bad, ""}, {good, ""}}, options);
  REQUIRE(r.scenes.size() == 2);
  CHECK(r.scenes[0].status == scenes::SceneStatus::Error);
  CHECK_THAT(r.scenes[0].error, Catch::Matchers::Contains("bad.yaml:5:"));
  CHECK_THAT(r.scenes[0].error, Catch::Matchers::Contains("expected 3 joint values, got 2"));
  CHECK(r.scenes[1].status == scenes::SceneStatus::Passed);
  CHECK(fs::exists(out.path + "/good/summary.json"));
  CHECK_FALSE(fs::exists(out.path + "/bad"));
  CHECK(r.exitCode() == 2);
}

TEST_CASE("scenes load on every worker, and errors and duplicate names are reported in the order given",
          "[scenes][batch]") {
  TempDir in, out;
  std::vector<scenes::SceneSource> sources;
  for (int i = 0; i < 6; ++i) {
    const std::string name = "s" + std::to_string(i);
    sources.push_back({in.write(name + ".yaml", smallScene(name, 0.1 * i)), ""});
  }
  sources[2] = {in.write("again.yaml", smallScene("s0", 0.3)), ""};  // the name of s0.yaml
  sources[4] = {in.write("broken.yaml", "robot: {urdf: toy_arm}\ncases:\n  - {name: x, drive: [0]}\n"), ""};
  sources.push_back({in.write("late.yaml", smallScene("s0", 0.4)), ""});  // s0 a third time
  for (int jobs : {1, 2}) {
    INFO(jobs << " workers");
    std::ostringstream progress;
    scenes::BatchOptions options;
    options.out_dir = out.path + "/" + std::to_string(jobs);
    options.jobs = jobs;
    options.progress = &progress;
    const scenes::BatchReport r = scenes::runBatch(sources, options);
    REQUIRE(r.scenes.size() == 7);
    CHECK(r.scenes[0].status == scenes::SceneStatus::Passed);  // the first with the name keeps it
    CHECK(r.scenes[2].status == scenes::SceneStatus::Error);
    CHECK_THAT(r.scenes[2].error, Catch::Matchers::Contains("again.yaml: scene name 's0' is also the name of") &&
                                      Catch::Matchers::Contains("s0.yaml"));
    CHECK(r.scenes[4].status == scenes::SceneStatus::Error);
    CHECK_THAT(r.scenes[4].error, Catch::Matchers::Contains("broken.yaml:3:"));
    CHECK(r.scenes[6].status == scenes::SceneStatus::Error);
    CHECK_THAT(r.scenes[6].error, Catch::Matchers::Contains("late.yaml: scene name 's0'"));
    for (int i : {1, 3, 5}) CHECK(r.scenes[static_cast<size_t>(i)].status == scenes::SceneStatus::Passed);
    // the errors are announced in the order of the files, each as its scene is reached
    const std::string text = progress.str();
    const size_t again = text.find("again.yaml: ERROR"), broken = text.find("broken.yaml: ERROR"),
                 late = text.find("late.yaml: ERROR");
    REQUIRE(again != std::string::npos);
    REQUIRE(broken != std::string::npos);
    REQUIRE(late != std::string::npos);
    CHECK(again < broken);
    CHECK(broken < late);
    if (jobs == 1) CHECK(text.find("s0: PASS") < again);  // one worker: scene by scene, in the order given
  }
}

TEST_CASE("resume skips scenes whose outputs are complete and reruns the ones that changed", "[scenes][batch]") {
  TempDir in, out;
  const std::string a = in.write("a.yaml", smallScene("a", 0.1));
  const std::string b = in.write("b.yaml", smallScene("b", 0.2));
  scenes::BatchOptions options;
  options.out_dir = out.path;
  REQUIRE(scenes::runBatch({{a, ""}, {b, ""}}, options).exitCode() == 0);
  in.write("b.yaml", smallScene("b", 0.3));  // b's inputs change, a's do not
  fs::remove(out.path + "/a/poses.jsonl");    // and a third scene's outputs are incomplete
  const std::string c = in.write("c.yaml", smallScene("c", 0.4));
  REQUIRE(scenes::runBatch({{c, ""}}, options).exitCode() == 0);
  fs::remove(out.path + "/c/summary.json");
  options.resume = true;
  const scenes::BatchReport r = scenes::runBatch({{a, ""}, {b, ""}, {c, ""}}, options);
  CHECK(r.scenes[0].status == scenes::SceneStatus::Passed);  // a lost a file: run again
  CHECK(r.scenes[1].status == scenes::SceneStatus::Passed);  // b changed: run again
  CHECK(r.scenes[2].status == scenes::SceneStatus::Passed);  // c has no summary: run again
  const scenes::BatchReport again = scenes::runBatch({{a, ""}, {b, ""}, {c, ""}}, options);
  for (const auto& s : again.scenes) CHECK(s.status == scenes::SceneStatus::Skipped);
  CHECK(again.exitCode() == 0);
}

TEST_CASE("resume runs a scene that failed before again and skips one that passed, which counts as passed",
          "[scenes][batch]") {
  TempDir in, out;
  const std::string good = in.write("good.yaml", smallScene("good", 0.2));
  // a drive too short to settle: it ends far from its target and fails its check
  const std::string bad = in.write("bad.yaml", "name: bad\nrobot:\n  urdf: toy_arm\ncases:\n  - name: reach\n"
                                               "    drive: [3, 1, 0.9]\n    steps: 10\n");
  scenes::BatchOptions options;
  options.out_dir = out.path;
  const scenes::BatchReport first = scenes::runBatch({{good, ""}, {bad, ""}}, options);
  REQUIRE(first.scenes[0].status == scenes::SceneStatus::Passed);
  REQUIRE(first.scenes[1].status == scenes::SceneStatus::Failed);
  REQUIRE(first.exitCode() == 1);
  options.resume = true;
  std::ostringstream progress;
  options.progress = &progress;
  const scenes::BatchReport again = scenes::runBatch({{good, ""}, {bad, ""}}, options);
  CHECK(again.scenes[1].status == scenes::SceneStatus::Failed);  // run again, and failed again
  CHECK_THAT(slurp(out.path + "/bad/summary.json"), Catch::Matchers::Contains("\"passed\": false"));
  CHECK(again.exitCode() == 1);
  // the skipped scene reports what its passing run found
  const scenes::SceneReport& skipped = again.scenes[0];
  CHECK(skipped.status == scenes::SceneStatus::Skipped);
  CHECK_THAT(skipped.note, Catch::Matchers::StartsWith("passed before with the same inputs"));
  CHECK(skipped.steps == first.scenes[0].steps);
  CHECK(skipped.links_checked == first.scenes[0].links_checked);
  CHECK(skipped.position_error == first.scenes[0].position_error);
  CHECK(skipped.rotation_error == first.scenes[0].rotation_error);
  CHECK_THAT(progress.str(), Catch::Matchers::Contains("good: SKIPPED: passed before with the same inputs"));
  options.progress = nullptr;
  const scenes::BatchReport alone = scenes::runBatch({{good, ""}}, options);
  CHECK(alone.scenes[0].status == scenes::SceneStatus::Skipped);
  CHECK(alone.exitCode() == 0);
}

TEST_CASE("resume runs a scene again when one of its snapshot images is missing", "[scenes][batch]") {
  TempDir in, out;
  const std::string path = in.write(
      "shots.yaml", "name: shots\nrobot:\n  urdf: toy_arm\ncases:\n  - name: hold\n    set: [0, 0, 0]\n"
                    "    steps: 20\n    snapshots: {times: [0.0125], every: 8, at_end: true}\ncameras:\n"
                    "  - {name: front}\n  - {name: side, position: [6.5, 6.5, 5]}\n");
  // a stand-in for the renderer's snapshot handler: an image file per camera, named as the real one names it
  std::vector<long> steps;
  std::vector<std::string> images;
  scenes::BatchOptions options;
  options.out_dir = out.path;
  options.snapshots = [&](const scenes::SceneDef& scene, const robot::Model&, const std::string& folder) {
    return scenes::SnapshotFn([&, cameras = scene.cameras, folder](const scenes::CaseDef& c, long step,
                                                                  const std::vector<robot::Pose>&,
                                                                  const std::vector<robot::Pose>&) {
      steps.push_back(step);
      for (const world::CameraDef& camera : cameras) {
        images.push_back(folder + "/" + c.name + "_" + std::to_string(step) + "_" + camera.name + ".png");
        std::ofstream(images.back()) << "png";
      }
    });
  };
  REQUIRE(scenes::runBatch({{path, ""}}, options).exitCode() == 0);
  // 0.0125 s is step 3 at 1/240 s; every 8 steps from 0; the last step
  CHECK(steps == std::vector<long>{0, 3, 8, 16, 20});
  CHECK(steps == scenes::snapshotSteps(scenes::loadSceneFile(path).cases[0], 1.0 / 240));
  REQUIRE(images.size() == 10);
  CHECK(fs::exists(out.path + "/shots/hold_8_side.png"));

  options.resume = true;
  steps.clear();
  images.clear();
  CHECK(scenes::runBatch({{path, ""}}, options).scenes[0].status == scenes::SceneStatus::Skipped);
  CHECK(images.empty());
  fs::remove(out.path + "/shots/hold_8_side.png");
  const scenes::BatchReport again = scenes::runBatch({{path, ""}}, options);
  CHECK(again.scenes[0].status == scenes::SceneStatus::Passed);  // run again: the image is back
  CHECK(images.size() == 10);
  CHECK(fs::exists(out.path + "/shots/hold_8_side.png"));
  // without a renderer a run writes no images, so missing ones do not make it run again
  fs::remove(out.path + "/shots/hold_8_side.png");
  options.snapshots = nullptr;
  CHECK(scenes::runBatch({{path, ""}}, options).scenes[0].status == scenes::SceneStatus::Skipped);
}

TEST_CASE("shards split a batch into disjoint parts that cover it, whatever the order", "[scenes][batch]") {
  std::vector<scenes::SceneSource> all;
  for (int i = 0; i < 40; ++i) all.push_back({"scenes/s" + std::to_string(i) + ".yaml", ""});
  std::vector<scenes::SceneSource> reversed(all.rbegin(), all.rend());
  std::set<std::string> seen;
  size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    const auto part = scenes::selectShard(all, k, 3);
    const auto part_reversed = scenes::selectShard(reversed, k, 3);
    CHECK(part.size() == part_reversed.size());
    CHECK_FALSE(part.empty());
    for (const auto& s : part) seen.insert(s.path);
    total += part.size();
  }
  CHECK(total == all.size());
  CHECK(seen.size() == all.size());
}

TEST_CASE("a stop request ends the batch and leaves no partial output", "[scenes][batch]") {
  TempDir in, out;
  const std::string longer =
      in.write("long.yaml", "robot:\n  urdf: toy_arm\ncases:\n  - name: hold\n    set: [0, 0, 0]\n    steps: 100000000\n");
  std::atomic<bool> stop{false};
  scenes::BatchOptions options;
  options.out_dir = out.path;
  options.stop = &stop;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const scenes::BatchReport r = scenes::runBatch({{longer, ""}}, options);
  stopper.join();
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30));
  CHECK(r.interrupted);
  CHECK(r.exitCode() == 130);
  CHECK(r.scenes[0].status == scenes::SceneStatus::Interrupted);
  CHECK(fs::is_empty(out.path));
}

TEST_CASE("output.contacts writes contacts.csv, where boxes on the ground weigh what they should within 1%",
          "[scenes][batch][contacts]") {
  TempDir out;
  const std::string scene = out.write("crates.yaml",
                                      "name: crates\nrobot:\n  urdf: toy_arm\n  base: {position: [0, 0, 5]}\n"
                                      "world:\n  ground: {height: 0}\n"
                                      "bodies:\n"
                                      "  - {name: small, shape: box, size: [0.2, 0.2, 0.2], mass: 2, position: [3, 0, 0.1]}\n"
                                      "  - {name: big, shape: box, size: [0.5, 0.5, 0.5], mass: 30, position: [-3, 0, 0.25]}\n"
                                      "output:\n  contacts: true\n"
                                      "cases:\n  - {name: rest, set: [0, 0, 0], steps: 240, log_every: 240}\n");
  scenes::BatchOptions options;
  options.out_dir = out.path + "/out";
  const scenes::BatchReport r = scenes::runBatch({{scene, ""}}, options);
  INFO(r.scenes[0].error);
  REQUIRE(r.exitCode() == 0);
  std::istringstream csv(slurp(options.out_dir + "/crates/contacts.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "scene,case,step,time,a,b,x,y,z,nx,ny,nz,normal_force,friction_force");
  std::map<std::string, double> weight;  // at the last step, per body
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
    REQUIRE(f.size() == 14);
    CHECK(f[0] == "crates");
    CHECK(f[1] == "rest");
    CHECK(f[5] == "ground");
    CHECK(std::stod(f[11]) == Approx(1.0));  // up, out of the ground
    if (f[2] == "240") weight[f[4]] += std::stod(f[12]);
    ++rows;
  }
  CHECK(rows >= 2);
  CHECK(weight["body/small"] == Approx(2 * 9.81).epsilon(0.01));
  CHECK(weight["body/big"] == Approx(30 * 9.81).epsilon(0.01));

  // a rerun without contacts drops the file
  std::string text = slurp(scene);
  text.replace(text.find("contacts: true"), 14, "contacts: false");
  std::ofstream(scene) << text;
  REQUIRE(scenes::runBatch({{scene, ""}}, options).exitCode() == 0);
  CHECK_FALSE(fs::exists(options.out_dir + "/crates/contacts.csv"));
}

TEST_CASE("a scene whose free body diverges fails, names the body and writes only finite numbers",
          "[scenes][batch][divergence]") {
  TempDir out;
  const std::string scene = out.write("wild.yaml",
                                      "name: wild\nrobot:\n  urdf: toy_arm\n"
                                      "world:\n  ground: {height: 0}\n"
                                      "bodies:\n"
                                      "  - {name: rocket, shape: sphere, radius: 0.1, position: [3, 0, 0.1], "
                                      "velocity: [1e300, 0, -1e300]}\n"
                                      "cases:\n  - {name: go, set: [0, 0, 0], steps: 20, log_every: 1}\n");
  scenes::BatchOptions options;
  options.out_dir = out.path + "/out";
  const scenes::BatchReport r = scenes::runBatch({{scene, ""}}, options);
  CHECK(r.exitCode() == 1);
  REQUIRE(r.scenes.size() == 1);
  REQUIRE(r.scenes[0].case_lines.size() == 1);
  CHECK_THAT(r.scenes[0].case_lines[0], Catch::Contains("DIVERGED after"));
  CHECK_THAT(r.scenes[0].case_lines[0], Catch::Contains("body 'rocket' at"));
  const std::string summary = slurp(options.out_dir + "/wild/summary.json");
  CHECK_THAT(summary, Catch::Contains("\"diverged\": true"));
  CHECK_THAT(summary, Catch::Contains("\"divergence\": \"body 'rocket' at"));
  for (const char* file : {"/wild/poses.jsonl", "/wild/poses.csv", "/wild/summary.json"}) {
    const std::string text = slurp(options.out_dir + file);
    CHECK(text.find("nan") == std::string::npos);
    CHECK(text.find("inf") == std::string::npos);
  }
}

TEST_CASE("a scene whose folder another run is writing is refused at once, and that run's files are left alone",
          "[scenes][batch][lock]") {
  TempDir out;
  const std::string a = out.write("a.yaml", smallScene("a", 0.1)), b = out.write("b.yaml", smallScene("b", 0.2));
  scenes::BatchOptions options;
  options.out_dir = out.path + "/out";
  // another run holds b's folder and has a temporary file in it
  const io::FolderLock other(options.out_dir + "/b");
  std::ofstream(options.out_dir + "/b/poses.csv.tmp.ABC123") << "half written";
  const scenes::BatchReport r = scenes::runBatch({{a, ""}, {b, ""}}, options);
  CHECK(r.exitCode() == 2);
  REQUIRE(r.scenes.size() == 2);
  CHECK(r.scenes[0].status == scenes::SceneStatus::Passed);
  CHECK(r.scenes[1].status == scenes::SceneStatus::Error);
  CHECK_THAT(r.scenes[1].error, Catch::Contains("another run is writing this folder"));
  CHECK(fs::exists(options.out_dir + "/b/poses.csv.tmp.ABC123"));
}

TEST_CASE("a scene whose logs would run to a terabyte is refused before it starts, naming the cure",
          "[scenes][batch][limits]") {
  TempDir out;
  const std::string scene = out.write("huge.yaml", "name: huge\nrobot: {urdf: toy_arm}\n"
                                                   "cases:\n  - {name: long, set: [0, 0, 0], steps: 100000000, "
                                                   "log_every: 1}\n");
  scenes::BatchOptions options;
  options.out_dir = out.path + "/out";
  const auto t0 = std::chrono::steady_clock::now();
  const scenes::BatchReport r = scenes::runBatch({{scene, ""}}, options);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
  CHECK(r.exitCode() == 2);
  CHECK_THAT(r.scenes[0].error, Catch::Contains("huge: would write about "));
  CHECK_THAT(r.scenes[0].error, Catch::Contains("GB of logs and snapshots (more than 20 GB); log less often "
                                                "(log_every), take fewer snapshots, or pass --allow-large"));
  CHECK_FALSE(fs::exists(options.out_dir + "/huge"));
  // the estimate grows with what is logged
  const scenes::SceneDef s = scenes::loadSceneFile(scene);
  CHECK(scenes::estimateOutputBytes(s, 7, 3) > 5e11);  // 1e8 rows of 7 links and 3 joints
}

TEST_CASE("a folder where a scene writes its summary is the user's: the scene is refused and the folder kept",
          "[scenes][batch]") {
  TempDir in, out;
  const std::string scene = in.write("s.yaml", smallScene("s", 0.2));
  fs::create_directories(out.path + "/s/summary.json");
  scenes::BatchOptions options;
  options.out_dir = out.path;
  const scenes::BatchReport r = scenes::runBatch({{scene, ""}}, options);
  CHECK(r.scenes[0].status == scenes::SceneStatus::Error);
  CHECK_THAT(r.scenes[0].error, Catch::Matchers::Contains("/s/summary.json: is a folder"));
  CHECK(fs::is_directory(out.path + "/s/summary.json"));
  CHECK(r.exitCode() == 2);
}

TEST_CASE("resume runs a scene again when a file is damaged, even at the same size", "[scenes][batch]") {
  TempDir in, out;
  const std::string a = in.write("a.yaml", smallScene("a", 0.1));
  scenes::BatchOptions options;
  options.out_dir = out.path;
  REQUIRE(scenes::runBatch({{a, ""}}, options).exitCode() == 0);
  const std::string summary = slurp(out.path + "/a/summary.json");
  CHECK_THAT(summary, Catch::Matchers::Contains("\"outputs\"") && Catch::Matchers::Contains("\"fnv1a64\""));
  options.resume = true;
  REQUIRE(scenes::runBatch({{a, ""}}, options).scenes[0].status == scenes::SceneStatus::Skipped);
  // one digit of the log changed in place: same size, other bytes
  std::string poses = slurp(out.path + "/a/poses.csv");
  const std::size_t digit = poses.find_last_of("123456789");
  poses[digit] = poses[digit] == '1' ? '2' : '1';
  std::ofstream(out.path + "/a/poses.csv", std::ios::binary) << poses;
  CHECK(scenes::runBatch({{a, ""}}, options).scenes[0].status == scenes::SceneStatus::Passed);  // run again
  CHECK(scenes::runBatch({{a, ""}}, options).scenes[0].status == scenes::SceneStatus::Skipped);
  // a truncated joint log
  fs::resize_file(out.path + "/a/joints.csv", 10);
  CHECK(scenes::runBatch({{a, ""}}, options).scenes[0].status == scenes::SceneStatus::Passed);
  CHECK(slurp(out.path + "/a/summary.json") == summary);  // the rerun writes the same files
}

TEST_CASE("a batch's results kept on disk read back as recorded and give the same summary table",
          "[scenes][batch]") {
  scenes::BatchReport report;
  scenes::SceneReport a;
  a.source = "scenes/a.yaml";
  a.name = "a";
  a.status = scenes::SceneStatus::Passed;
  a.cases = 2;
  a.steps = 125;
  a.position_error = 1.5e-16;
  a.rotation_error = 2.5e-17;
  a.dynamics_error = 0.004;
  a.wall_time = 0.25;
  a.figure = "Test with qpos: [0, 0, 0].\n";
  a.files = {"out/a/poses.csv", "out/a/summary.json"};
  a.case_lines = {"  case reach (drive [0.5, 0.1, 0.2]): settled in 0.2 s, largest deviation 1e-16 m, 2e-17 rad"};
  a.warnings = {"toy_arm:3: warning: something"};
  scenes::SceneReport broken;
  broken.source = "scenes/a_scene_with_a_long_file_name.yaml";
  broken.error = "scenes/a_scene_with_a_long_file_name.yaml:3:5: expected 3 joint values, got 2";
  scenes::SceneReport skipped = a;
  skipped.name = "c";
  skipped.status = scenes::SceneStatus::Skipped;
  skipped.note = "passed before with the same inputs, and its outputs are all there";
  report.scenes = {a, broken, skipped};
  scenes::BatchResults results;
  for (std::size_t i : {std::size_t{2}, std::size_t{0}, std::size_t{1}}) results.put(i, report.scenes[i]);  // in the order the scenes end
  REQUIRE(results.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const scenes::SceneReport got = results.at(i), want = report.scenes[i];
    CHECK(got.source == want.source);
    CHECK(got.name == want.name);
    CHECK(got.status == want.status);
    CHECK(got.error == want.error);
    CHECK(got.note == want.note);
    CHECK(got.cases == want.cases);
    CHECK(got.steps == want.steps);
    CHECK(got.position_error == want.position_error);
    CHECK(got.dynamics_error == want.dynamics_error);
    CHECK(got.figure == want.figure);
    CHECK(got.files == want.files);
    CHECK(got.case_lines == want.case_lines);
    CHECK(got.warnings == want.warnings);
  }
  std::ostringstream table;
  scenes::writeSummaryTable(results, table);
  CHECK(table.str() == scenes::formatSummaryTable(report));
  CHECK_THAT(table.str(), Catch::Matchers::Contains("\nscenes/a_scene_with_a_long_file_name.yaml      0 "));
  CHECK(results.exitCode() == report.exitCode());
  CHECK(results.exitCode() == 2);
}
