// Motion planning for the panda (its SRDF's pairs left out, mesh hulls) around a table with a shelf over it:
// 50 queries between random collision-free in-limit configurations, each planned (RRTConnect, 1 s limit),
// shortened, smoothed and timed. Counters: the success rate, the median and the slowest plan.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>

#include "bench_common.h"
#include "plan/motion_planner.h"
#include "robot/urdf/srdf_reader.h"
#include "robot/urdf/urdf_loader.h"

namespace {

const std::string kRobots = ROBOSANDBOX_SOURCE_DIR "/../shared/robots";
const std::string kPanda = kRobots + "/example-robot-data/robots/panda_description/urdf/panda.urdf";

void BM_PlanPandaTableShelf(benchmark::State& state) {
  if (!std::filesystem::exists(kPanda)) {
    state.SkipWithError("the panda's URDF is not there");
    return;
  }
  robot::UrdfLoadOptions load;
  load.packages.package_paths = {kRobots};
  const robot::Model panda = robot::loadUrdfFile(kPanda, load);
  sim::CollisionCheckDef def;
  def.disabled = robot::readSrdfDisabledCollisions(robot::findSrdfBeside(kPanda), panda);
  const auto box = [](const std::string& name, Eigen::Vector3d size, Eigen::Vector3d at) {
    world::BodyDef b;
    b.name = name;
    b.is_static = true;
    b.geometry = robot::Geometry::box(size);
    b.X_WB.p = at;
    return b;
  };
  def.bodies = {box("table", {1.2, 1.2, 0.05}, {0.45, 0, -0.03}), box("shelf", {0.3, 0.8, 0.02}, {0.6, 0, 0.45}),
                box("left_post", {0.04, 0.04, 0.45}, {0.6, 0.38, 0.22}),
                box("right_post", {0.04, 0.04, 0.45}, {0.6, -0.38, 0.22})};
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
