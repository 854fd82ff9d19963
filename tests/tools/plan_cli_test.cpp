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
  // run with the drives, the arm touches no obstacle: no contact of a link with a body in contacts.csv
  std::istringstream contacts(slurp(dir.path() + "/out/plan/contacts.csv"));
  std::string line;
  std::getline(contacts, line);
  CHECK(line == "scene,case,step,time,a,b,x,y,z,nx,ny,nz,normal_force,friction_force");
  int rows = 0;
  while (std::getline(contacts, line)) {
    ++rows;
    CHECK(line.find("body/") == std::string::npos);
  }
  CHECK(rows == 0);
  // and ends within 1e-3 rad of the goal: the last logged step of every joint against the plan's last waypoint
  const std::string plan_text = slurp(out);
  const std::size_t last = plan_text.rfind("q: [");
  REQUIRE(last != std::string::npos);
  std::istringstream goal_text(plan_text.substr(last + 4, plan_text.find(']', last) - last - 4));
  std::vector<double> goal;
  for (std::string v; std::getline(goal_text, v, ',');) goal.push_back(std::stod(v));
  REQUIRE(goal.size() == 7);
  std::istringstream joints(slurp(dir.path() + "/out/plan/joints.csv"));
  std::getline(joints, line);
  std::vector<std::string> rows_text;
  while (std::getline(joints, line)) rows_text.push_back(line);
  REQUIRE(rows_text.size() >= 7);
  for (std::size_t k = rows_text.size() - 7; k < rows_text.size(); ++k) {
    std::istringstream fields(rows_text[k]);
    std::vector<std::string> f;
    for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
    const std::size_t joint = std::stoul(f[4].substr(5)) - 1;  // "jointN"
    CHECK(std::abs(std::stod(f[5]) - goal[joint]) < 1e-3);
  }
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
