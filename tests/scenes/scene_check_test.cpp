#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <random>
#include <regex>
#include <sstream>

#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "scene_test_util.h"
#include "scenes/batch_loading.h"
#include "scenes/scene_loader.h"
#include "toy_arm_job.h"

using scene_test::loadError;
using scene_test::readText;
using scene_test::ScratchDir;
using scene_test::withRobot;

namespace {

const robot::Model& toyArmUrdf() {
  static const robot::Model model = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/toy_arm.urdf");
  return model;
}

// the message of the SceneError checkSceneAgainstModel throws for the scene text, "passed" if none
std::string checkError(const std::string& yaml) {
  const scenes::SceneDef scene = scenes::loadSceneString(yaml, "scene.yaml", ".");
  try {
    scenes::checkSceneAgainstModel(scene, toyArmUrdf());
    return "passed";
  } catch (const scenes::SceneError& e) {
    return e.what();
  }
}

std::string fileError(const std::string& path) {
  try {
    scenes::loadSceneFile(path);
    return "loaded";
  } catch (const scenes::SceneError& e) {
    return e.what();
  }
}

}  // namespace

TEST_CASE("scene check names the line and column of a wrong number of joint values", "[scenes][loader]") {
  CHECK(
      checkError(withRobot("cases:\n  - {name: a, drive: [0, 0]}\n")) ==
      "scene.yaml:4:22: case 'a': drive: expected 3 joint values, got 2 (toy_arm's joints in q order: joint1, joint2, "
      "joint3)");
  CHECK(checkError(withRobot("cases:\n  - {name: a, drive: [0, 0, 0], start: [0, 0, 0, 0]}\n")) ==
        "scene.yaml:4:40: case 'a': start: expected 3 joint values, got 4 (toy_arm's joints in q order: joint1, "
        "joint2, joint3)");
  CHECK(checkError(withRobot("cases:\n  - {name: p, passive: {q: [0, 0, 0], qvel: [1]}}\n")) ==
        "scene.yaml:4:45: case 'p': passive qvel: expected 3 joint values, got 1 (toy_arm's joints in q order: "
        "joint1, joint2, joint3)");
  CHECK(checkError(withRobot("cases:\n  - name: t\n    trajectory:\n      waypoints:\n        - {time: 0, q: [0, 0, "
                             "0]}\n        - {time: 1, q: [0, 0]}\n")) ==
        "scene.yaml:8:11: case 't': waypoint 2: expected 3 joint values, got 2 (toy_arm's joints in q order: joint1, "
        "joint2, joint3)");
}

TEST_CASE("scene check names the value outside its joint's limits", "[scenes][loader]") {
  CHECK(checkError(withRobot("cases:\n  - {name: a, drive: [0, 0, 1.5]}\n")) ==
        "scene.yaml:4:29: case 'a': drive: joint 'joint3' value 1.5 is outside its limits [-1, 1]");
  CHECK(checkError(withRobot("cases:\n  - {name: a, set: [-pi/6, 0, 0]}\n")) ==
        "scene.yaml:4:21: case 'a': set: joint 'joint1' value -0.5235987755982988 is outside its limits [0, "
        "6.283185307179586]");
  CHECK(checkError(withRobot("cases:\n  - {name: a, drive: [0, 0, 0], start: [0, 2, 0]}\n")) ==
        "scene.yaml:4:44: case 'a': start: joint 'joint2' value 2 is outside its limits [-1.5707963267948966, "
        "1.5707963267948966]");
  CHECK(checkError(withRobot("cases:\n  - {name: t, trajectory: {waypoints: [{time: 0, q: [0, 0, 0]}, {time: 1, q: [7, "
                             "0, 0]}]}}\n")) ==
        "scene.yaml:4:79: case 't': waypoint 2: joint 'joint1' value 7 is outside its limits [0, 6.283185307179586]");
  // the limits themselves are inside, 2pi included
  CHECK(checkError(withRobot("cases:\n  - {name: a, set: [2pi, pi/2, -1]}\n")) == "passed");
  // velocities have no position limits
  CHECK(checkError(withRobot("cases:\n  - {name: p, passive: {q: [0, 0, 0], qvel: [-5, 0, 9]}}\n")) == "passed");
}

TEST_CASE("scene check refuses non-finite joint values of a scene built in code", "[scenes][loader]") {
  scenes::SceneDef scene;
  scene.source = "code";
  scenes::CaseDef c;
  c.name = "n";
  c.q = Eigen::Vector3d(0, std::nan(""), 0);
  scene.cases.push_back(c);
  try {
    scenes::checkSceneAgainstModel(scene, toyArmUrdf());
    FAIL("a NaN joint value passed the check");
  } catch (const scenes::SceneError& e) {
    CHECK(std::string(e.what()) == "code: case 'n': drive: joint 'joint2' value nan is not a finite number");
  }
}

TEST_CASE("scene check refuses an unknown output link and suggests the closest", "[scenes][loader]") {
  const std::string cases = withRobot("cases:\n  - {name: a, set: [0, 0, 0]}\n");
  CHECK(checkError(cases + "output: {links: [base, lnk1]}\n") ==
        "scene.yaml:5:24: output.links: no link 'lnk1' in toy_arm (did you mean 'link1'?)");
  CHECK(checkError(cases + "output: {links: [wrist]}\n") ==
        "scene.yaml:5:18: output.links: no link 'wrist' in toy_arm (links: base, joint1_frame, link1, joint2_frame, "
        "link2, link3, end_effector, left_pad, right_pad)");
  CHECK(checkError(cases + "output: {links: [joint1_frame, right_pad]}\n") == "passed");
}

TEST_CASE("the example scenes in scenes/examples/ load and pass the check against their robots", "[scenes][loader]") {
  const std::filesystem::path dir = std::filesystem::path(ROBOSANDBOX_SOURCE_DIR) / "scenes" / "examples";
  for (const char* name : {"toy_arm_fig2.yaml", "toy_arm_sweep.yaml", "playground.yaml"}) {
    INFO(name);
    const scenes::SceneDef scene = scenes::loadSceneFile((dir / name).string());
    CHECK(scene.name == std::filesystem::path(name).stem().string());
    CHECK(scene.robot == "toy_arm");
    CHECK_NOTHROW(scenes::checkSceneAgainstModel(scene, toyArmUrdf()));
    CHECK_NOTHROW(scenes::checkSceneAgainstModel(scene, robot::toyArmModel()));
  }
  // every other scene file there loads too, and fits the robot it names
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    const scenes::SceneDef scene = scenes::loadSceneFile(entry.path().string());
    if (scene.robot != "toy_arm")
      CHECK_NOTHROW(scenes::checkSceneAgainstModel(scene, robot::loadUrdfFile(scene.robot)));
  }
}

TEST_CASE("the Fig. 2 scene holds the built-in job's configurations exactly", "[scenes][loader]") {
  const scenes::SceneDef scene = scenes::loadSceneFile(ROBOSANDBOX_SOURCE_DIR "/scenes/examples/toy_arm_fig2.yaml");
  const std::vector<scene_test::JobCase> job = scene_test::toyArmJobCases();
  REQUIRE(scene.cases.size() == job.size());
  for (std::size_t i = 0; i < job.size(); ++i) {
    INFO("case " << i);
    CHECK(scene.cases[i].mode == scenes::CaseMode::Drive);
    CHECK(scene.cases[i].q == Eigen::VectorXd(job[i].q));
    CHECK(scene.cases[i].start.size() == 0);
    CHECK(scene.cases[i].steps == 480);
    CHECK(scene.cases[i].tolerance == 1e-6);
    CHECK(scene.cases[i].check);
  }
  CHECK(scene.output.links ==
        std::vector<std::string>(robot::kToyArmFigureLinks.begin(), robot::kToyArmFigureLinks.end()));
  CHECK(scene.output.print_poses);
  CHECK_FALSE(scene.world.ground.enabled);
  CHECK(scene.world.timestep == 1.0 / 240.0);
}

TEST_CASE("scene loader resolves a relative URDF path against the scene's folder and refuses a missing one",
          "[scenes][loader]") {
  ScratchDir dir("urdf");
  std::filesystem::create_directories(dir.path() / "robots");
  std::filesystem::create_directories(dir.path() / "scenes");
  std::filesystem::copy_file(ROBOSANDBOX_ASSETS_DIR "/toy_arm.urdf", dir.path() / "robots" / "arm.urdf");
  const std::string head = "robot:\n  urdf: ";
  const std::string cases = "\ncases:\n  - {name: a, set: [0, 0, 0]}\n";

  const std::string good = dir.write("scenes/good.yaml", head + "../robots/arm.urdf" + cases);
  const scenes::SceneDef scene = scenes::loadSceneFile(good);
  CHECK(scene.robot == (dir.path() / "robots" / "arm.urdf").lexically_normal().string());
  CHECK_NOTHROW(scenes::checkSceneAgainstModel(scene, robot::loadUrdfFile(scene.robot)));

  const std::string missing = dir.write("scenes/missing.yaml", head + "arm.urdf" + cases);
  CHECK(fileError(missing) == missing + ":2:9: urdf: robot file 'arm.urdf' not found (looked for " +
                                  (dir.path() / "scenes" / "arm.urdf").string() + "); built-in robots: toy_arm");
  const std::string typo = dir.write("scenes/typo.yaml", head + "toy_amr" + cases);
  CHECK(fileError(typo) == typo + ":2:9: urdf: robot file 'toy_amr' not found (looked for " +
                               (dir.path() / "scenes" / "toy_amr").string() + ") (did you mean 'toy_arm'?)");
  const std::string folder = dir.write("scenes/folder.yaml", head + "../robots" + cases);
  CHECK(fileError(folder) == folder + ":2:9: urdf: robot file '../robots' is a directory");
  const std::string nul = dir.write("scenes/nul.yaml", head + "\"../robots/arm.urdf\\0.txt\"" + cases);
  CHECK(fileError(nul) == nul + ":2:9: urdf: a URDF path must be at most 4096 characters long and hold no NUL character");
}

TEST_CASE("scene loader refuses a missing, oversized or non-regular scene file without reading it",
          "[scenes][loader]") {
  ScratchDir dir("files");
  const std::string missing = (dir.path() / "nope.yaml").string();
  CHECK(fileError(missing) == missing + ": no such file");
  CHECK(fileError(dir.path().string()) == dir.path().string() + ": is a directory, not a scene file");

  const std::string big = dir.write("big.yaml", "");
  std::filesystem::resize_file(big, scenes::kMaxSceneFileBytes + 1);
  CHECK(fileError(big) == big + ": file is " + std::to_string(scenes::kMaxSceneFileBytes + 1) +
                          " bytes, larger than the limit of " + std::to_string(scenes::kMaxSceneFileBytes) + " bytes");
  CHECK(loadError(std::string(scenes::kMaxSceneFileBytes + 1, ' ')) ==
        "scene.yaml: is larger than the 16 MiB a scene may hold");

  // a FIFO with no writer would block a plain open forever; the loader must refuse it at once
  const std::string fifo = (dir.path() / "pipe.yaml").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  auto result = std::async(std::launch::async, [&] { return fileError(fifo); });
  const bool finished = result.wait_for(std::chrono::seconds(10)) == std::future_status::ready;
  if (!finished) {
    const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // releases a reader blocked in open
    if (writer >= 0) ::close(writer);
  }
  REQUIRE(finished);
  CHECK(result.get() == fifo + ": is a FIFO, not a scene file");

  const std::string named = dir.write("my-scene.v2.yaml", withRobot("cases:\n  - {name: a, set: [0, 0, 0]}\n"));
  const scenes::SceneDef scene = scenes::loadSceneFile(named);
  CHECK(scene.name == "my-scene.v2");
  CHECK(scene.source == named);
}

TEST_CASE("scene loader defaults the scene name to a safe form of the source's stem", "[scenes][loader]") {
  const std::string text = withRobot("cases:\n  - {name: a, set: [0, 0, 0]}\n");
  CHECK(scenes::loadSceneString(text, "<built-in>", ".").name == "built-in");
  CHECK(scenes::loadSceneString(text, "dir/two words.yaml", ".").name == "two_words");
  CHECK(scenes::loadSceneString(text, "dir/.hidden.yaml", ".").name == "hidden");
  CHECK(scenes::loadSceneString(text, "", ".").name == "scene");
}

TEST_CASE("scene loader refuses a scene with too many nodes or expanding through aliases", "[scenes][loader]") {
  std::string many = withRobot("cases:\n  - {name: a, set: [0");
  for (int i = 0; i < 250000; ++i) many += ", 0";
  many += "]}\n";
  CHECK(loadError(many) == "scene.yaml:4:599985: the scene holds more than 200000 YAML nodes");

  // 2000 cases, each an alias of the same 1000 values: 2 million values from a 60 kB file
  std::string bomb = withRobot("cases:\n  - {name: c0, set: &q [0");
  for (int i = 1; i < 1000; ++i) bomb += ", 0";
  bomb += "]}\n";
  for (int i = 1; i < 2000; ++i) bomb += "  - {name: c" + std::to_string(i) + ", set: *q}\n";
  const std::string error = loadError(bomb);
  CHECK_THAT(error, Catch::Matches(
                        R"(scene\.yaml:\d+:\d+: the scene expands to more than 1000000 values \(through aliases\))"));
}

TEST_CASE("scene loader reports every mutation of a valid scene as a SceneError with a position, never crashing",
          "[scenes][loader]") {
  const std::string base = readText(ROBOSANDBOX_SOURCE_DIR "/scenes/examples/playground.yaml");
  REQUIRE(base.size() > 1000);
  const std::string alphabet = "[]{}:,-&*!|>'\"#%? \n\t0123456789.eE+-pi~";
  std::mt19937 rng(20240605);
  const std::regex positioned(R"(fuzz\.yaml(:\d+:\d+)?: .+)");
  int loaded = 0, refused = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::string text = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text.erase(at, 1 + rng() % 8);
          break;
        case 1:
          text.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        case 2:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        default:
          text.resize(at);
          break;
      }
      if (text.empty()) text = "x";
    }
    try {
      scenes::loadSceneString(text, "fuzz.yaml", ROBOSANDBOX_SOURCE_DIR "/scenes/examples");
      ++loaded;
    } catch (const scenes::SceneError& err) {
      ++refused;
      const std::string message = err.what();
      if (!std::regex_match(message, positioned) || message.find('\n') != std::string::npos) {
        INFO(text);
        FAIL("badly formed message: " << message);
      }
    } catch (const std::exception& other) {
      INFO(text);
      FAIL("not a SceneError: " << other.what());
    }
  }
  CHECK(refused > 500);
  CHECK(loaded > 0);
}

TEST_CASE("the full example of scenes/README.md loads and passes the check against the toy arm", "[scenes][loader]") {
  const std::string readme = readText(ROBOSANDBOX_SOURCE_DIR "/scenes/README.md");
  const std::size_t begin = readme.find("```yaml\n");
  REQUIRE(begin != std::string::npos);
  const std::size_t end = readme.find("```", begin + 8);
  REQUIRE(end != std::string::npos);
  const scenes::SceneDef scene = scenes::loadSceneString(readme.substr(begin + 8, end - begin - 8), "README.md", ".");
  CHECK(scene.name == "toy_arm_demo");
  CHECK(scene.bodies.size() == 3);
  CHECK(scene.cases.size() == 4);
  CHECK(scene.cameras.size() == 1);
  CHECK_NOTHROW(scenes::checkSceneAgainstModel(scene, toyArmUrdf()));
}

TEST_CASE("a scene refuses a robot with a floating joint inside the tree at its urdf key, with base auto too",
          "[scenes][loader]") {
  ScratchDir dir("floating");
  dir.write("held.urdf",
            "<robot name=\"held\"><link name=\"hand\"><collision><geometry><box size=\"0.1 0.1 0.1\"/></geometry>"
            "</collision></link><link name=\"ball\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" "
            "izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link><joint name=\"loose\" type=\"floating\">"
            "<parent link=\"hand\"/><child link=\"ball\"/></joint></robot>\n");
  for (const char* base : {"", "\n  base: auto"}) {
    const std::string path = dir.write("s.yaml", std::string("robot:\n  urdf: held.urdf") + base +
                                                     "\ncases:\n  - {name: a, set: [0, 0, 0, 1, 0, 0, 0]}\n");
    INFO(base);
    try {
      scenes::prepareScene({path, ""}, {});
      FAIL("prepared");
    } catch (const scenes::SceneError& e) {
      CHECK(std::string(e.what()) == path + ":2:9: a scene does not support joint 'loose', which is floating inside "
                                            "the tree (7 values of q, 6 velocities); only a floating joint from an "
                                            "empty root link (a free base) is");
    }
  }
}
