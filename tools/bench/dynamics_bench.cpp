// Inverse dynamics, the mass matrix and forward dynamics of the toy arm and the 7-DoF arm against KDL on the same
// URDF files: ChainIdSolver_RNE, ChainDynParam::JntToMass and ChainFdSolver_RNE (the mass matrix and a solve),
// each at random states within the limits. KDL's chains run from the root to the tip, so the toy arm's left pad
// is left out of KDL's work and kept in ours.
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "alloc_counter.h"
#include "bench_common.h"
#include "bench_robots.h"
#include "robot/dynamics/dynamics.h"

namespace {

using bench::BenchRobot;

// velocities and accelerations of the states: the configurations' values shifted
const Eigen::VectorXd& rate(const BenchRobot& r, std::size_t i) { return r.qs[(i + 511) & 1023]; }

void copy(const Eigen::VectorXd& from, KDL::JntArray& to) {
  for (unsigned j = 0; j < to.rows(); ++j) to(j) = from[j];
}

void inverseDynamics(benchmark::State& state, const BenchRobot& r) {
  robot::DynamicsData data(r.model);
  std::size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    robot::inverseDynamics(r.model, data, r.qs[i & 1023], rate(r, i), rate(r, i + 7));
    ++i;
    benchmark::DoNotOptimize(data.tau.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}

void kdlInverseDynamics(benchmark::State& state, const BenchRobot& r) {
  KDL::ChainIdSolver_RNE solver(r.chain, KDL::Vector(0, 0, -9.81));
  const unsigned n = r.chain.getNrOfJoints();
  KDL::JntArray q(n), qd(n), qdd(n), tau(n);
  KDL::Wrenches f(r.chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    copy(r.qs[i & 1023], q);
    copy(rate(r, i), qd);
    copy(rate(r, i + 7), qdd);
    ++i;
    solver.CartToJnt(q, qd, qdd, f, tau);
    benchmark::DoNotOptimize(tau.data.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}

void massMatrix(benchmark::State& state, const BenchRobot& r) {
  robot::DynamicsData data(r.model);
  std::size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    robot::massMatrix(r.model, data, r.qs[i++ & 1023]);
    benchmark::DoNotOptimize(data.M.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}

void kdlMassMatrix(benchmark::State& state, const BenchRobot& r) {
  KDL::ChainDynParam solver(r.chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray q(r.chain.getNrOfJoints());
  KDL::JntSpaceInertiaMatrix M(r.chain.getNrOfJoints());
  std::size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    copy(r.qs[i++ & 1023], q);
    solver.JntToMass(q, M);
    benchmark::DoNotOptimize(M.data.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}

void forwardDynamics(benchmark::State& state, const BenchRobot& r) {
  robot::DynamicsData data(r.model);
  std::size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    robot::forwardDynamics(r.model, data, r.qs[i & 1023], rate(r, i), rate(r, i + 7));
    ++i;
    benchmark::DoNotOptimize(data.qdd.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}

void kdlForwardDynamics(benchmark::State& state, const BenchRobot& r) {
  KDL::ChainFdSolver_RNE solver(r.chain, KDL::Vector(0, 0, -9.81));
  const unsigned n = r.chain.getNrOfJoints();
  KDL::JntArray q(n), qd(n), tau(n), qdd(n);
  KDL::Wrenches f(r.chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    copy(r.qs[i & 1023], q);
    copy(rate(r, i), qd);
    copy(rate(r, i + 7), tau);
    ++i;
    solver.CartToJnt(q, qd, tau, f, qdd);
    benchmark::DoNotOptimize(qdd.data.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}

void BM_ToyArmInverseDynamics(benchmark::State& s) { inverseDynamics(s, bench::toyArmRobot()); }
void BM_KdlToyArmInverseDynamics(benchmark::State& s) { kdlInverseDynamics(s, bench::toyArmRobot()); }
void BM_ToyArmMassMatrix(benchmark::State& s) { massMatrix(s, bench::toyArmRobot()); }
void BM_KdlToyArmMassMatrix(benchmark::State& s) { kdlMassMatrix(s, bench::toyArmRobot()); }
void BM_ToyArmForwardDynamics(benchmark::State& s) { forwardDynamics(s, bench::toyArmRobot()); }
void BM_KdlToyArmForwardDynamics(benchmark::State& s) { kdlForwardDynamics(s, bench::toyArmRobot()); }
void BM_SevenDofInverseDynamics(benchmark::State& s) { inverseDynamics(s, bench::sevenDof()); }
void BM_KdlSevenDofInverseDynamics(benchmark::State& s) { kdlInverseDynamics(s, bench::sevenDof()); }
void BM_SevenDofMassMatrix(benchmark::State& s) { massMatrix(s, bench::sevenDof()); }
void BM_KdlSevenDofMassMatrix(benchmark::State& s) { kdlMassMatrix(s, bench::sevenDof()); }
void BM_SevenDofForwardDynamics(benchmark::State& s) { forwardDynamics(s, bench::sevenDof()); }
void BM_KdlSevenDofForwardDynamics(benchmark::State& s) { kdlForwardDynamics(s, bench::sevenDof()); }
BENCHMARK(BM_ToyArmInverseDynamics);
BENCHMARK(BM_KdlToyArmInverseDynamics);
BENCHMARK(BM_ToyArmMassMatrix);
BENCHMARK(BM_KdlToyArmMassMatrix);
BENCHMARK(BM_ToyArmForwardDynamics);
BENCHMARK(BM_KdlToyArmForwardDynamics);
BENCHMARK(BM_SevenDofInverseDynamics);
BENCHMARK(BM_KdlSevenDofInverseDynamics);
BENCHMARK(BM_SevenDofMassMatrix);
BENCHMARK(BM_KdlSevenDofMassMatrix);
BENCHMARK(BM_SevenDofForwardDynamics);
BENCHMARK(BM_KdlSevenDofForwardDynamics);

}  // namespace
