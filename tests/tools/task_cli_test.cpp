// robosandbox task: the list, a task's parameters, a batch's report with its fixed keys, and refusals that write
// nothing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace fs = std::filesystem;
using tools_test::runCli;
using tools_test::TempDir;

TEST_CASE("task --list names one task a line and NAME --help lists its parameters with units", "[tools][task]") {
  const auto list = runCli({"task", "--list"});
  CHECK(list.exit_code == 0);
  CHECK(list.out == "pick_cube\nstack_cube\npeg_insertion\n");
  const auto help = runCli({"task", "pick_cube", "--help"});
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("cube_half_size = 0.02 m") && Catch::Contains("cube_mass = 0.1 kg") &&
                           Catch::Contains("grip_force = 20 N"));
}

TEST_CASE("task refuses an unknown task, a bad seed range or parameter with exit 2 and writes nothing",
          "[tools][task]") {
  TempDir dir;
  const std::string out = dir.path() + "/out";
  const auto unknown = runCli({"task", "pick_cub", "--out", out});
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("task: no task 'pick_cub' (robosandbox task --list)"));
  const auto seeds = runCli({"task", "pick_cube", "--seeds", "9:3", "--out", out});
  CHECK(seeds.exit_code == 2);
  CHECK_THAT(seeds.err, Catch::Contains("--seeds: expected A < B, got '9:3'"));
  const auto param = runCli({"task", "pick_cube", "--param", "cube_mass=0", "--out", out});
  CHECK(param.exit_code == 2);
  CHECK_THAT(param.err, Catch::Contains("--param cube_mass=0: expected 0.001 to 2 kg, got 0"));
  const auto shard = runCli({"task", "pick_cube", "--shard", "3/2", "--out", out});
  CHECK(shard.exit_code == 2);
  CHECK(!fs::exists(out));
}

TEST_CASE("task NAME --seeds A:B writes report.json with the success rate, its interval and every outcome",
          "[tools][task]") {
  const std::string panda = ROBOSANDBOX_SOURCE_DIR
      "/../shared/robots/example-robot-data/robots/panda_description/urdf/panda.urdf";
  if (!std::ifstream(panda)) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  TempDir dir;
  const auto r = runCli({"task", "pick_cube", "--seeds", "3:5", "--param", "cube_half_size=0.025", "-j", "2",
                         "--out", dir.path()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir.path() + "/pick_cube/report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["task"] == "pick_cube");
  CHECK(j["seeds"] == nlohmann::json::array({3, 5}));
  CHECK(j["episodes"] == 2);
  CHECK(j["successes"] == 2);
  CHECK(j["success_rate"] == 1.0);
  CHECK(j["ci95"].size() == 2);
  CHECK(j["params"]["cube_half_size"] == 0.025);
  REQUIRE(j["outcomes"].size() == 2);
  CHECK(j["outcomes"][0]["seed"] == 3);
  CHECK(j["outcomes"][0]["success"] == true);
  CHECK(j["outcomes"][0]["time_to_success"].is_number());
  CHECK(j["outcomes"][0]["failure"].is_null());
  CHECK(fs::exists(dir.path() + "/pick_cube/4/outcome.json"));
}
