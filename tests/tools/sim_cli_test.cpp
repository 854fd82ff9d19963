// robosandbox sim: per-joint verdicts that name why a joint did not settle, a default duration long enough for
// slow joints, solver iterations scaled with the chain, --base and --floating-base.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

// one arm on a revolute joint about y (gravity pulls it down) with the given effort and velocity limits
std::string pendulum(const char* effort, const char* velocity) {
  return std::string("<robot name=\"pendulum\"><link name=\"base\"/><link name=\"arm\"><inertial>") +
         "<origin xyz=\"0.5 0 0\"/><mass value=\"2\"/><inertia ixx=\"0.01\" iyy=\"0.05\" izz=\"0.05\" ixy=\"0\" " +
         "ixz=\"0\" iyz=\"0\"/></inertial></link><joint name=\"swing\" type=\"revolute\"><parent link=\"base\"/>" +
         "<child link=\"arm\"/><origin xyz=\"0 0 1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"" +
         effort + "\" velocity=\"" + velocity + "\"/></joint></robot>\n";
}

nlohmann::json simJson(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"sim", "--json"};
  all.insert(all.end(), args.begin(), args.end());
  const auto r = runCli(all);
  INFO(r.err);
  REQUIRE((r.exit_code == 0 || r.exit_code == 1));
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("sim runs long enough for a slow joint by default, and names the velocity limit when cut short",
          "[tools][sim]") {
  TempDir dir;
  const std::string slow = dir.write("slow.urdf", pendulum("100", "0.5"));
  const nlohmann::json full = simJson({"--robot", slow, "--qpos", "-1.5"});
  // (1.5 rad / 0.5 rad/s + 0.5 rad/s over the 73 rad/s^2 of half its effort less gravity, + 1 s) x 240
  CHECK(full["steps"] == 962);
  CHECK(full["passed"] == true);
  CHECK(full["joint_report"][0]["settled"] == true);
  const nlohmann::json cut = simJson({"--robot", slow, "--qpos", "-1.5", "--steps", "240"});
  CHECK(cut["passed"] == false);
  REQUIRE(cut["joint_report"][0]["settled"] == false);
  CHECK_THAT(cut["joint_report"][0]["why"].get<std::string>(),
             Contains("velocity limit: 1.5 rad at 0.5 a second needs 3 s, more than the 1 s run"));
  const auto text = runCli({"sim", "--robot", slow, "--qpos", "-1.5", "--steps", "240"});
  CHECK(text.exit_code == 1);
  CHECK_THAT(text.out, Contains("joint swing: "));
  CHECK_THAT(text.out, Contains(" from its target, not settled: velocity limit"));
}

TEST_CASE("sim names the effort limit when a motor cannot hold its joint against gravity", "[tools][sim]") {
  TempDir dir;
  // 2 kg at 0.5 m needs 9.81 N m held horizontal; the motor has 2
  const std::string weak = dir.write("weak.urdf", pendulum("2", "5"));
  const nlohmann::json j = simJson({"--robot", weak, "--qpos", "-1.5708"});
  CHECK(j["passed"] == false);
  REQUIRE(j["joint_report"][0]["settled"] == false);
  CHECK_THAT(j["joint_report"][0]["why"].get<std::string>(), Contains("effort limit: the motor gives all of its 2 N m"));
}

TEST_CASE("sim --floating-base drops the robot from --base onto the ground and compares FK where it lands",
          "[tools][sim]") {
  TempDir dir;
  const std::string crate = dir.write(
      "crate.urdf",
      "<robot name=\"crate\"><link name=\"crate\"><inertial><mass value=\"2\"/><inertia ixx=\"0.05\" iyy=\"0.05\" "
      "izz=\"0.05\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry><box size=\"0.4 0.4 0.4\"/>"
      "</geometry></collision></link></robot>\n");
  const nlohmann::json j = simJson({"--robot", crate, "--floating-base", "--base", "1,2,0.5"});
  CHECK(j["passed"] == true);
  const auto& p = j["links"][0]["position"];
  CHECK(double(p[0]) == Approx(1).margin(0.05));
  CHECK(double(p[1]) == Approx(2).margin(0.05));
  CHECK(double(p[2]) == Approx(0.2).margin(0.01));  // resting on the ground
  // welded at --base without --floating-base
  const nlohmann::json fixed = simJson({"--robot", crate, "--base", "1,2,0.5"});
  CHECK(double(fixed["links"][0]["position"][2]) == Approx(0.5).margin(1e-12));
}

TEST_CASE("sim --base auto puts the robot's lowest collision point on the ground", "[tools][sim]") {
  TempDir dir;
  // a crate whose collision box hangs 0.3 m below its link frame
  const std::string crate = dir.write(
      "low.urdf",
      "<robot name=\"low\"><link name=\"crate\"><inertial><mass value=\"2\"/><inertia ixx=\"0.05\" iyy=\"0.05\" "
      "izz=\"0.05\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><origin xyz=\"0 0 -0.3\"/><geometry>"
      "<box size=\"0.4 0.4 0.4\"/></geometry></collision></link></robot>\n");
  const nlohmann::json fixed = simJson({"--robot", crate, "--base", "auto"});
  CHECK(double(fixed["links"][0]["position"][2]) == Approx(0.5).margin(1e-9));
  const nlohmann::json dropped = simJson({"--robot", crate, "--base", "auto", "--floating-base"});
  CHECK(dropped["passed"] == true);
  CHECK(double(dropped["links"][0]["position"][2]) == Approx(0.5).margin(0.005));
}

TEST_CASE("sim's default step count covers what a joint's effort limit takes, and stops at 60 s with a note",
          "[tools][sim]") {
  TempDir dir;
  // 100 kg at 1 m on a vertical axis with 20 N m: effort, not the 2 rad/s limit, sets the time (about 11 s)
  const std::string spinner = dir.write(
      "spinner.urdf",
      "<robot name=\"spinner\"><link name=\"a\"/><link name=\"arm\"><inertial><origin xyz=\"1 0 0\"/>"
      "<mass value=\"100\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
      "</link><joint name=\"turn\" type=\"revolute\"><parent link=\"a\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"-3.2\" upper=\"3.2\" effort=\"20\" velocity=\"2\"/></joint></robot>\n");
  const auto turned = runCli({"sim", "--robot", spinner, "--qpos", "3"});
  INFO(turned.out << turned.err);
  CHECK(turned.exit_code == 0);
  CHECK_THAT(turned.out, Contains("Simulated spinner for 2871 steps"));  // (2 sqrt(3 / 0.1) + 1) s at 240 Hz
  // 9e5 m on a rail at Bullet's 100 m/s: 9,000 s, cut to 60 s
  const std::string rail = dir.write(
      "far.urdf",
      "<robot name=\"far\"><link name=\"a\"/><link name=\"sled\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
      "<joint name=\"rail\" type=\"prismatic\"><parent link=\"a\"/><child link=\"sled\"/><axis xyz=\"1 0 0\"/>"
      "<limit lower=\"-999999\" upper=\"999999\" effort=\"100\" velocity=\"0\"/></joint></robot>\n");
  const auto far = runCli({"sim", "--robot", rail, "--qpos", "9e5"});
  CHECK(far.exit_code == 1);
  CHECK_THAT(far.err, Contains("note: the joints need about 9e+03 s to arrive; the default run is 60 s (14400 steps)"));
  CHECK_THAT(far.out, Contains("Simulated far for 14400 steps"));
  CHECK_THAT(far.out, Contains("not settled: the 60 s run is shorter than the about 9e+03 s the joints need"));
}
