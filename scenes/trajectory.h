// Joint trajectories through timed waypoints, sampled without allocating, for the motors to track.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scenes/scene_def.h"

namespace scenes {

/// Samples the trajectory through `waypoints` (times strictly increasing, at least one) at time t (s), writing
/// the joint values q (rad or m) and their rates qdot (rad/s or m/s). Linear: straight segments. Cubic: Hermite
/// segments with Catmull-Rom tangents inside and zero velocity at the first and last waypoint, so q and qdot are
/// continuous. Before the first waypoint and after the last, the trajectory holds still. Allocates nothing; q
/// and qdot must already have the waypoints' size.
void sampleTrajectory(const std::vector<Waypoint>& waypoints, Interpolation interpolation, double t,
                      Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot);
/// sampleTrajectory, and if `qddot` is given the acceleration too (rad/s^2 or m/s^2: zero on linear segments and
/// outside the waypoints; a cubic segment's second derivative, which jumps at waypoints).
void sampleTrajectory(const std::vector<Waypoint>& waypoints, Interpolation interpolation, double t,
                      Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot,
                      Eigen::Ref<Eigen::VectorXd>* qddot);

}  // namespace scenes
