// stack_cube's episodes with the panda of ../shared/robots (where present): the scripted solution leaves cube A
// resting on cube B, the same seed gives the same outcome, and a failed episode names why.
#include <catch2/catch.hpp>

#include <cmath>

#include "tasks/task_report.h"
#include "tests/tasks/task_panda.h"

using task_testing::panda;
using task_testing::paramsOf;

TEST_CASE("stack_cube's scripted solution leaves cube A on cube B, released, the same for the same seed",
          "[tasks][stack_cube]") {
  const task_testing::Panda* p = panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  const tasks::TaskDef& task = *tasks::findTask("stack_cube");
  const tasks::TaskParams params = task.defaults();
  const double half = params["cube_half_size"];
  for (unsigned seed = 0; seed < 3; ++seed) {
    const tasks::EpisodeOutcome o = task.run(p->arm, params, seed);
    INFO("seed " << seed << ": " << o.failure);
    CHECK(o.success);
    CHECK(o.time_to_success > 0.0);
    CHECK(o.time_to_success < o.duration);
    // A's centre a cube's edge above B's (goal), within the success condition's margins
    CHECK((o.object_end - o.goal).head<2>().norm() <= std::sqrt(2.0) * half + 0.005);
    CHECK(std::abs(o.object_end.z() - o.goal.z()) <= 0.005);
    CHECK((o.object_start - o.object_end).head<2>().norm() >= params["min_separation"] - 0.01);
    if (seed == 0) CHECK(tasks::outcomeJson(task.run(p->arm, params, 0)) == tasks::outcomeJson(o));
  }
}

TEST_CASE("a stack_cube episode that cannot succeed names why: out of reach or dropped", "[tasks][stack_cube]") {
  const task_testing::Panda* p = panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  const tasks::TaskDef& task = *tasks::findTask("stack_cube");
  CHECK(task.run(p->arm, paramsOf(task, {"spawn_x=0.8", "spawn_half_range=0.2"}), 0).failure == "no_ik");
  const tasks::EpisodeOutcome dropped = task.run(p->arm, paramsOf(task, {"grip_force=1", "cube_mass=2"}), 0);
  CHECK(dropped.failure == "dropped");
  CHECK_FALSE(dropped.success);
  CHECK(std::isnan(dropped.time_to_success));
}
