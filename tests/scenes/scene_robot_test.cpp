// A scene's robot section: package_path folders for package:// meshes, strict loading, and the loader's warnings
// carried into the report and summary.json.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scenes/batch_runner.h"
#include "scenes/scene_loader.h"
#include "scene_test_util.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// a scratch folder whose files may sit in subfolders
struct Folder {
  scene_test::ScratchDir dir{"robot"};
  const std::string path = dir.path().string();
  std::string write(const std::string& name, const std::string& text) const {
    fs::create_directories(fs::path(path + "/" + name).parent_path());
    return dir.write(name, text);
  }
};

// a one-link robot whose visual is a package:// mesh and names an undefined material (a warning)
const char* kRobot =
    "<robot name=\"bot\">\n"
    "  <link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" "
    "iyz=\"0\"/></inertial>\n"
    "    <visual><geometry><mesh filename=\"package://my_robot/meshes/tri.obj\"/></geometry>"
    "<material name=\"nope\"/></visual></link>\n"
    "</robot>\n";

std::string scene(const std::string& extra) {
  return "name: s\nrobot:\n  urdf: robot/bot.urdf\n" + extra + "cases:\n  - name: hold\n    set: []\n    steps: 2\n";
}

}  // namespace

TEST_CASE("a scene's package_path is read relative to the scene and given to the URDF loader", "[scenes][robot]") {
  Folder f;
  f.write("robot/bot.urdf", kRobot);
  f.write("deps/a/b/c/pkg/package.xml", "<package><name>my_robot</name></package>\n");
  f.write("deps/a/b/c/pkg/meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string file = f.write("s.yaml", scene("  package_path: deps\n"));
  const scenes::SceneDef def = scenes::loadSceneFile(file);
  REQUIRE(def.package_paths.size() == 1);
  CHECK(def.package_paths[0] == fs::path(f.path + "/deps").lexically_normal().string());
  CHECK_THROWS_WITH(scenes::loadSceneString(scene("  package_path: [deps, missing]\n"), f.path + "/t.yaml", f.path),
                    Contains("package path 'missing' is not a folder"));

  scenes::BatchOptions options;
  options.out_dir = f.path + "/out";
  const scenes::BatchReport r = scenes::runBatch({{file, ""}}, options);
  REQUIRE(r.scenes.size() == 1);
  INFO(r.scenes[0].error);
  REQUIRE(r.scenes[0].status == scenes::SceneStatus::Passed);
  REQUIRE(r.scenes[0].warnings.size() == 1);
  CHECK_THAT(r.scenes[0].warnings[0], Contains("bot.urdf:3: warning: link 'a' visual 0: material 'nope' is not defined"));
  const nlohmann::json summary = nlohmann::json::parse(scene_test::readText(f.path + "/out/s/summary.json"));
  REQUIRE(summary.at("robot_warnings").size() == 1);
  CHECK(summary["robot_warnings"][0] == r.scenes[0].warnings[0]);
}

TEST_CASE("a scene with strict: true refuses a robot the loader has a warning for", "[scenes][robot]") {
  Folder f;
  f.write("robot/bot.urdf", kRobot);
  const std::string file = f.write("s.yaml", scene("  strict: true\n"));
  scenes::BatchOptions options;
  options.out_dir = f.path + "/out";
  const scenes::BatchReport r = scenes::runBatch({{file, ""}}, options);
  REQUIRE(r.scenes.size() == 1);
  CHECK(r.scenes[0].status == scenes::SceneStatus::Error);
  CHECK_THAT(r.scenes[0].error, Contains("material 'nope' is not defined"));
  CHECK(r.exitCode() == 2);
}

TEST_CASE("a scene's base: auto lifts a robot onto the ground before its cases run", "[scenes][robot]") {
  Folder f;
  f.write("robot/crate.urdf",
          "<robot name=\"crate\"><link name=\"crate\"><inertial><mass value=\"2\"/><inertia ixx=\"0.05\" "
          "iyy=\"0.05\" izz=\"0.05\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry><box "
          "size=\"0.4 0.4 0.4\"/></geometry></collision></link></robot>\n");
  const std::string file = f.write("s.yaml", "name: s\nrobot:\n  urdf: robot/crate.urdf\n  base: auto\n"
                                             "  fixed_base: false\nworld:\n  ground: {height: 0.1}\ncases:\n"
                                             "  - name: rest\n    set: []\n    steps: 60\n    log_every: 60\n");
  CHECK(scenes::loadSceneFile(file).base_auto);
  scenes::BatchOptions options;
  options.out_dir = f.path + "/out";
  const scenes::BatchReport r = scenes::runBatch({{file, ""}}, options);
  REQUIRE(r.scenes.size() == 1);
  INFO(r.scenes[0].error);
  REQUIRE(r.scenes[0].status == scenes::SceneStatus::Passed);
  const std::string log = scene_test::readText(f.path + "/out/s/poses.jsonl");
  const auto last = nlohmann::json::parse(log.substr(log.rfind('\n', log.size() - 2) + 1));  // the last row
  CHECK(double(last["position"][2]) == Approx(0.3).margin(0.005));  // resting on the ground at 0.1
}
