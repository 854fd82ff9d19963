// robosandbox plan: a path for the 7-DoF arm under the example scene's shelf, written as a scene that run executes
// and passes, the same bytes for the same seed, and one-line errors for bad plans and arguments.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

const std::string kScene = ROBOSANDBOX_SOURCE_DIR "/scenes/examples/seven_dof_table.yaml";
const std::string kHome = "0,-0.3,0,-2.2,0,2.0,0.8";

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("plan writes a scene whose trajectory run executes and passes, the same for the same seed",
          "[tools][plan]") {
  TempDir dir;
  const std::string out = dir.path() + "/plan.yaml";
  const auto r = runCli({"plan", "--scene", kScene, "--start-qpos", kHome, "--goal-pose", "0.7,0.1,0.15,0,1,0,0",
                         "-o", out});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("Planned seven_dof_arm from [0, -0.3, 0, -2.2, 0, 2, 0.8] to "));
  CHECK_THAT(r.out, Contains("wrote " + out + " (trajectory case 'plan', "));
  const std::string first = slurp(out);
  CHECK_THAT(first, Contains("static: true"));
  const auto again = runCli({"plan", "--scene", kScene, "--start-qpos", kHome, "--goal-pose", "0.7,0.1,0.15,0,1,0,0",
                             "-o", dir.path() + "/again.yaml"});
  REQUIRE(again.exit_code == 0);
  CHECK(slurp(dir.path() + "/again.yaml") == first);
  const auto run = runCli({"run", out, "--out", dir.path() + "/out"});
  INFO(run.out << run.err);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.out, Contains("PASS"));
  const auto json = runCli({"plan", "--scene", kScene, "--start-qpos", kHome, "--goal-qpos", "0.3,0,0,-2.0,0,2.0,0.8",
                            "--json"});
  REQUIRE(json.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  CHECK(j["solved"] == true);
  CHECK(j["trajectory"].size() == j["times"].size());
  CHECK(j["peak_velocity_ratio"].get<double>() <= 1.0);
}

TEST_CASE("plan says why there is no plan, and refuses bad arguments with one line", "[tools][plan]") {
  const auto blocked = runCli({"plan", "--scene", kScene, "--start-qpos", kHome, "--goal-qpos", "0,0,0,0,0,0,0"});
  CHECK(blocked.exit_code == 1);
  CHECK_THAT(blocked.out, Contains("No plan for seven_dof_arm: the goal is outside the joint limits at joint4"));
  const auto planner = runCli({"plan", "--scene", kScene, "--start-qpos", kHome, "--goal-qpos", kHome, "--planner", "X"});
  CHECK(planner.exit_code == 2);
  CHECK_THAT(planner.err, Contains("--planner: unknown planner 'X' (planners: RRTConnect,"));
  const auto limit = runCli({"plan", "--scene", kScene, "--start-qpos", kHome, "--goal-qpos", kHome, "--time-limit", "0"});
  CHECK(limit.exit_code == 2);
  CHECK_THAT(limit.err, Contains("--time-limit: expected (0, 3600] s"));
  const auto none = runCli({"plan", "--scene", kScene});
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("plan: give --goal-qpos Q or --goal-pose P"));
}
