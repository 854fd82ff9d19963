// Timing a joint-space path within per-joint velocity and acceleration limits: a C1 cubic through the waypoints,
// its times stretched until every sampled velocity and acceleration is within the limits.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace plan {

/// A path in time: q(t) sampled every dt (and at its end), times from 0, strictly increasing.
struct TimedPath {
  std::vector<double> times;         ///< s
  std::vector<Eigen::VectorXd> q;    ///< rad or m, one per time
  double duration = 0;               ///< s
  double peak_velocity_ratio = 0;    ///< the largest |qdot_i| / velocity_i over the samples (<= 1)
  double peak_acceleration_ratio = 0;  ///< the largest |qddot_i| / acceleration_i over the samples (<= 1)
};

/// Times `waypoints` (at least one) as a cubic Hermite curve, at rest at both ends, with interior velocities of
/// the neighbouring chords (Catmull-Rom); segment times start from each segment's fastest straight move and are
/// stretched by one factor until the velocities (rad/s or m/s) and accelerations (rad/s^2 or m/s^2), sampled
/// 16 times a segment, are within `velocity` and `acceleration` (per joint, > 0). `linear` instead joins the
/// waypoints by straight segments, each a trapezoidal move from rest to rest, exactly along the chords.
/// Sampled every `dt` s.
TimedPath timePath(const std::vector<Eigen::VectorXd>& waypoints, const Eigen::VectorXd& velocity,
                   const Eigen::VectorXd& acceleration, double dt, bool linear = false);

}  // namespace plan
