// A task episode watched: `task --video` draws each episode of the run from its logs, and `replay` and `view`
// read an episode's folder like a scene's (the panda of ../shared/robots, where present).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "../tools/cli_runner.h"
#include "tests/image/video_probe.h"

namespace fs = std::filesystem;

namespace {

bool havePanda() {
  return static_cast<bool>(std::ifstream(ROBOSANDBOX_SOURCE_DIR
                                         "/../shared/robots/example-robot-data/robots/panda_description/urdf/panda.urdf"));
}

}  // namespace

TEST_CASE("task --video films each episode of the run, and replay and view read an episode's folder",
          "[render][tasks][video][cli]") {
  if (!havePanda()) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  tools_test::TempDir dir;
  const std::string out = dir.path() + "/out";
  const tools_test::CliResult r =
      tools_test::runCli({"task", "pick_cube", "--seeds", "0:2", "--shard", "2/2", "--video", "--fps", "4",
                          "--out", out});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // the shard's one seed, 4.5 s at 4 frames a second and the last state
  CHECK(video_test::probe(out + "/pick_cube/1/episode.mp4").at("nb_read_frames") == "19");
  CHECK(!fs::exists(out + "/pick_cube/0"));
  const tools_test::CliResult view = tools_test::runCli({"view", out + "/pick_cube/1", "-o", dir.path() + "/e.html"});
  INFO(view.err);
  CHECK(view.exit_code == 0);
  CHECK(fs::file_size(dir.path() + "/e.html") > 1000);
  const tools_test::CliResult replay = tools_test::runCli(
      {"replay", out + "/pick_cube/1", "--fps", "2", "--camera", "front", "--video", dir.path() + "/r.mp4"});
  INFO(replay.err);
  CHECK(replay.exit_code == 0);
  CHECK(video_test::probe(dir.path() + "/r.mp4").at("nb_read_frames") == "10");
}

TEST_CASE("task --fps out of range is refused before anything runs", "[render][tasks][cli]") {
  tools_test::TempDir dir;
  const tools_test::CliResult r =
      tools_test::runCli({"task", "pick_cube", "--seeds", "0:1", "--log", "--fps", "0", "--out", dir.path() + "/o"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--fps"));
  CHECK(!fs::exists(dir.path() + "/o"));
}
