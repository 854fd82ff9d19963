#include "scenes/drive_expectation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "robot/dynamics/dynamics.h"

namespace scenes {
namespace {

// the time for joint j to travel `distance` and stop (driveTime's rule for one joint)
double travelTime(const robot::Joint& j, double distance, double inertia, double gravity, double default_effort,
                  double speed_cap) {
  const double v = j.velocity > 0 ? std::min(j.velocity, speed_cap) : speed_cap;
  const double spare = 0.5 * (j.effort > 0 ? j.effort : default_effort) - std::abs(gravity);
  const double a = spare > 0 && inertia > 0 ? spare / inertia : std::numeric_limits<double>::infinity();
  if (std::isinf(a)) return std::isinf(v) ? 0.0 : distance / v;
  if (std::isinf(v) || distance < v * v / a) return 2.0 * std::sqrt(distance / a);  // never at full speed
  return distance / v + v / a;
}

}  // namespace

double driveTime(const robot::Model& model, const Eigen::VectorXd& start, const Eigen::VectorXd& target,
                 const sim::WorldConfig& config) {
  robot::DynamicsData data(model);
  data.gravity_W = config.gravity;
  data.X_WR = config.X_WR;
  const Eigen::MatrixXd& M = robot::massMatrix(model, data, target);
  const Eigen::VectorXd& g = robot::gravityTorques(model, data, target);
  const double speed_cap = sim::jointSpeedCap(model);
  double travel = 0;
  for (int qi = 0; qi < model.dof(); ++qi) {
    const double from = start.size() == model.dof() ? start[qi] : 0.0;
    travel = std::max(travel, travelTime(model.joints()[model.movableJoints()[qi]], std::abs(target[qi] - from),
                                         M(qi, qi), g[qi], config.default_effort, speed_cap));
  }
  return travel + kDriveSettleTime;
}

int defaultDriveSteps(double drive_time, double timestep) {
  // at least the default duration's steps (rounded, as a scene's `duration` is), else enough to cover drive_time
  const long shortest = std::max(1L, std::lround(CaseDef::kDefaultDuration / timestep));
  const long needed = static_cast<long>(std::ceil(std::min(drive_time, kMaxDefaultDriveTime) / timestep));
  return static_cast<int>(std::max(shortest, needed));
}

JointVerdict judgeJoint(const robot::Model& model, const sim::World& world, int qi, double start, double target,
                        double final, double speed, double tolerance, double duration, double drive_time) {
  JointVerdict v{target, final, std::abs(final - target), speed, false, ""};
  v.settled = v.error <= tolerance && speed <= tolerance;
  if (v.settled) return v;
  const robot::Joint& j = model.joints()[model.movableJoints()[qi]];
  const char* unit = j.type == robot::JointType::Prismatic ? "m" : "rad";
  char why[200];
  const double travel = std::abs(target - start);
  if (j.velocity > 0 && travel / j.velocity > duration)
    std::snprintf(why, sizeof why, "velocity limit: %g %s at %g a second needs %.3g s, more than the %.3g s run",
                  travel, unit, j.velocity, travel / j.velocity, duration);
  else if (drive_time > duration)
    std::snprintf(why, sizeof why, "the %.3g s run is shorter than the about %.3g s the joints need (give more steps)",
                  duration, drive_time);
  else if (world.motorLoad(qi) >= 0.999)
    std::snprintf(why, sizeof why, "effort limit: the motor gives all of its %g %s and cannot hold the target",
                  j.effort > 0 ? j.effort : world.config().default_effort,
                  j.type == robot::JointType::Prismatic ? "N" : "N m");
  else if (speed <= tolerance)
    std::snprintf(why, sizeof why, "solver not converged: a steady error of %.3g (try more solver iterations)",
                  v.error);
  else
    std::snprintf(why, sizeof why, "still moving at %.3g a second", speed);
  v.why = why;
  return v;
}

}  // namespace scenes
