// Motion planning for the panda (its SRDF's pairs left out, mesh hulls) around a table with a shelf over it:
// 50 queries between random collision-free in-limit configurations, each planned (RRTConnect, 1 s limit),
// shortened, smoothed and timed. Counters: the success rate, the median and the slowest plan.
#include <algorithm>
#include <chrono>
#include <random>

#include "bench_common.h"
#include "plan/motion_planner.h"
#include "bench_robots.h"

namespace {

void BM_PlanPandaTableShelf(benchmark::State& state) {
  const bench::PandaWithMeshes* loaded = bench::pandaWithMeshes();
  if (!loaded) {
    state.SkipWithError("the panda's URDF is not there");
    return;
  }
  const robot::Model& panda = loaded->model;
  sim::CollisionCheckDef def;
  def.disabled = loaded->disabled;
  def.bodies = {bench::staticBox("table", {1.2, 1.2, 0.05}, {0.45, 0, -0.03}),
                bench::staticBox("shelf", {0.3, 0.8, 0.02}, {0.6, 0, 0.45}),
                bench::staticBox("left_post", {0.04, 0.04, 0.45}, {0.6, 0.38, 0.22}),
                bench::staticBox("right_post", {0.04, 0.04, 0.45}, {0.6, -0.38, 0.22})};
  sim::CollisionChecker checker(panda, def);
  std::mt19937 rng(11);
  const auto freeSample = [&] {
    Eigen::VectorXd q(panda.dof());
    do {
      for (int i = 0; i < panda.dof(); ++i) {
        const robot::Joint& j = panda.joints()[panda.movableJoints()[i]];
        q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      }
    } while (checker.inCollision(q));
    return q;
  };
  constexpr int kQueries = 50;
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> queries;
  for (int k = 0; k < kQueries; ++k) queries.emplace_back(freeSample(), freeSample());
  std::vector<double> ms;
  int solved = 0;
  for (auto _ : state) {
    ms.clear();
    solved = 0;
    for (int k = 0; k < kQueries; ++k) {
      plan::PlanDef pd;
      pd.seed = static_cast<unsigned>(k);
      const auto t0 = std::chrono::steady_clock::now();
      const plan::PlanResult r = plan::planMotion(panda, checker, queries[k].first, queries[k].second, pd);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      solved += r.solved;
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["success"] = static_cast<double>(solved) / kQueries;
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["max_ms"] = ms.back();
}
BENCHMARK(BM_PlanPandaTableShelf)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
