// peg_insertion's episodes with the panda of ../shared/robots (where present): the scripted solution pushes the
// peg's head into the hole, the same seed gives the same outcome, and a failed episode names why.
#include <catch2/catch.hpp>

#include <cmath>

#include "tasks/task_report.h"
#include "tests/tasks/task_panda.h"

using task_testing::panda;
using task_testing::paramsOf;

TEST_CASE("peg_insertion's scripted solution pushes the peg's head past the hole's entrance, the same for the "
          "same seed",
          "[tasks][peg_insertion]") {
  const task_testing::Panda* p = panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  const tasks::TaskDef& task = *tasks::findTask("peg_insertion");
  const tasks::TaskParams params = task.defaults();
  for (unsigned seed = 0; seed < 3; ++seed) {
    const tasks::EpisodeOutcome o = task.run(p->arm, params, seed);
    INFO("seed " << seed << ": " << o.failure);
    CHECK(o.success);
    CHECK(o.time_to_success > 0.0);
    // the push stops 1 cm past the goal point (insert_depth into the hole, on its axis) and the head stays on
    // the axis within the clearance
    CHECK((o.object_end - o.goal).norm() <= 0.01 + params["clearance"]);
    CHECK(std::abs(o.object_end.z() - params["hole_height"]) <= params["clearance"]);
    if (seed == 0) CHECK(tasks::outcomeJson(task.run(p->arm, params, 0)) == tasks::outcomeJson(o));
  }
}

TEST_CASE("a peg_insertion episode that cannot succeed names why: dropped or short of the goal",
          "[tasks][peg_insertion]") {
  const task_testing::Panda* p = panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  const tasks::TaskDef& task = *tasks::findTask("peg_insertion");
  CHECK(task.run(p->arm, paramsOf(task, {"grip_force=1", "peg_mass=1"}), 0).failure == "dropped");
  // a hole 0.5 mm wider than the peg: the head catches on the entrance
  const tasks::EpisodeOutcome tight = task.run(p->arm, paramsOf(task, {"clearance=0.0005"}), 1);
  CHECK(tight.failure == "missed_goal");
  CHECK(std::isnan(tight.time_to_success));
  // the peg 0.81 m out to the side, clear of the box: beyond the hand's reach on the ground
  CHECK(task.run(p->arm, paramsOf(task, {"peg_x=0.7", "peg_y=-0.4", "spawn_half_range=0"}), 0).failure == "no_ik");
}
