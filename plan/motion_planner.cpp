#include "plan/motion_planner.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <random>
#include <stdexcept>

namespace plan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// uniform samples from our own generator, so that a plan depends on its seed only, not on what ran before
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : ob::StateSampler(space), gen_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto* s = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = s->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < s->getDimension(); ++i)
      v->values[i] = std::uniform_real_distribution<double>(b.low[i], b.high[i])(gen_);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* s = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = s->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* c = near->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < s->getDimension(); ++i)
      v->values[i] = std::uniform_real_distribution<double>(std::max(b.low[i], c->values[i] - distance),
                                                            std::min(b.high[i], c->values[i] + distance))(gen_);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto* s = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = s->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* c = mean->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < s->getDimension(); ++i)
      v->values[i] = std::clamp(std::normal_distribution<double>(c->values[i], stddev)(gen_), b.low[i], b.high[i]);
  }

 private:
  std::mt19937 gen_;
};

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "RRTConnect") {
    auto p = std::make_shared<og::RRTConnect>(si);
    p->setNearestNeighbors<ompl::NearestNeighborsLinear>();  // deterministic (GNAT picks pivots at random)
    return p;
  }
  if (name == "RRT") return std::make_shared<og::RRT>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "LazyPRM") return std::make_shared<og::LazyPRM>(si);
  if (name == "EST") return std::make_shared<og::EST>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "BKPIECE1") return std::make_shared<og::BKPIECE1>(si);
  if (name == "SBL") return std::make_shared<og::SBL>(si);
  return nullptr;
}

Eigen::VectorXd toVector(const ob::State* s, int n) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return Eigen::Map<const Eigen::VectorXd>(v->values, n);
}

void checkDef(const PlanDef& d) {
  const auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  bool known = false;
  for (const std::string& n : plannerNames()) known = known || n == d.planner;
  if (!known) {
    std::string names;
    for (const std::string& n : plannerNames()) names += (names.empty() ? "" : ", ") + n;
    bad("planner: unknown planner '" + d.planner + "' (planners: " + names + ")");
  }
  if (!(d.time_limit > 0 && d.time_limit <= 3600)) bad("time_limit: expected (0, 3600] s");
  if (!(d.resolution > 0 && d.resolution <= 1)) bad("resolution: expected (0, 1] rad or m");
  if (!(d.velocity_scale >= 1e-3 && d.velocity_scale <= 1)) bad("velocity_scale: expected [0.001, 1]");
  if (!(d.acceleration_per_velocity >= 1e-3 && d.acceleration_per_velocity <= 1e6))
    bad("acceleration_per_velocity: expected [0.001, 1e6] per second");
  if (!(d.dt >= 1e-4 && d.dt <= 1)) bad("dt: expected [0.0001, 1] s");
  if (d.ik_goals < 1) bad("ik_goals: expected >= 1");
}

// the joint space of `model`: one bounded axis per value of q (continuous joints within [-pi, pi])
struct JointSpace {
  std::shared_ptr<ob::RealVectorStateSpace> space;
  Eigen::VectorXd lower, upper, velocity;
};

JointSpace jointSpace(const robot::Model& model, const PlanDef& def) {
  const int n = model.dof();
  JointSpace js{std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n)), Eigen::VectorXd(n),
                Eigen::VectorXd(n), Eigen::VectorXd(n)};
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int ji : model.movableJoints()) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    if (j.type == robot::JointType::Floating || j.planar)
      throw robot::ModelError("planning: joint '" + j.name + "' is floating or planar; plan for the arm with its "
                              "base placed instead");
    const int qi = j.q_index;
    js.lower[qi] = j.limited() ? j.lower : -M_PI;
    js.upper[qi] = j.limited() ? j.upper : M_PI;
    js.velocity[qi] = def.velocity_scale * (j.velocity > 0 ? j.velocity : 1.0);
    bounds.setLow(static_cast<unsigned>(qi), js.lower[qi]);
    bounds.setHigh(static_cast<unsigned>(qi), js.upper[qi]);
  }
  js.space->setBounds(bounds);
  return js;
}

// shortcuts: from each kept state, straight to the farthest later one the motion validator accepts
og::PathGeometric shortcut(const ob::SpaceInformationPtr& si, const og::PathGeometric& path) {
  og::PathGeometric out(si);
  const std::size_t n = path.getStateCount();
  std::size_t i = 0;
  out.append(path.getState(0));
  while (i + 1 < n) {
    std::size_t j = n - 1;
    while (j > i + 1 && !si->checkMotion(path.getState(i), path.getState(j))) --j;
    out.append(path.getState(j));
    i = j;
  }
  return out;
}

std::once_flag g_ompl_setup;

}  // namespace

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = {"RRTConnect", "RRT", "RRTstar", "PRM", "LazyPRM",
                                                 "EST", "KPIECE1", "BKPIECE1", "SBL"};
  return names;
}

PlanResult planMotion(const robot::Model& model, sim::CollisionChecker& checker, const Eigen::VectorXd& start,
                      const Eigen::VectorXd& goal, const PlanDef& def) {
  checkDef(def);
  const int n = model.dof();
  if (start.size() != n || goal.size() != n)
    throw robot::ModelError("planning: expected start and goal of " + std::to_string(n) + " joint values");
  std::call_once(g_ompl_setup, [&] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(def.seed + 1);  // for planners with generators of their own (a process's first plan)
  });
  PlanResult r;
  r.goal = goal;
  JointSpace js = jointSpace(model, def);
  if (n == 0 || !((js.upper - js.lower).maxCoeff() > 0)) {
    r.message = "the robot has no joint that moves";
    return r;
  }
  const unsigned seed = def.seed;
  js.space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(js.space);
  Eigen::VectorXd q(n);
  long checked = 0;
  si->setStateValidityChecker([&](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < n; ++i) q[i] = v->values[i];
    ++checked;
    return js.space->satisfiesBounds(s) && !checker.inCollision(q);
  });
  // OMPL takes the resolution as a fraction of the space's extent, below 1
  si->setStateValidityCheckingResolution(std::min(def.resolution / js.space->getMaximumExtent(), 0.5));
  si->setup();
  const auto bad = [&](const Eigen::VectorXd& x, const char* what) -> std::string {
    for (int i = 0; i < n; ++i)
      if (!(x[i] >= js.lower[i] - 1e-12 && x[i] <= js.upper[i] + 1e-12))
        return std::string(what) + " is outside the joint limits at " + model.qName(i);
    if (checker.inCollision(x)) {
      const sim::CollisionPair& p = checker.check(x).front();
      const auto name = [&](const sim::CollisionSide& side) {
        return side.kind == sim::CollisionSide::Kind::Link ? model.links()[static_cast<std::size_t>(side.index)].name
                                                           : "body " + std::to_string(side.index);
      };
      return std::string(what) + " collides (" + name(p.a) + " with " + name(p.b) + ")";
    }
    return "";
  };
  for (const auto& [x, what] : {std::pair{&start, "the start"}, std::pair{&goal, "the goal"}}) {
    const std::string why = bad(*x, what);
    if (!why.empty()) {
      r.message = why;
      r.checked_states = checked;
      return r;
    }
  }
  og::SimpleSetup ss(si);
  ob::ScopedState<> s0(js.space), s1(js.space);
  for (int i = 0; i < n; ++i) {
    s0[static_cast<unsigned>(i)] = start[i];
    s1[static_cast<unsigned>(i)] = goal[i];
  }
  ss.setStartAndGoalStates(s0, s1);
  ss.setPlanner(makePlanner(def.planner, si));
  const auto t0 = std::chrono::steady_clock::now();
  og::PathGeometric path(si);
  if (si->checkMotion(s0.get(), s1.get())) {  // a straight line needs no planner
    path.append(s0.get());
    path.append(s1.get());
  } else {
    const ob::PlannerStatus status = ss.solve(def.time_limit);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      r.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.checked_states = checked;
      r.message = std::string("no path found by ") + def.planner + " within " + std::to_string(def.time_limit) + " s";
      return r;
    }
    path = ss.getSolutionPath();
  }
  r.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.planner_states = static_cast<int>(path.getStateCount());
  if (def.simplify && path.getStateCount() > 2) {
    path = shortcut(si, path);
    og::PathSimplifier simplifier(si);
    simplifier.smoothBSpline(path, 3);  // deterministic: moves states only where the new segments are valid
    path = shortcut(si, path);
  }
  for (std::size_t k = 0; k < path.getStateCount(); ++k) r.path.push_back(toVector(path.getState(k), n));
  for (std::size_t k = 1; k < r.path.size(); ++k) r.path_length += (r.path[k] - r.path[k - 1]).norm();
  // timed as a cubic; where the cubic leaves the checked corridor into a collision, along the straight segments
  const Eigen::VectorXd acceleration = def.acceleration_per_velocity * js.velocity;
  r.timed = timePath(r.path, js.velocity, acceleration, def.dt, r.path.size() <= 2);
  constexpr std::size_t kMaxSamples = 1000000;  // a path timed over more samples is refused, not written
  if (r.timed.q.size() > kMaxSamples) {
    r.message = "the timed path would take " + std::to_string(r.timed.duration) + " s, over " +
                std::to_string(kMaxSamples) + " samples of " + std::to_string(def.dt) + " s";
    r.timed = TimedPath{};
    r.checked_states = checked;
    return r;
  }
  ob::ScopedState<> a(js.space), b(js.space);
  const auto motionValid = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    for (int i = 0; i < n; ++i) {
      a[static_cast<unsigned>(i)] = x[i];
      b[static_cast<unsigned>(i)] = y[i];
    }
    return si->checkMotion(a.get(), b.get());
  };
  bool valid = true;
  for (std::size_t k = 1; k < r.timed.q.size() && valid; ++k) valid = motionValid(r.timed.q[k - 1], r.timed.q[k]);
  if (!valid) {
    r.smooth = false;
    r.timed = timePath(r.path, js.velocity, acceleration, def.dt, true);
  }
  r.checked_states = checked;
  r.solved = true;
  r.message = std::string("planned with ") + def.planner + ": " + std::to_string(r.planner_states) +
              " states shortened to " + std::to_string(r.path.size()) + ", timed over " +
              std::to_string(r.timed.duration) + " s";
  return r;
}

PlanResult planToPose(const robot::Model& model, sim::CollisionChecker& checker, const Eigen::VectorXd& start,
                      int link, const robot::Pose& X_RT, const PlanDef& def) {
  checkDef(def);
  robot::InverseKinematics ik(model, link, def.ik);
  std::mt19937 rng(def.seed);
  Eigen::VectorXd q = start;
  std::string last = "no IK solution reaches the goal pose";
  for (int k = 0; k < def.ik_goals; ++k) {
    if (k > 0)
      for (Eigen::Index i = 0; i < q.size(); ++i)
        q[i] = std::uniform_real_distribution<double>(std::isfinite(ik.lower()[i]) ? ik.lower()[i] : -M_PI,
                                                      std::isfinite(ik.upper()[i]) ? ik.upper()[i] : M_PI)(rng);
    const robot::IkResult r = ik.solve(X_RT, q);
    if (!r.converged) continue;
    for (int ji : model.movableJoints()) {  // the planner's box holds continuous joints within [-pi, pi]
      const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
      if (j.type == robot::JointType::Continuous && !j.mimics()) q[j.q_index] = std::remainder(q[j.q_index], 2 * M_PI);
    }
    if (checker.inCollision(q)) {
      last = "every IK solution found for the goal pose collides";
      continue;
    }
    return planMotion(model, checker, start, q, def);
  }
  PlanResult none;
  none.message = last + " (" + std::to_string(def.ik_goals) + " seeds tried)";
  return none;
}

}  // namespace plan
