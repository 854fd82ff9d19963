// Each task's scripted solution with the panda (its hand's mesh hulls), one episode at a time on one thread:
// 30 seeds per iteration. Counters: the success rate, the median and the slowest episode in seconds of wall
// time on the real path (TaskDef::run: IK, world building, 4.5 to 7 s simulated at 240 Hz, no images).
#include <algorithm>
#include <chrono>

#include "bench_common.h"
#include "bench_robots.h"
#include "tasks/task_registry.h"

namespace {

void BM_TaskEpisode(benchmark::State& state, const char* name) {
  const bench::PandaWithMeshes* loaded = bench::pandaWithMeshes();
  if (!loaded) {
    state.SkipWithError("the panda's URDF is not there");
    return;
  }
  const robot::Model& panda = loaded->model;
  const tasks::TaskRobot arm = tasks::gripperArm(panda, "panda_hand_tcp", "panda_finger_joint1");
  const tasks::TaskDef& task = *tasks::findTask(name);
  const tasks::TaskParams params = task.defaults();
  constexpr int kSeeds = 30;
  std::vector<double> seconds;
  int successes = 0;
  for (auto _ : state) {
    seconds.clear();
    successes = 0;
    for (unsigned s = 0; s < kSeeds; ++s) {
      const auto t0 = std::chrono::steady_clock::now();
      successes += task.run(arm, params, s).success ? 1 : 0;
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::sort(seconds.begin(), seconds.end());
  state.counters["success"] = static_cast<double>(successes) / kSeeds;
  state.counters["median_s"] = seconds[seconds.size() / 2];
  state.counters["max_s"] = seconds.back();
}
BENCHMARK_CAPTURE(BM_TaskEpisode, pick_cube, "pick_cube")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TaskEpisode, stack_cube, "stack_cube")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TaskEpisode, peg_insertion, "peg_insertion")->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
