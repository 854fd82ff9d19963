// What a drive case may expect of the motors: how long its joints take to reach a target (the default length of a
// drive), and, for a joint that did not arrive, why.
#pragma once

#include <Eigen/Core>
#include <string>

#include "robot/model/model.h"
#include "scenes/scene_def.h"
#include "sim/world.h"

namespace scenes {

/// The time beyond the slowest joint's travel that a default drive adds for settling, s.
inline constexpr double kDriveSettleTime = 1.0;
/// The longest drive a default case length simulates, s.
inline constexpr double kMaxDefaultDriveTime = 60.0;

/// The time, s, the motors of `config` take to carry every joint of `model` from `start` to `target` and stop:
/// each joint at its velocity limit (Bullet's speed cap for an unlimited one), accelerating and braking with the
/// half of its effort the motors spend on motion (sim::World keeps the rest for gravity and braking), less what
/// holding the target against gravity takes, over the joint's own inertia at the target (M_ii); plus
/// kDriveSettleTime.
double driveTime(const robot::Model& model, const Eigen::VectorXd& start, const Eigen::VectorXd& target,
                 const sim::WorldConfig& config);

/// The default number of steps of `timestep` s for a drive that needs `drive_time` s: enough to cover it, but at
/// least CaseDef::kDefaultDuration's and at most kMaxDefaultDriveTime's.
int defaultDriveSteps(double drive_time, double timestep);

/// One joint at the end of a drive.
struct JointVerdict {
  double target = 0;  ///< rad or m
  double final = 0;   ///< rad or m: where the simulation left it
  double error = 0;   ///< |final - target|
  double speed = 0;   ///< |qdot| at the end, rad/s or m/s
  bool settled = false;  ///< error and speed within the tolerance
  std::string why;       ///< when not settled: the likeliest reason, one sentence
};

/// Judges joint qi of a drive from `start` to `target` that ran `duration` s of the `drive_time` s its joints
/// need (driveTime), ending at `final` with speed `speed`, against `tolerance` (rad or m); `world` tells whether
/// its motor was at its limit.
JointVerdict judgeJoint(const robot::Model& model, const sim::World& world, int qi, double start, double target,
                        double final, double speed, double tolerance, double duration, double drive_time);

}  // namespace scenes
