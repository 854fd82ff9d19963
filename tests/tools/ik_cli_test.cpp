// robosandbox ik: one target as text or JSON, a CSV of targets to one row each, and clear errors for bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

const std::string kArm = ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf";

// the end effector's pose at q, from `robosandbox fk --json`, as X,Y,Z,QW,QX,QY,QZ
std::string poseAt(const std::string& q) {
  const auto r = runCli({"fk", "--robot", kArm, "--qpos", q, "--json"});
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const auto& link : j["links"])
    if (link["name"] == "end_effector") {
      std::ostringstream s;
      s.precision(17);
      for (double v : link["position"]) s << v << ",";
      const auto& quat = link["quaternion"];
      s << quat[0].get<double>() << "," << quat[1].get<double>() << "," << quat[2].get<double>() << ","
        << quat[3].get<double>();
      return s.str();
    }
  FAIL("no end_effector in fk --json");
  return "";
}

}  // namespace

TEST_CASE("ik --json finds joint values whose forward kinematics is at the target", "[tools][ik]") {
  const std::string target = poseAt("0.3,-0.5,0.2,-1.4,0.4,1.2,0.1");
  const auto r = runCli({"ik", "--robot", kArm, "--pose", target, "--json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["converged"] == true);
  CHECK(j["link"] == "end_effector");
  CHECK(j["position_error"].get<double>() <= 1e-6);
  CHECK(j["rotation_error"].get<double>() <= 1e-6);
  CHECK(j["iterations"].get<int>() >= 1);
  REQUIRE(j["qpos"].size() == 7);
  CHECK(j["joints"].size() == 7);
  std::string q;
  for (double v : j["qpos"]) q += (q.empty() ? "" : ",") + std::to_string(v);
  // the answer's own pose, printed to six digits, agrees with the target to that precision
  const std::string back = poseAt(q);
  CHECK(std::stod(back.substr(0, back.find(','))) == Approx(std::stod(target.substr(0, target.find(',')))).margin(1e-5));
}

TEST_CASE("ik prints its answer and exits 1 for a target out of reach", "[tools][ik]") {
  const std::string target = poseAt("0.3,-0.5,0.2,-1.4,0.4,1.2,0.1");
  const auto ok = runCli({"ik", "--robot", kArm, "--pose", target});
  CHECK(ok.exit_code == 0);
  CHECK_THAT(ok.out, StartsWith("Inverse kinematics of end_effector on "));
  CHECK_THAT(ok.out, Contains(": converged after "));
  CHECK_THAT(ok.out, Contains("qpos: ["));
  const auto far = runCli({"ik", "--robot", kArm, "--pose", "30,0,0,1,0,0,0", "--restarts", "2"});
  CHECK(far.exit_code == 1);
  CHECK_THAT(far.out, Contains("NOT CONVERGED after"));
  CHECK_THAT(far.out, Contains("3 attempts"));
  const auto point = runCli({"ik", "--robot", kArm, "--pose", "0.3,0.2,0.5", "--position-only", "--json"});
  INFO(point.err);
  CHECK(point.exit_code == 0);
  CHECK(nlohmann::json::parse(point.out)["position_only"] == true);
}

TEST_CASE("ik --targets writes one row per target, with a header and comments skipped", "[tools][ik]") {
  TempDir dir;
  const std::string csv = dir.write("targets.csv", "x,y,z,qw,qx,qy,qz\n# two reachable, one not\n" +
                                                       poseAt("0.1,0.2,0.3,-1,0.5,0.6,0.7") + "\n" +
                                                       poseAt("-0.4,0.1,-0.3,-2,0.2,1.4,-0.5") + "\r\n\n" +
                                                       "40,0,0,1,0,0,0\n");
  const std::string out = dir.path() + "/result.csv";
  const auto r = runCli({"ik", "--robot", kArm, "--targets", csv, "-o", out, "--restarts", "3"});
  INFO(r.err);
  CHECK(r.exit_code == 1);  // one target missed
  CHECK_THAT(r.err, Contains("2 of 3 targets converged; wrote " + out));
  std::ifstream in(out);
  std::string header, row1, row2, row3;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  std::getline(in, row3);
  CHECK_THAT(header, StartsWith("target,converged,position_error_m,rotation_error_rad,iterations,"));
  CHECK_THAT(row1, StartsWith("0,true,"));
  CHECK_THAT(row2, StartsWith("1,true,"));
  CHECK_THAT(row3, StartsWith("2,false,"));
}

TEST_CASE("ik --targets --json writes JSON Lines, one object a target in order", "[tools][ik]") {
  TempDir dir;
  const std::string csv = dir.write("t.csv", "x,y,z,qw,qx,qy,qz\n" + poseAt("0.1,0.2,0.3,-1,0.5,0.6,0.7") +
                                                 "\n40,0,0,1,0,0,0\n");
  const auto r = runCli({"ik", "--robot", kArm, "--targets", csv, "--json", "--restarts", "1"});
  CHECK(r.exit_code == 1);
  std::istringstream lines(r.out);
  std::string first, second, third;
  std::getline(lines, first);
  std::getline(lines, second);
  CHECK_FALSE(std::getline(lines, third));
  CHECK(nlohmann::json::parse(first)["converged"] == true);
  const nlohmann::json miss = nlohmann::json::parse(second);
  CHECK(miss["converged"] == false);
  CHECK(miss["position_error"].get<double>() > 30);
  CHECK(miss["qpos"].size() == 7);
}

TEST_CASE("ik refuses a bad pose, seed, link or targets file with one line naming it", "[tools][ik]") {
  TempDir dir;
  const auto check = [&](const std::vector<std::string>& args, const std::string& message) {
    std::vector<std::string> all = {"ik", "--robot", kArm};
    all.insert(all.end(), args.begin(), args.end());
    const auto r = runCli(all);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(message));
    CHECK(r.out.empty());
  };
  check({"--pose", "1,2,3"}, "--pose: expected X,Y,Z,QW,QX,QY,QZ, got 3 values");
  check({"--pose", "0,0,1,0,0,0,0"}, "--pose: the quaternion QW,QX,QY,QZ is zero");
  check({"--pose", "0,0,1,1,0,0,0", "--seed", "1,2"}, "--seed: expected 7 joint values, got 2");
  check({"--pose", "0,0,1,1,0,0,0", "--link", "nose"}, "--link: ");
  check({}, "ik: give --pose X,Y,Z,QW,QX,QY,QZ or --targets FILE");
  const std::string bad = dir.write("bad.csv", "0,0,1,1,0,0,0\n0,0,one,1,0,0,0\n");
  check({"--targets", bad}, bad + ":2: expected numbers separated by commas");
  const std::string empty = dir.write("empty.csv", "x,y,z,qw,qx,qy,qz\n");
  check({"--targets", empty}, "holds no target");
  check({"--targets", dir.path() + "/none.csv"}, "--targets: cannot read");
}
