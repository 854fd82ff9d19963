// Motion planning in joint space with OMPL: from a start configuration to a goal configuration, or to a goal pose
// of a link through the inverse kinematics, among a collision checker's bodies; the path shortened, smoothed,
// checked along every segment and timed within the joints' velocity and acceleration limits.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plan/time_parameterization.h"
#include "robot/kinematics/inverse_kinematics.h"
#include "robot/model/model.h"
#include "sim/collision_checker.h"

namespace plan {

/// The planners a PlanDef may name (OMPL's geometric planners).
const std::vector<std::string>& plannerNames();

/// How to plan. Plain data with defaults; checked once by planMotion.
struct PlanDef {
  std::string planner = "RRTConnect";  ///< one of plannerNames()
  double time_limit = 1.0;             ///< s of planning before giving up
  /// rad or m: states along a segment are checked at most this far apart (the Euclidean norm of the joint step)
  double resolution = 0.01;
  unsigned seed = 0;                   ///< of the sampling: the same inputs give the same path
  bool simplify = true;                ///< shorten (shortcuts between the farthest visible states) and smooth
  double velocity_scale = 1.0;         ///< of the URDF velocity limits, in (0, 1]
  /// rad/s^2 or m/s^2 per joint (URDF has none): this many times its velocity limit per second
  double acceleration_per_velocity = 2.0;
  double dt = 0.02;                    ///< s between the timed samples
  robot::IkOptions ik;                 ///< for a goal pose
  int ik_goals = 20;                   ///< IK solutions tried for a collision-free goal pose (different seeds)
};

/// What planning did and found.
struct PlanResult {
  bool solved = false;
  std::string message;                  ///< why not, or what was done, one sentence
  Eigen::VectorXd goal;                 ///< the goal configuration (a goal pose's IK solution)
  std::vector<Eigen::VectorXd> path;    ///< the collision-free path's waypoints, start to goal
  TimedPath timed;                      ///< the path timed within the limits
  int planner_states = 0;               ///< waypoints of the planner's own path
  double planning_time = 0;             ///< s the planner ran
  double path_length = 0;               ///< rad or m: the sum of the waypoints' Euclidean steps
  long checked_states = 0;              ///< configurations checked for collisions in all
  bool smooth = true;                   ///< timed as a cubic (false: straight segments, where the cubic collided)
};

/// Plans from `start` to `goal` (dof values each, within the limits) for `model` among `checker`'s bodies.
/// @throws robot::ModelError for a model with floating or planar joints or q of the wrong size; std::invalid_argument
/// for a PlanDef out of range (naming the field).
PlanResult planMotion(const robot::Model& model, sim::CollisionChecker& checker, const Eigen::VectorXd& start,
                      const Eigen::VectorXd& goal, const PlanDef& def = {});

/// Plans from `start` to a configuration that puts `link` at X_RT (root frame): the first of def.ik_goals IK
/// solutions (the start's seed, then random in-limit seeds) that is collision-free.
PlanResult planToPose(const robot::Model& model, sim::CollisionChecker& checker, const Eigen::VectorXd& start,
                      int link, const robot::Pose& X_RT, const PlanDef& def = {});

}  // namespace plan
