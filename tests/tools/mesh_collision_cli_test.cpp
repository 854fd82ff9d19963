// robosandbox run and sim with collision meshes: each becomes a convex hull read through the drawing module, the
// robot rests on the ground, and summary.json states the collision shapes used.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

// a unit cube as a Wavefront OBJ
const char* kCubeObj =
    "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
    "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 3 4 8\nf 3 8 7\nf 2 3 7\nf 2 7 6\nf 1 5 8\nf 1 8 4\n";

const char* kCrate =
    "<robot name=\"crate\"><link name=\"crate\"><inertial><mass value=\"2\"/>"
    "<inertia ixx=\"0.05\" iyy=\"0.05\" izz=\"0.05\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
    "<collision><geometry><mesh filename=\"meshes/cube.obj\" scale=\"0.4 0.4 0.4\"/></geometry></collision>"
    "</link></robot>\n";

}  // namespace

TEST_CASE("run drops a robot with only a collision mesh onto the ground, where it rests on the mesh's hull",
          "[tools][mesh]") {
  TempDir dir;
  std::filesystem::create_directories(dir.path() + "/meshes");
  dir.write("meshes/cube.obj", kCubeObj);
  dir.write("crate.urdf", kCrate);
  const std::string scene = dir.write(
      "drop.yaml",
      "name: drop\nrobot:\n  urdf: crate.urdf\n  base: {position: [0, 0, 0.6]}\n  fixed_base: false\n"
      "world:\n  ground: {height: 0}\ncases:\n  - name: fall\n    set: []\n    duration: 2\n    log_every: 24\n");
  const auto r = runCli({"run", scene, "--out", dir.path() + "/out"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir.path() + "/out/drop/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  CHECK(summary["collision_shapes"]["mesh_hulls"] == 1);
  CHECK(summary["collision_shapes"]["hull_points"] == 8);
  CHECK(summary["collision_shapes"]["left_out"] == 0);
  CHECK(summary["sim_warnings"].empty());
  std::ifstream poses(dir.path() + "/out/drop/poses.jsonl");
  double lowest = 1e9, last = 0;
  for (std::string line; std::getline(poses, line);) {
    const double z = nlohmann::json::parse(line)["position"][2];
    lowest = std::min(lowest, z);
    last = z;
  }
  CHECK(lowest > 0.19);
  CHECK(last == Approx(0.2).margin(0.01));
}

TEST_CASE("sim warns about a collision mesh it cannot read instead of leaving it out silently", "[tools][mesh]") {
  TempDir dir;
  std::filesystem::create_directories(dir.path() + "/meshes");
  dir.write("meshes/cube.obj", "not a mesh\n");
  const std::string urdf = dir.write("crate.urdf", kCrate);
  const auto r = runCli({"sim", "--robot", urdf, "--steps", "2"});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Contains("warning: link 'crate' collision 0: mesh 'meshes/cube.obj' cannot be read ("));
}
