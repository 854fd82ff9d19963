// pick_cube's scripted solution with the panda (its hand's mesh hulls), one episode at a time on one thread:
// 30 seeds per iteration. Counters: the success rate, the median and the slowest episode in seconds of CPU
// time on the real path (tasks::runPickCube: IK, world building, about 4.5 s simulated at 240 Hz, no images).
#include <algorithm>
#include <chrono>

#include "bench_common.h"
#include "bench_robots.h"
#include "tasks/task_registry.h"

namespace {

void BM_PickCubeEpisode(benchmark::State& state) {
  const bench::PandaWithMeshes* loaded = bench::pandaWithMeshes();
  if (!loaded) {
    state.SkipWithError("the panda's URDF is not there");
    return;
  }
  const robot::Model& panda = loaded->model;
  const tasks::TaskRobot arm = tasks::gripperArm(panda, "panda_hand_tcp", "panda_finger_joint1");
  const tasks::TaskParams params = tasks::pickCubeParams();
  constexpr int kSeeds = 30;
  std::vector<double> seconds;
  int successes = 0;
  for (auto _ : state) {
    seconds.clear();
    successes = 0;
    for (unsigned s = 0; s < kSeeds; ++s) {
      const auto t0 = std::chrono::steady_clock::now();
      successes += tasks::runPickCube(arm, params, s).success ? 1 : 0;
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::sort(seconds.begin(), seconds.end());
  state.counters["success"] = static_cast<double>(successes) / kSeeds;
  state.counters["median_s"] = seconds[seconds.size() / 2];
  state.counters["max_s"] = seconds.back();
}
BENCHMARK(BM_PickCubeEpisode)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
