// ManiSkill's controllers of an arm with a two-finger gripper, at a control rate below the simulation's: an
// action every 1 / control_rate s sets the joints' spring-damper drive targets, and the world steps until the
// next. pd_joint_pos takes joint targets, pd_joint_delta_pos steps from the joints' positions, pd_ee_delta_pose
// moves the end effector through the inverse kinematics; the gripper's last action value is a finger width.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/kinematics/inverse_kinematics.h"
#include "sim/world.h"

namespace control {

/// How an action is read.
enum class ControlMode {
  PdJointPos,       ///< arm joint targets (rad or m, within the limits), then the gripper's width (m)
  /// arm joint steps in [-1, 1] x joint_delta from the joints' positions, then the gripper in [-1, 1]
  PdJointDeltaPos,
  PdEeDeltaPose,    ///< end-effector translation and rotation vector in [-1, 1] x position_delta and
                    ///< x rotation_delta (root frame axes, about the end effector's origin), then the gripper
};

/// The control modes' names, as ManiSkill spells them: "pd_joint_pos", "pd_joint_delta_pos", "pd_ee_delta_pose".
const std::vector<std::string>& controlModeNames();
/// The mode of `name`. @throws std::invalid_argument "control mode 'X': expected one of ...".
ControlMode controlModeNamed(const std::string& name);
/// The name of `mode`.
const std::string& controlModeName(ControlMode mode);

/// An arm's controller: plain data with ManiSkill's panda defaults, checked once by ArmController.
struct ControllerDef {
  ControlMode mode = ControlMode::PdJointDeltaPos;  ///< how actions are read
  double control_rate = 20.0;  ///< Hz: actions a second; the world's timestep times it must divide 1 evenly
  int tool_link = -1;          ///< the end effector (Model::links() index), for pd_ee_delta_pose
  int finger = -1;             ///< the q index of the gripper's finger joint (its mimic joints follow); -1: none
  /// the arm joints' drive (N m/rad, N m s/rad, N m), their own gravity torque compensated
  world::DriveProperty arm_drive{1e3, 1e2, 100.0, true};
  world::DriveProperty gripper_drive{1e3, 1e2, 100.0, false};  ///< the finger's (N/m, N s/m, N)
  double joint_delta = 0.1;     ///< rad or m: pd_joint_delta_pos's largest step per action
  double position_delta = 0.1;  ///< m: pd_ee_delta_pose's largest translation per action
  double rotation_delta = 0.1;  ///< rad: pd_ee_delta_pose's largest rotation per action
  /// m per finger: the width of gripper action -1; a target past the finger's limit is clamped to it (the
  /// panda's 0), where the drive presses the fingers onto what they hold with up to its force limit
  double gripper_low = -0.01;
  double gripper_high = 0.04;   ///< m per finger: of action +1 (open)
};

/// Drives the arm of a world by actions. The world must outlive the controller; one controller per world.
class ArmController {
 public:
  /// Gives the arm joints (every movable joint but the finger and mimic joints) and the finger their drives,
  /// aimed at where they are. @throws std::invalid_argument naming the field of `def` out of range (a control
  /// rate that does not divide the simulation's, a tool link or finger out of range); robot::ModelError for a
  /// model the IK cannot take with pd_ee_delta_pose.
  ArmController(sim::World& world, const ControllerDef& def);

  /// Values an action has: arm joints (or 6 for pd_ee_delta_pose), plus 1 with a gripper.
  int actionSize() const { return static_cast<int>(low_.size()); }
  /// The smallest value of each action entry.
  const Eigen::VectorXd& actionLow() const { return low_; }
  /// The largest value of each action entry.
  const Eigen::VectorXd& actionHigh() const { return high_; }
  /// Simulation steps per action.
  int stepsPerAction() const { return steps_per_action_; }
  /// The q indices of the arm joints, in action order.
  const std::vector<int>& armJoints() const { return arm_; }
  /// The drive targets the last action set (dof values).
  const Eigen::VectorXd& targets() const { return target_; }

  /// Sets the targets of `action` (clipped into [low, high]) and steps the world stepsPerAction() times, stopping
  /// at a step that is not Ok. pd_ee_delta_pose aims the arm at the IK's answer from the joints' positions:
  /// converged, or the nearest its descent came.
  /// @throws std::invalid_argument "action: expected N values, got M" or for a value that is not finite.
  sim::StepStatus step(const Eigen::Ref<const Eigen::VectorXd>& action);

 private:
  void setArmTargets(const Eigen::VectorXd& action);
  sim::World& world_;
  ControllerDef def_;
  int steps_per_action_ = 1;
  std::vector<int> arm_;
  Eigen::VectorXd low_, high_, target_, clipped_, q_, ik_q_;
  Eigen::VectorXd q_low_, q_high_;  // the joints' limits (dof values; +-inf where there are none)
  std::unique_ptr<robot::InverseKinematics> ik_;
};

}  // namespace control
