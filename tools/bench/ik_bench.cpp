// Inverse kinematics against KDL's ChainIkSolverPos_LMA on the same 10,000 reachable full poses (forward
// kinematics of random in-limit configurations), both from the zero seed: the success rate within 1e-6 m and
// 1e-6 rad, and the median time of one solve. KDL solves without restarts or limits, with unit weights on all six
// error components.
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <random>

#include "bench_common.h"
#include "bench_robots.h"
#include "robot/kinematics/inverse_kinematics.h"
#include "robot/kinematics/kinematics.h"

namespace {

constexpr int kTargets = 10000;
constexpr double kTolerance = 1e-6;  // m and rad

// the targets of one robot: the chain tip's pose at random in-limit configurations (fixed seed)
const std::vector<robot::Pose>& targetsOf(const bench::BenchRobot& r) {
  static std::map<const bench::BenchRobot*, std::vector<robot::Pose>> cache;
  std::vector<robot::Pose>& out = cache[&r];
  if (!out.empty()) return out;
  std::mt19937 rng(99);
  robot::KinematicsData fk(r.model);
  Eigen::VectorXd q(r.model.dof());
  for (int k = 0; k < kTargets; ++k) {
    for (int i = 0; i < r.model.dof(); ++i) {
      const robot::Joint& j = r.model.joints()[r.model.movableJoints()[i]];
      q[i] = std::uniform_real_distribution<double>(j.limited() ? j.lower : -M_PI, j.limited() ? j.upper : M_PI)(rng);
    }
    robot::forwardKinematics(r.model, q, fk);
    out.push_back(fk.X_WL[static_cast<std::size_t>(r.tip)]);
  }
  return out;
}

// the per-solve times' median and the success rate as counters
void report(benchmark::State& state, std::vector<double>& us, int successes) {
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[us.size() * 99 / 100];
  state.counters["success"] = static_cast<double>(successes) / static_cast<double>(us.size());
}

void ikFullPose(benchmark::State& state, const bench::BenchRobot* r) {
  if (!r) {
    state.SkipWithError("robot file not found");
    return;
  }
  const std::vector<robot::Pose>& targets = targetsOf(*r);
  robot::InverseKinematics ik(r->model, r->tip);
  robot::KinematicsData fk(r->model);
  Eigen::VectorXd q(r->model.dof());
  std::vector<double> us;
  us.reserve(kTargets);
  int successes = 0;
  double iterations = 0, attempts = 0, first = 0, first_iterations = 0;
  for (auto _ : state) {
    us.clear();
    successes = 0;
    iterations = attempts = first = first_iterations = 0;
    for (const robot::Pose& X : targets) {
      q.setZero();
      const auto t0 = std::chrono::steady_clock::now();
      const robot::IkResult res = ik.solve(X, q);
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      iterations += res.iterations;
      attempts += res.attempts;
      if (res.attempts == 1 && res.converged) {
        ++first;
        first_iterations += res.iterations;
      }
      robot::forwardKinematics(r->model, q, fk);
      const robot::Pose& got = fk.X_WL[static_cast<std::size_t>(r->tip)];
      successes += res.converged && robot::translationDistance(got, X) <= kTolerance &&
                   robot::rotationDistance(got, X) <= kTolerance;
    }
  }
  report(state, us, successes);
  state.counters["iterations"] = iterations / kTargets;
  state.counters["attempts"] = attempts / kTargets;
  state.counters["seed_ok"] = first / kTargets;  // converged from the seed, without restarts
  state.counters["seed_iters"] = first > 0 ? first_iterations / first : 0.0;
}

void kdlFullPose(benchmark::State& state, const bench::BenchRobot* r) {
  if (!r) {
    state.SkipWithError("robot file not found");
    return;
  }
  const std::vector<robot::Pose>& targets = targetsOf(*r);
  Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
  KDL::ChainIkSolverPos_LMA solver(r->chain, weights, 1e-7, 500);
  const unsigned n = r->chain.getNrOfJoints();
  KDL::JntArray seed(n), out(n);
  robot::KinematicsData fk(r->model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(r->model.dof());
  std::vector<double> us;
  us.reserve(kTargets);
  int successes = 0;
  for (auto _ : state) {
    us.clear();
    successes = 0;
    for (const robot::Pose& X : targets) {
      KDL::Frame goal;
      for (int a = 0; a < 3; ++a) {
        goal.p(a) = X.p[a];
        for (int b = 0; b < 3; ++b) goal.M(a, b) = X.R(a, b);
      }
      SetToZero(seed);
      const auto t0 = std::chrono::steady_clock::now();
      solver.CartToJnt(seed, goal, out);
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      // the chain's joints are the model's first n values of q (the panda's fingers stay at 0)
      for (unsigned i = 0; i < n; ++i) q[i] = out(i);
      robot::forwardKinematics(r->model, q, fk);
      const robot::Pose& got = fk.X_WL[static_cast<std::size_t>(r->tip)];
      successes += robot::translationDistance(got, X) <= kTolerance && robot::rotationDistance(got, X) <= kTolerance;
    }
  }
  report(state, us, successes);
}

void BM_IkSevenDofFullPose(benchmark::State& state) { ikFullPose(state, &bench::sevenDof()); }
void BM_KdlLmaSevenDofFullPose(benchmark::State& state) { kdlFullPose(state, &bench::sevenDof()); }
void BM_IkPandaFullPose(benchmark::State& state) { ikFullPose(state, bench::panda()); }
void BM_KdlLmaPandaFullPose(benchmark::State& state) { kdlFullPose(state, bench::panda()); }
BENCHMARK(BM_IkSevenDofFullPose)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KdlLmaSevenDofFullPose)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IkPandaFullPose)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KdlLmaPandaFullPose)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
