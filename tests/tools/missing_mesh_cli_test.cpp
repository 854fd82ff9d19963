// Robots whose mesh files are missing, as shared robot packages often are: every command goes on as RViz and
// PyBullet do, drawing the rest and simulating without the missing collider, and --strict refuses them.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

// a pendulum whose arm has a missing visual mesh beside a box, and a missing collision mesh
const char* kPendulum =
    "<robot name=\"pendulum\">\n"
    "  <link name=\"a\"><visual><geometry><box size=\"0.2 0.2 0.2\"/></geometry></visual></link>\n"
    "  <link name=\"b\">\n"
    "    <inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
    "</inertial>\n"
    "    <visual><geometry><mesh filename=\"meshes/gone.stl\"/></geometry></visual>\n"
    "    <visual><origin xyz=\"0 0 0.5\"/><geometry><box size=\"0.1 0.1 1\"/></geometry></visual>\n"
    "    <collision><geometry><mesh filename=\"meshes/gone_collision.stl\"/></geometry></collision>\n"
    "  </link>\n"
    "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 1 0\"/>"
    "<origin xyz=\"0 0 0.2\"/>\n"
    "    <limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>\n"
    "</robot>\n";

}  // namespace

TEST_CASE("a robot with missing meshes is checked, drawn and exported without them, and strict rules refuse it",
          "[tools][mesh]") {
  TempDir dir;
  const std::string urdf = dir.write("pendulum.urdf", kPendulum);
  const auto check = runCli({"check", urdf});
  CHECK(check.exit_code == 0);
  CHECK_THAT(check.out, Contains("mesh files: 2, 0 found and readable, 2 found nowhere"));
  CHECK_THAT(check.out, Contains("pendulum.urdf:5: warning: link 'b' visual 0: mesh 'meshes/gone.stl': no such file"));
  CHECK_THAT(check.out, Contains("the robot is drawn without it, as RViz draws it"));

  const auto render = runCli({"render", "--robot", urdf, "--qpos", "0.3", "--out", dir.path() + "/r.png"});
  INFO(render.err);
  CHECK(render.exit_code == 0);
  CHECK(std::filesystem::file_size(dir.path() + "/r.png") > 1000);
  const auto gltf = runCli({"gltf", "--robot", urdf, "--qpos", "0.3", "--out", dir.path() + "/r.glb"});
  CHECK(gltf.exit_code == 0);
  CHECK(std::filesystem::exists(dir.path() + "/r.glb"));

  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", "--strict", urdf},
        {"render", "--strict", "--robot", urdf, "--qpos", "0.3", "--out", dir.path() + "/strict.png"}}) {
    const auto strict = runCli(args);
    CHECK(strict.exit_code == 2);
    CHECK_THAT(strict.err, Contains("pendulum.urdf:5: link 'b' visual 0: mesh 'meshes/gone.stl': no such file"));
  }
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/strict.png"));
}

TEST_CASE("a missing collision mesh is left out of the simulation, named by sim and counted in summary.json",
          "[tools][mesh]") {
  TempDir dir;
  dir.write("pendulum.urdf", kPendulum);
  const auto sim = runCli({"sim", "--robot", dir.path() + "/pendulum.urdf", "--qpos", "0.3"});
  CHECK(sim.exit_code == 0);
  CHECK_THAT(sim.err, Contains("warning: link 'b' collision 0: mesh 'meshes/gone_collision.stl' was not found"));
  CHECK_THAT(sim.err, Contains("left out of the simulation"));
  const std::string scene = dir.write(
      "swing.yaml", "name: swing\nrobot:\n  urdf: pendulum.urdf\ncases:\n  - name: up\n    drive: [0.3]\n"
                    "    duration: 1\n");
  const auto run = runCli({"run", scene, "--out", dir.path() + "/out"});
  INFO(run.out << run.err);
  CHECK(run.exit_code == 0);
  std::ifstream in(dir.path() + "/out/swing/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  CHECK(summary["collision_shapes"]["left_out"] == 1);
  CHECK(summary["collision_shapes"]["primitives"] == 0);
  REQUIRE(summary["sim_warnings"].size() == 1);
  CHECK_THAT(summary["sim_warnings"][0].get<std::string>(), Contains("link 'b' collision 0: mesh"));
}
