// A kinematics-only industrial arm (no <inertial> anywhere, as 98 of a public collection of arms are): check lists
// the inertials the simulation will assume, sim drives it to its target, and --strict refuses it.
#include <catch2/catch.hpp>
#include <string>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

// six revolute joints and box links of 0.2 m, a cylinder base, a tool frame on a fixed joint
std::string kinematicArm() {
  const char* axes[] = {"0 0 1", "0 1 0", "0 1 0", "1 0 0", "0 1 0", "1 0 0"};
  std::string s = "<robot name=\"kinematic_arm\"><link name=\"base\"><collision><geometry><cylinder radius=\"0.1\" "
                  "length=\"0.1\"/></geometry></collision></link>\n";
  for (int i = 1; i <= 6; ++i) {
    const std::string l = "l" + std::to_string(i), parent = i == 1 ? "base" : "l" + std::to_string(i - 1);
    s += "<link name=\"" + l + "\"><visual><origin xyz=\"0 0 0.1\"/><geometry><box size=\"0.06 0.06 0.2\"/>"
         "</geometry></visual><collision><origin xyz=\"0 0 0.1\"/><geometry><box size=\"0.06 0.06 0.2\"/></geometry>"
         "</collision></link>\n<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" + parent +
         "\"/><child link=\"" + l + "\"/><origin xyz=\"0 0 " + (i == 1 ? "0.05" : "0.2") + "\"/><axis xyz=\"" +
         axes[i - 1] + "\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"2\"/></joint>\n";
  }
  return s + "<link name=\"tool0\"/><joint name=\"flange\" type=\"fixed\"><parent link=\"l6\"/><child link=\"tool0\"/>"
             "<origin xyz=\"0 0 0.2\"/></joint></robot>\n";
}

}  // namespace

TEST_CASE("a 6-DoF arm with no inertials is listed by check, driven to its target by sim, and refused strictly",
          "[tools][sim]") {
  TempDir dir;
  const std::string urdf = dir.write("arm.urdf", kinematicArm());
  const auto check = runCli({"check", urdf});
  CHECK(check.exit_code == 0);
  CHECK_THAT(check.out, Contains("assumed inertials: 6 moving links have no <inertial>; the simulation gives them a "
                                 "solid of their geometry at 1000 kg/m^3: l1 l2 l3 l4 l5 l6"));
  const auto sim = runCli({"sim", "--robot", urdf, "--qpos", "0.5,-0.4,0.8,0.3,-0.6,1.0"});
  INFO(sim.out << sim.err);
  CHECK(sim.exit_code == 0);
  CHECK_THAT(sim.err, Contains("warning: link 'l1' moves but has no <inertial>; simulated as 0.72 kg, a solid of its "
                               "collision geometry at 1000 kg/m^3, as MuJoCo infers it"));
  CHECK_THAT(sim.out, Contains("(tolerance 1e-06): PASS"));
  const auto strict = runCli({"sim", "--strict", "--robot", urdf, "--qpos", "0.5,-0.4,0.8,0.3,-0.6,1.0"});
  CHECK(strict.exit_code == 2);
  CHECK_THAT(strict.err, Contains("arm.urdf:2: link 'l1' moves but has no <inertial> (the simulation would assume one)"));
}
