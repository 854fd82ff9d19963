// pick_cube's episodes with the panda of ../shared/robots (where present): the scripted solution succeeds, the same
// seed gives the same outcome bytes whatever the threads and shards, and a failed episode names why.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "tasks/task_batch.h"
#include "tests/tasks/task_panda.h"

namespace fs = std::filesystem;

namespace {

using task_testing::panda;
using task_testing::Panda;

using Folder = task_testing::TempFolder;
using task_testing::readFile;

}  // namespace

TEST_CASE("pick_cube's scripted solution lifts the cube to its goal and logs the same bytes for the same seed",
          "[tasks][pick_cube]") {
  const Panda* p = panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  const tasks::TaskDef& task = *tasks::findTask("pick_cube");
  const tasks::TaskParams params = task.defaults();
  Folder one, split;
  tasks::TaskBatchDef def;
  def.seeds = {0, 4};
  def.folder = one.path.string();
  const std::vector<tasks::EpisodeOutcome> all = tasks::runTaskBatch(task, p->arm, params, def);
  REQUIRE(all.size() == 4);
  for (const tasks::EpisodeOutcome& o : all) {
    INFO("seed " << o.seed << ": " << o.failure);
    CHECK(o.success);
    CHECK((o.object_end - o.goal).norm() <= params["goal_tolerance"]);
    CHECK(o.time_to_success > 0.0);
  }
  // two shards on two threads each, the second resumed over the first's outcomes
  def.folder = split.path.string();
  def.threads = 2;
  def.shards = 2;
  def.shard = 1;
  CHECK(tasks::runTaskBatch(task, p->arm, params, def).size() == 2);
  def.shard = 2;
  def.resume = true;
  CHECK(tasks::runTaskBatch(task, p->arm, params, def).size() == 4);
  for (int s = 0; s < 4; ++s) {
    const std::string name = "/" + std::to_string(s) + "/outcome.json";
    CHECK(readFile(one.path.string() + name) == readFile(split.path.string() + name));
  }
  CHECK(readFile(one.path.string() + "/report.json") == readFile(split.path.string() + "/report.json"));
}

TEST_CASE("a pick_cube episode that cannot succeed names why: out of reach, dropped or short of the goal",
          "[tasks][pick_cube]") {
  const Panda* p = panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  const tasks::TaskDef& task = *tasks::findTask("pick_cube");
  tasks::TaskParams far = task.defaults();
  far.set("spawn_x=0.8");
  far.set("spawn_half_range=0.2");
  CHECK(task.run(p->arm, far, 0).failure == "no_ik");  // the cube 0.97 m out: beyond the panda's reach
  tasks::TaskParams weak = task.defaults();
  weak.set("grip_force=1");
  weak.set("cube_mass=1");
  const tasks::EpisodeOutcome dropped = task.run(p->arm, weak, 0);
  CHECK(dropped.failure == "dropped");
  CHECK(std::isnan(dropped.time_to_success));
  tasks::TaskParams strict = task.defaults();
  strict.set("goal_tolerance=0.001");
  strict.set("cube_friction=0.2");
  CHECK(task.run(p->arm, strict, 0).failure == "missed_goal");
}
