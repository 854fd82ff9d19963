// A collision check of the panda (its collision meshes as convex hulls, its SRDF's pairs left out) against a table
// and five boxes, at random in-limit configurations: one sim::CollisionChecker::check per iteration.
#include <filesystem>
#include <random>

#include "bench_common.h"
#include "robot/urdf/srdf_reader.h"
#include "robot/urdf/urdf_loader.h"
#include "sim/collision_checker.h"

namespace {

const std::string kRobots = ROBOSANDBOX_SOURCE_DIR "/../shared/robots";
const std::string kPanda = kRobots + "/example-robot-data/robots/panda_description/urdf/panda.urdf";

void BM_CollisionCheckPandaTableFiveBoxes(benchmark::State& state) {
  if (!std::filesystem::exists(kPanda)) {
    state.SkipWithError("the panda's URDF is not there");
    return;
  }
  robot::UrdfLoadOptions load;
  load.packages.package_paths = {kRobots};
  const robot::Model panda = robot::loadUrdfFile(kPanda, load);
  sim::CollisionCheckDef def;
  def.disabled = robot::readSrdfDisabledCollisions(robot::findSrdfBeside(kPanda), panda);
  world::BodyDef table;
  table.name = "table";
  table.is_static = true;
  table.geometry = robot::Geometry::box(Eigen::Vector3d(1.2, 0.8, 0.05));
  table.X_WB.p = Eigen::Vector3d(0.5, 0, -0.03);
  def.bodies.push_back(table);
  for (int k = 0; k < 5; ++k) {
    world::BodyDef box;
    box.name = "box" + std::to_string(k);
    box.is_static = true;
    box.geometry = robot::Geometry::box(Eigen::Vector3d(0.1, 0.1, 0.2));
    box.X_WB.p = Eigen::Vector3d(0.35 + 0.1 * k, -0.3 + 0.15 * k, 0.1);
    def.bodies.push_back(box);
  }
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
