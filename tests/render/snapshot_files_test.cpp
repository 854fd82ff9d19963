// The snapshot files of a scene run: a rerun leaves only its own, an unfinished run leaves none.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <set>
#include <string>

#include "scenes/batch_runner.h"
#include "../tools/cli_runner.h"
#include "drawing/scene_snapshots.h"

namespace fs = std::filesystem;

namespace {

std::string snapshotScene(int every, int steps = 60) {
  return "name: snaps\nrobot: {urdf: toy_arm}\n"
         "cameras:\n  - {name: cam, position: [6, -6, 5], look_at: [0, 1, 1], width: 64, height: 48}\n"
         "cases:\n  - {name: a, set: [0.3, 0.2, 0.1], steps: " +
         std::to_string(steps) + ", snapshots: {every: " + std::to_string(every) + "}}\n";
}

std::set<std::string> pngsIn(const std::string& folder) {
  std::set<std::string> names;
  std::error_code ec;
  if (!fs::exists(folder)) return names;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().extension() == ".png") names.insert(e.path().filename().string());
  return names;
}

}  // namespace

TEST_CASE("a rerun with other snapshot steps leaves only its own snapshots", "[render][scenes][snapshots]") {
  tools_test::TempDir dir;
  const std::string scene = dir.write("snaps.yaml", snapshotScene(30));
  scenes::BatchOptions options;
  options.out_dir = dir.path() + "/out";
  options.snapshots = drawing::makeSnapshotWriter;
  REQUIRE(scenes::runBatch({{scene, ""}}, options).exitCode() == 0);
  CHECK(pngsIn(options.out_dir + "/snaps") == std::set<std::string>{"a_0_cam.png", "a_30_cam.png", "a_60_cam.png"});
  dir.write("snaps.yaml", snapshotScene(60));
  REQUIRE(scenes::runBatch({{scene, ""}}, options).exitCode() == 0);
  CHECK(pngsIn(options.out_dir + "/snaps") == std::set<std::string>{"a_0_cam.png", "a_60_cam.png"});
}

TEST_CASE("a scene stopped while it takes snapshots leaves no snapshot behind", "[render][scenes][snapshots]") {
  tools_test::TempDir dir;
  const std::string scene = dir.write("snaps.yaml", snapshotScene(1, 2000));
  std::atomic<bool> stop{false};
  scenes::BatchOptions options;
  options.out_dir = dir.path() + "/out";
  options.stop = &stop;
  int taken = 0;
  // the real writer, and a stop request once it has written a few images
  options.snapshots = [&](const scenes::SceneDef& s, const robot::Model& m, const std::string& folder) {
    scenes::SnapshotFn writer = drawing::makeSnapshotWriter(s, m, folder);
    return scenes::SnapshotFn([&, writer](const scenes::CaseDef& c, long step, const std::vector<robot::Pose>& X_WL,
                                         const std::vector<robot::Pose>& X_WB) {
      writer(c, step, X_WL, X_WB);
      if (++taken == 5) stop = true;
    });
  };
  const scenes::BatchReport r = scenes::runBatch({{scene, ""}}, options);
  CHECK(r.scenes[0].status == scenes::SceneStatus::Interrupted);
  CHECK(taken >= 5);
  CHECK(pngsIn(options.out_dir + "/snaps").empty());
  CHECK_FALSE(fs::exists(options.out_dir + "/snaps/summary.json"));
}
