// The dynamics subcommand's contract: fixed JSON keys, torques and accelerations that agree with the printed
// mass matrix, gravity and Coriolis terms, and one-line errors for bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;

namespace {

const std::string kArm = std::string(ROBOSANDBOX_ASSETS_DIR) + "/seven_dof_arm.urdf";

nlohmann::ordered_json runJson(const std::vector<std::string>& args) {
  const auto r = runCli(args);
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::ordered_json::parse(r.out);
}

Eigen::VectorXd vec(const nlohmann::ordered_json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

Eigen::MatrixXd mat(const nlohmann::ordered_json& j) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j.size()));
  for (std::size_t r = 0; r < j.size(); ++r) M.row(static_cast<Eigen::Index>(r)) = vec(j[r]).transpose();
  return M;
}

}  // namespace

TEST_CASE("dynamics --json writes its fixed keys in order, and tau = M qacc + C qvel + g", "[tools][dynamics]") {
  const auto j = runJson({"dynamics", "--robot", kArm, "--qpos", "0,0.3,0,-1,0,1,0", "--qvel", "0.1,0.2,0,0.3,0,0,0.1",
                          "--qacc", "1,0,0,0,0,0,-1", "--json"});
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"robot", "joints", "qpos", "qvel", "qacc", "tau", "mass_matrix", "gravity",
                                         "coriolis", "kinetic_energy", "potential_energy", "mass", "com",
                                         "outside_limits"});
  CHECK(j["robot"] == "seven_dof_arm");
  CHECK(j["joints"].size() == 7);
  const Eigen::MatrixXd M = mat(j["mass_matrix"]);
  const Eigen::VectorXd tau = vec(j["tau"]), qacc = vec(j["qacc"]), g = vec(j["gravity"]), c = vec(j["coriolis"]);
  CHECK((M * qacc + c + g - tau).cwiseAbs().maxCoeff() <= 1e-9);
  CHECK((M - M.transpose()).cwiseAbs().maxCoeff() == 0.0);
  CHECK(j["mass"].get<double>() > 0);
  CHECK(j["kinetic_energy"].get<double>() == Approx(0.5 * vec(j["qvel"]).dot(M * vec(j["qvel"]))).epsilon(1e-12));
}

TEST_CASE("dynamics --torque gives the accelerations that --qacc turns back into those torques",
          "[tools][dynamics]") {
  const auto fwd = runJson({"dynamics", "--robot", kArm, "--qpos", "0,0.3,0,-1,0,1,0", "--torque", "1,2,3,4,5,6,7",
                            "--json"});
  std::string qacc;
  for (const auto& v : fwd["qacc"]) qacc += (qacc.empty() ? "" : ",") + nlohmann::json(v.get<double>()).dump();
  const auto inv = runJson({"dynamics", "--robot", kArm, "--qpos", "0,0.3,0,-1,0,1,0", "--qacc", qacc, "--json"});
  CHECK((vec(inv["tau"]) - Eigen::VectorXd::LinSpaced(7, 1, 7)).cwiseAbs().maxCoeff() <= 1e-9);
}

TEST_CASE("dynamics refuses vectors of the wrong size and --qacc with --torque, in one line with exit 2",
          "[tools][dynamics]") {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"dynamics", "--qpos", "0,0,0", "--qvel", "1,2"},
           {"dynamics", "--qpos", "0,0,0", "--qacc", "1,2,3,4"},
           {"dynamics", "--qpos", "0,0,0", "--qacc", "1,2,3", "--torque", "1,2,3"},
           {"dynamics", "--qpos", "0,0"}}) {
    const auto r = runCli(args);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK_THAT(runCli({"dynamics", "--qpos", "0,0,0", "--qvel", "1,2"}).err,
             Contains("--qvel: expected 3 joint velocities, got 2"));
}

TEST_CASE("sim --passive compares Bullet's joint accelerations with the model's dynamics and reports the mismatch",
          "[tools][dynamics][sim]") {
  const auto j = runJson({"sim", "--robot", kArm, "--qpos", "0,0.3,0,-1.2,0,1,0", "--passive", "--qvel",
                          "1,0,0,0.5,0,0,1", "--steps", "120", "--json"});
  CHECK(j["passive"] == true);
  CHECK(j["passed"] == true);
  CHECK(j["dynamics_steps"].get<long>() > 50);
  CHECK(j["dynamics_error"].get<double>() <= 1e-9);
  CHECK(j["dynamics_links"].empty());
  const auto r = runCli({"sim", "--qpos", "0,0,0", "--qvel", "1,0,0"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("--qvel: only with --passive"));
}

TEST_CASE("sim --passive --floating-base checks a robot falling freely, and says when no step could be compared",
          "[tools][dynamics][sim]") {
  const auto j = runJson({"sim", "--robot", kArm, "--qpos", "0,0.3,0,-1.2,0,1,0", "--passive", "--qvel",
                          "1,0,0,0.5,0,0,1", "--floating-base", "--base", "0,0,3", "--steps", "100", "--json"});
  CHECK(j["passed"] == true);
  CHECK(j["dynamics_steps"].get<long>() == 100);
  CHECK(j["dynamics_error"].get<double>() <= 1e-9);
  // on the ground from the first step: every step has contacts
  const auto r = runCli({"sim", "--robot", kArm, "--qpos", "0,0.3,0,-1.2,0,1,0", "--passive", "--floating-base",
                         "--steps", "20"});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("no step of 20 could be compared (each had contact points or a joint at a limit): "
                             "NOT CHECKED"));
}

TEST_CASE("sim --drive computed_torque drives the 7-DoF arm to its target without motors and says so",
          "[tools][dynamics][sim]") {
  const auto j = runJson({"sim", "--robot", kArm, "--qpos", "0.4,-0.6,0.3,-1.2,0.2,0.8,-0.3", "--drive",
                          "computed_torque", "--json"});
  CHECK(j["passed"] == true);
  CHECK(j["drive"] == "computed_torque");
  CHECK(j["feed_forward"] == false);
  CHECK(j["max_position_deviation_m"].get<double>() <= 1e-9);
  const auto r = runCli({"sim", "--qpos", "0,0,0", "--drive", "torque"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("--drive: torque not in {motors,computed_torque}"));
}

TEST_CASE("dynamics --floating-base: a free robot falls at g, holding it takes its weight, and the round trip holds",
          "[tools][dynamics]") {
  const std::string q = "0.3,-0.2,0.4,-1.0,0.2,0.5,0.1";
  // no torques, no twist: the whole robot falls freely, the joints stay
  const auto fall = runJson({"dynamics", "--robot", kArm, "--qpos", q, "--floating-base", "--torque", "0,0,0,0,0,0,0",
                             "--json"});
  CHECK(fall["floating_base"] == true);
  CHECK((vec(fall["base_acc"]) - (Eigen::VectorXd(6) << 0, 0, -9.81, 0, 0, 0).finished()).norm() < 1e-9);
  CHECK(vec(fall["qacc"]).norm() < 1e-9);
  // held still: the wrench on the root carries the weight, the mass matrix is (6 + dof) square
  const auto held = runJson({"dynamics", "--robot", kArm, "--qpos", q, "--floating-base", "--json"});
  CHECK(std::abs(held["base_wrench"][2].get<double>() - held["mass"].get<double>() * 9.81) < 1e-9);
  CHECK(held["floating_mass_matrix"].size() == 13);
  // forward then inverse with a twist gives back the torques, with no wrench on the free root
  const std::vector<std::string> common = {"dynamics", "--robot", kArm, "--qpos", q, "--qvel", "0.5,-0.3,0.2,0,0.1,0,0.4",
                                           "--floating-base", "--base-twist", "0.1,0,-0.2,0.3,-0.1,0.2", "--json"};
  std::vector<std::string> fwd = common;
  fwd.insert(fwd.end(), {"--torque", "1,-2,0.5,0.3,0,0.1,-0.2"});
  const auto f = runJson(fwd);
  std::string qacc, acc;
  for (const auto& v : f["qacc"]) qacc += (qacc.empty() ? "" : ",") + nlohmann::json(v.get<double>()).dump();
  for (const auto& v : f["base_acc"]) acc += (acc.empty() ? "" : ",") + nlohmann::json(v.get<double>()).dump();
  std::vector<std::string> inv = common;
  inv.insert(inv.end(), {"--qacc", qacc, "--base-acc", acc});
  const auto i = runJson(inv);
  CHECK((vec(i["tau"]) - vec(f["tau"])).norm() < 1e-8);
  CHECK(vec(i["base_wrench"]).norm() < 1e-8);
  const auto r = runCli({"dynamics", "--robot", kArm, "--qpos", q, "--base-twist", "0,0,0,0,0,1"});
  CHECK(r.exit_code == 2);
  CHECK(r.err == "robosandbox: error: --base-twist: only with --floating-base\n");
}
