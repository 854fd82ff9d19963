// Verdicts for floating bases: a legged robot standing on the ground carries its weight on its joints, which end a
// little off their targets. It passes when its links agree with forward kinematics of the simulated base and
// joints, and its joints are within the target tolerance (0.01 rad or m by default).
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

std::string box(double m, double x, double y, double z) {
  return "<inertial><mass value=\"" + std::to_string(m) + "\"/><inertia ixx=\"" + std::to_string(m * (y * y + z * z) / 12) +
         "\" iyy=\"" + std::to_string(m * (x * x + z * z) / 12) + "\" izz=\"" + std::to_string(m * (x * x + y * y) / 12) +
         "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
}

// a 6 kg quadruped of 0.2 m thighs and shins, with 8 N m at each joint
std::string quadruped() {
  std::string s = "<robot name=\"quad\"><link name=\"body\">" + box(5, 0.4, 0.2, 0.1) +
                  "<collision><geometry><box size=\"0.4 0.2 0.1\"/></geometry></collision></link>\n";
  for (const auto& [leg, x, y] : {std::tuple{"fl", 0.2, 0.12}, std::tuple{"fr", 0.2, -0.12},
                                  std::tuple{"hl", -0.2, 0.12}, std::tuple{"hr", -0.2, -0.12}}) {
    const std::string l = leg;
    s += "<link name=\"" + l + "_upper\"><inertial><origin xyz=\"0 0 -0.1\"/><mass value=\"0.3\"/><inertia ixx=\"0.001\" "
         "iyy=\"0.001\" izz=\"0.0001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
         "<link name=\"" + l + "_lower\"><inertial><origin xyz=\"0 0 -0.1\"/><mass value=\"0.2\"/><inertia ixx=\"0.0007\" "
         "iyy=\"0.0007\" izz=\"0.0001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><origin xyz=\"0 0 -0.2\"/>"
         "<geometry><sphere radius=\"0.02\"/></geometry></collision></link>\n"
         "<joint name=\"" + l + "_hip\" type=\"revolute\"><parent link=\"body\"/><child link=\"" + l + "_upper\"/>"
         "<origin xyz=\"" + std::to_string(x) + " " + std::to_string(y) + " 0\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-2\" upper=\"2\" effort=\"8\" velocity=\"10\"/></joint>\n"
         "<joint name=\"" + l + "_knee\" type=\"revolute\"><parent link=\"" + l + "_upper\"/><child link=\"" + l +
         "_lower\"/><origin xyz=\"0 0 -0.2\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-2.5\" upper=\"2.5\" effort=\"8\" velocity=\"10\"/></joint>\n";
  }
  return s + "</robot>\n";
}

const char* kStand = "[0.6, -1.2, 0.6, -1.2, 0.6, -1.2, 0.6, -1.2]";

}  // namespace

TEST_CASE("a quadruped standing on the ground passes, its joints' distance to the target reported with its own "
          "tolerance",
          "[tools][floating]") {
  TempDir dir;
  dir.write("quad.urdf", quadruped());
  const std::string scene = dir.write(
      "stand.yaml", std::string("name: stand\nrobot:\n  urdf: quad.urdf\n  base: auto\n  fixed_base: false\n") +
                        "world:\n  ground: {height: 0, friction: 1.0}\ncases:\n  - name: stand\n    drive: " + kStand +
                        "\n    start: " + kStand + "\n    duration: 2\n  - name: strict\n    drive: " + kStand +
                        "\n    start: " + kStand + "\n    duration: 2\n    target_tolerance: 1e-6\n");
  const auto r = runCli({"run", scene, "--out", dir.path() + "/out"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);  // the second case asks its joints for 1e-6
  CHECK_THAT(r.out, Contains("from the target (tolerance 0.01), largest deviation"));
  CHECK_THAT(r.out, Contains("(joints over the target tolerance)"));
  std::ifstream in(dir.path() + "/out/stand/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const nlohmann::json& stand = summary["cases"][0];
  CHECK(stand["passed"] == true);
  CHECK(stand["position_error_m"].get<double>() <= 1e-6);  // Bullet's frames against FK of the simulated base and q
  CHECK(stand["target_tolerance"] == 0.01);
  // the legs carry 6 kg: off their targets by more than the kinematic tolerance, well within the target's
  CHECK(stand["target_error"].get<double>() > 1e-6);
  CHECK(stand["target_error"].get<double>() < 0.01);
  const nlohmann::json& strict = summary["cases"][1];
  CHECK(strict["passed"] == false);
  CHECK(strict["target_tolerance"] == 1e-6);
}

TEST_CASE("sim --floating-base compares a standing robot's links at its simulated joints and passes",
          "[tools][floating]") {
  TempDir dir;
  const std::string urdf = dir.write("quad.urdf", quadruped());
  const auto r = runCli({"sim", "--robot", urdf, "--floating-base", "--qpos", "0.6,-1.2,0.6,-1.2,0.6,-1.2,0.6,-1.2"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("joints' largest distance from the target: "));
  CHECK_THAT(r.out, Contains("(target tolerance 0.01; the links are compared at the simulated joint values)"));
  CHECK_THAT(r.out, Contains("tolerance 1e-06): PASS"));
}
