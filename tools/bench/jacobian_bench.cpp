// Forward kinematics of every link and tip Jacobians (space and body, each with the forward kinematics it needs)
// of the toy arm and the 7-DoF arm, against KDL on the same URDF files: ChainFkSolverPos_recursive over all
// segments, and ChainJntToJacSolver at the tip.
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "alloc_counter.h"
#include "bench_common.h"
#include "bench_robots.h"
#include "robot/kinematics/jacobian.h"

namespace {

using bench::BenchRobot;
using bench::sevenDof;
using bench::toyArmRobot;

void forwardKinematics(benchmark::State& state, const BenchRobot& r) {
  robot::KinematicsData data(r.model);
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    robot::forwardKinematics(r.model, r.qs[i++ & 1023], data);
    benchmark::DoNotOptimize(data.X_WL.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
  state.counters["frames"] = static_cast<double>(data.X_WL.size());
}

void kdlAllSegments(benchmark::State& state, const BenchRobot& r) {
  KDL::ChainFkSolverPos_recursive solver(r.chain);
  std::vector<KDL::Frame> frames(r.chain.getNrOfSegments());
  KDL::JntArray q(r.chain.getNrOfJoints());
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    const Eigen::VectorXd& qi = r.qs[i++ & 1023];
    for (unsigned j = 0; j < q.rows(); ++j) q(j) = qi[j];
    solver.JntToCart(q, frames, -1);
    benchmark::DoNotOptimize(frames.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
  state.counters["frames"] = static_cast<double>(frames.size());
}

void tipJacobian(benchmark::State& state, const BenchRobot& r, robot::TwistFrame frame) {
  robot::JacobianData data(r.model);
  robot::Matrix6Xd J(6, r.model.dof());
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    robot::updateKinematics(r.model, r.qs[i++ & 1023], data);
    robot::linkJacobian(r.model, data, r.tip, frame, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}

void kdlTipJacobian(benchmark::State& state, const BenchRobot& r) {
  KDL::ChainJntToJacSolver solver(r.chain);
  KDL::Jacobian J(r.chain.getNrOfJoints());
  KDL::JntArray q(r.chain.getNrOfJoints());
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    const Eigen::VectorXd& qi = r.qs[i++ & 1023];
    for (unsigned j = 0; j < q.rows(); ++j) q(j) = qi[j];
    solver.JntToJac(q, J);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}

void BM_SevenDofForwardKinematics(benchmark::State& s) { forwardKinematics(s, sevenDof()); }
void BM_KdlSevenDofAllSegments(benchmark::State& s) { kdlAllSegments(s, sevenDof()); }
void BM_ToyArmSpaceJacobian(benchmark::State& s) { tipJacobian(s, toyArmRobot(), robot::TwistFrame::Space); }
void BM_ToyArmBodyJacobian(benchmark::State& s) { tipJacobian(s, toyArmRobot(), robot::TwistFrame::Body); }
void BM_KdlToyArmJacobian(benchmark::State& s) { kdlTipJacobian(s, toyArmRobot()); }
void BM_SevenDofSpaceJacobian(benchmark::State& s) { tipJacobian(s, sevenDof(), robot::TwistFrame::Space); }
void BM_SevenDofBodyJacobian(benchmark::State& s) { tipJacobian(s, sevenDof(), robot::TwistFrame::Body); }
void BM_KdlSevenDofJacobian(benchmark::State& s) { kdlTipJacobian(s, sevenDof()); }
BENCHMARK(BM_SevenDofForwardKinematics);
BENCHMARK(BM_KdlSevenDofAllSegments);
BENCHMARK(BM_ToyArmSpaceJacobian);
BENCHMARK(BM_ToyArmBodyJacobian);
BENCHMARK(BM_KdlToyArmJacobian);
BENCHMARK(BM_SevenDofSpaceJacobian);
BENCHMARK(BM_SevenDofBodyJacobian);
BENCHMARK(BM_KdlSevenDofJacobian);

}  // namespace
