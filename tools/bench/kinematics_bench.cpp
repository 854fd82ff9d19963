// The analytic models: the toy arm's closed-form T(q) and the generic forward kinematics of every link.
#include "alloc_counter.h"
#include "bench_common.h"
#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"

namespace {

void BM_ClosedFormEndEffector(benchmark::State& state) {
  const auto& qs = bench::toyArmConfigurations();
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    robot::Pose X_WE = robot::toyArmEndEffectorPose(qs[i++ & 1023]);
    benchmark::DoNotOptimize(X_WE);
  }
  bench::reportAllocations(state, before);
}
BENCHMARK(BM_ClosedFormEndEffector);

void BM_GenericForwardKinematics(benchmark::State& state) {
  const robot::Model& model = bench::toyArm();
  robot::KinematicsData data(model);
  const auto& qs = bench::toyArmConfigurations();
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    robot::forwardKinematics(model, qs[i++ & 1023], data);
    benchmark::DoNotOptimize(data.X_WL.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
  state.counters["frames"] = static_cast<double>(data.X_WL.size());
}
BENCHMARK(BM_GenericForwardKinematics);

}  // namespace
