// A collision check of the panda (its collision meshes as convex hulls, its SRDF's pairs left out) against a table
// and five boxes, at random in-limit configurations: one sim::CollisionChecker::check per iteration.
#include <random>

#include "bench_common.h"
#include "bench_robots.h"
#include "sim/collision_checker.h"

namespace {

void BM_CollisionCheckPandaTableFiveBoxes(benchmark::State& state) {
  const bench::PandaWithMeshes* loaded = bench::pandaWithMeshes();
  if (!loaded) {
    state.SkipWithError("the panda's URDF is not there");
    return;
  }
  const robot::Model& panda = loaded->model;
  sim::CollisionCheckDef def;
  def.disabled = loaded->disabled;
  def.bodies.push_back(bench::staticBox("table", {1.2, 0.8, 0.05}, {0.5, 0, -0.03}));
  for (int k = 0; k < 5; ++k)
    def.bodies.push_back(bench::staticBox("box" + std::to_string(k), {0.1, 0.1, 0.2}, {0.35 + 0.1 * k, -0.3 + 0.15 * k, 0.1}));
  sim::CollisionChecker checker(panda, def);
  std::mt19937 rng(3);
  std::vector<Eigen::VectorXd> qs(1024, Eigen::VectorXd(panda.dof()));
  for (Eigen::VectorXd& q : qs)
    for (int i = 0; i < panda.dof(); ++i) {
      const robot::Joint& j = panda.joints()[panda.movableJoints()[i]];
      q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
  std::size_t i = 0, colliding = 0, checks = 0;
  for (auto _ : state) {
    colliding += !checker.check(qs[i++ & 1023]).empty();
    ++checks;
  }
  state.counters["colliding"] = static_cast<double>(colliding) / static_cast<double>(checks);
  state.counters["hulls"] = static_cast<double>(panda.links().size());
}
BENCHMARK(BM_CollisionCheckPandaTableFiveBoxes)->Unit(benchmark::kMicrosecond);

}  // namespace
