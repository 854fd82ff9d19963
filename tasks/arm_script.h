// What the scripted solutions share: the world an episode runs in, the top-down grasp pose of a two-finger
// gripper, and cosine-eased joint-space moves of the arm with the fingers aimed at a width, the task's success
// condition judged after every step.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>

#include "plan/time_parameterization.h"
#include "robot/kinematics/inverse_kinematics.h"
#include "sim/world.h"
#include "tasks/episode_log.h"
#include "tasks/task_params.h"
#include "tasks/task_registry.h"

namespace tasks {

/// m per finger: the panda's gripper fully open.
constexpr double kFingerOpen = 0.04;

/// The tool pose (world frame) that points the fingers straight down at p_W, closing along the horizontal
/// direction at `yaw` (rad, about world z) from world y.
robot::Pose topDownGrasp(const Eigen::Vector3d& p_W, double yaw);

/// `params` followed by what every episode's world reads: grip_force (N per finger), timestep (s, 1/240) and
/// solver_iterations (50).
std::vector<TaskParam> withEpisodeParams(std::vector<TaskParam> params);

/// The world of an episode: the robot at its home with the fingers open and their spring-damper drive at the
/// task's grip_force, the ground, and the task's timestep and solver_iterations.
std::unique_ptr<sim::World> episodeWorld(const TaskRobot& robot, const TaskParams& params);

/// A free box of half-extents `half` (m) and `mass` (kg) at X_WB, with Coulomb friction `friction`, drawn red.
world::BodyDef boxBody(const std::string& name, const Eigen::Vector3d& half, double mass, double friction,
                       const robot::Pose& X_WB);

/// The ground as an obstacle for planning: a static slab 4 m square whose top face is 1 cm below z = 0, so that
/// the robot's base, standing on the ground, does not collide with it.
world::BodyDef groundSlab();

/// Drives the arm of an episode's world. Moves start from the last target; the success condition `judge` (called
/// after every step) keeps its own state. A move after a divergence does nothing.
class ArmScript {
 public:
  /// `world` is an episodeWorld of `robot`; both must outlive the script. With a `log`, the start and every
  /// step are offered to it, and the script's end (its destruction) ends it.
  ArmScript(const TaskRobot& robot, sim::World& world, std::function<void()> judge, EpisodeLog* log = nullptr);
  /// Ends the log (if any) with the world's last state.
  ~ArmScript();
  ArmScript(const ArmScript&) = delete;
  ArmScript& operator=(const ArmScript&) = delete;

  /// Solves the IK for the tool at X_WT from `seed` (dof values); false when it does not converge.
  bool reach(const robot::Pose& X_WT, const Eigen::VectorXd& seed, Eigen::VectorXd& q);
  /// Moves the arm to `to` over `seconds` (cosine-eased in joint space), the fingers aimed at `width` (m each).
  void move(const Eigen::VectorXd& to, double seconds, double width);
  /// Follows `path` (a planned path in time, from the last target), its samples joined by straight lines, the
  /// fingers aimed at `width`; the last sample becomes the target.
  void follow(const plan::TimedPath& path, double width);
  /// The approach every scripted grasp makes: to `above` in 1.2 s and down to `down` in 0.8 s with the fingers
  /// open, then 0.5 s closing them. Returns the finger width closed, m (under the object's half-width less a few
  /// mm: nothing between the fingers).
  double grasp(const Eigen::VectorXd& above, const Eigen::VectorXd& down);
  /// Holds the last target for `seconds`, the fingers aimed at `width`.
  void hold(double seconds, double width) { move(target_, seconds, width); }

  /// The last target of the arm (dof values).
  const Eigen::VectorXd& target() const { return target_; }
  /// True once a step went non-finite.
  bool diverged() const { return diverged_; }
  /// The finger joint's position now, m.
  double fingerWidth() const { return world_.jointPositions()[robot_.finger]; }
  /// The tool link's pose now, world frame.
  robot::Pose toolPose();

 private:
  void stepTo(const Eigen::VectorXd& q);  // one step aimed at q (dof values), judged and offered to the log
  const TaskRobot& robot_;
  sim::World& world_;
  std::function<void()> judge_;
  robot::InverseKinematics ik_;
  Eigen::VectorXd target_, step_target_;  // the last move's target; the last step's motor targets
  bool diverged_ = false;
  EpisodeLog* log_;
  long steps_ = 0;
};

/// The failure of an episode whose simulation diverged, naming what went non-finite.
std::string divergedFailure(const sim::World& world);

}  // namespace tasks
