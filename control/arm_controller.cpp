#include "control/arm_controller.h"

#include <cmath>
#include <stdexcept>

namespace control {
namespace {

const std::vector<std::string> kNames = {"pd_joint_pos", "pd_joint_delta_pos", "pd_ee_delta_pose"};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

const std::vector<std::string>& controlModeNames() { return kNames; }

ControlMode controlModeNamed(const std::string& name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<ControlMode>(i);
  throw std::invalid_argument("control mode '" + name + "': expected one of pd_joint_pos, pd_joint_delta_pos, "
                              "pd_ee_delta_pose");
}

const std::string& controlModeName(ControlMode mode) { return kNames[static_cast<std::size_t>(mode)]; }

ArmController::ArmController(sim::World& world, const ControllerDef& def) : world_(world), def_(def) {
  const robot::Model& model = world.model();
  const int n = model.dof();
  const double h = world.config().timestep;
  require(def.control_rate > 0 && std::isfinite(def.control_rate), "control_rate: must be > 0 Hz");
  steps_per_action_ = static_cast<int>(std::lround(1.0 / (def.control_rate * h)));
  require(steps_per_action_ >= 1 && std::abs(steps_per_action_ * def.control_rate * h - 1.0) < 1e-9,
          "control_rate: " + std::to_string(def.control_rate) + " Hz does not divide the simulation's " +
              std::to_string(1.0 / h) + " Hz into whole steps");
  require(def.finger >= -1 && def.finger < n, "finger: expected -1 or a q index 0 to " + std::to_string(n - 1));
  require(def.mode != ControlMode::PdEeDeltaPose ||
              (def.tool_link >= 0 && def.tool_link < static_cast<int>(model.links().size())),
          "tool_link: pd_ee_delta_pose needs the end effector's link index");
  require(def.joint_delta > 0 && std::isfinite(def.joint_delta), "joint_delta: must be > 0 rad or m");
  require(def.position_delta > 0 && std::isfinite(def.position_delta), "position_delta: must be > 0 m");
  require(def.rotation_delta > 0 && std::isfinite(def.rotation_delta), "rotation_delta: must be > 0 rad");
  require(def.gripper_low < def.gripper_high, "gripper_low: must be below gripper_high");

  q_low_.resize(n), q_high_.resize(n);
  for (int qi = 0; qi < n; ++qi) {
    const auto ji = static_cast<std::size_t>(model.movableJoints()[static_cast<std::size_t>(qi)]);
    const robot::Joint& j = model.joints()[ji];
    q_low_[qi] = j.limited() ? j.lower : -INFINITY;
    q_high_[qi] = j.limited() ? j.upper : INFINITY;
    if (qi != def.finger) arm_.push_back(qi);
  }
  const int arm = static_cast<int>(arm_.size()), grip = def.finger >= 0 ? 1 : 0;
  const int size = (def.mode == ControlMode::PdEeDeltaPose ? 6 : arm) + grip;
  low_ = Eigen::VectorXd::Constant(size, -1.0);
  high_ = Eigen::VectorXd::Constant(size, 1.0);
  if (def.mode == ControlMode::PdJointPos) {
    for (int k = 0; k < arm; ++k) {
      // continuous joints take one turn either way
      low_[k] = std::isfinite(q_low_[arm_[k]]) ? q_low_[arm_[k]] : -M_PI;
      high_[k] = std::isfinite(q_high_[arm_[k]]) ? q_high_[arm_[k]] : M_PI;
    }
    if (grip) low_[size - 1] = def.gripper_low, high_[size - 1] = def.gripper_high;
  }
  if (def.mode == ControlMode::PdEeDeltaPose) {
    robot::IkOptions ik;
    ik.restarts = 0;  // a small step from where the arm is: the seed's own descent
    ik.max_iterations = 20;
    ik_ = std::make_unique<robot::InverseKinematics>(model, def.tool_link, ik);
  }
  for (int qi : arm_) world.setDriveProperty(qi, def.arm_drive);
  if (def.finger >= 0) world.setDriveProperty(def.finger, def.gripper_drive);
  target_ = world.jointPositions();
  for (int qi = 0; qi < n; ++qi) target_[qi] = std::clamp(target_[qi], q_low_[qi], q_high_[qi]);
  world.setMotorTargets(target_);
  clipped_.resize(size);
  q_.resize(n);
  ik_q_.resize(n);
}

void ArmController::setArmTargets(const Eigen::VectorXd& a) {
  const int arm = static_cast<int>(arm_.size());
  switch (def_.mode) {
    case ControlMode::PdJointPos:
      for (int k = 0; k < arm; ++k) target_[arm_[k]] = a[k];
      break;
    case ControlMode::PdJointDeltaPos:
      for (int k = 0; k < arm; ++k) target_[arm_[k]] = q_[arm_[k]] + def_.joint_delta * a[k];
      break;
    case ControlMode::PdEeDeltaPose: {
      // the end effector's pose in the root frame R, moved by the action in R's axes about its own origin
      const robot::Pose X_RE = world_.basePose().inverse() *
                               world_.readLinkPoses()[static_cast<std::size_t>(def_.tool_link)];
      const Eigen::Vector3d dr = def_.rotation_delta * a.segment<3>(3);
      const double angle = dr.norm();
      const Eigen::Matrix3d R_delta =
          angle > 0 ? Eigen::AngleAxisd(angle, dr / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
      robot::Pose X_RT = X_RE;
      X_RT.p += def_.position_delta * a.head<3>();
      X_RT.R = R_delta * X_RE.R;
      ik_q_ = q_;
      ik_->solve(X_RT, ik_q_);  // the seed's descent: converged, or the nearest it came
      for (int qi : arm_) target_[qi] = ik_q_[qi];
      break;
    }
  }
}

sim::StepStatus ArmController::step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  if (action.size() != actionSize())
    throw std::invalid_argument("action: expected " + std::to_string(actionSize()) + " values, got " +
                                std::to_string(action.size()));
  if (!action.allFinite()) throw std::invalid_argument("action: every value must be finite");
  clipped_ = action.cwiseMax(low_).cwiseMin(high_);
  q_ = world_.jointPositions();
  setArmTargets(clipped_);
  if (def_.finger >= 0) {
    const double a = clipped_[actionSize() - 1];
    target_[def_.finger] = def_.mode == ControlMode::PdJointPos
                               ? a
                               : def_.gripper_low + 0.5 * (a + 1.0) * (def_.gripper_high - def_.gripper_low);
  }
  // past a limit the drive presses towards it: the target stays at the limit
  target_ = target_.cwiseMax(q_low_).cwiseMin(q_high_);
  world_.setMotorTargets(target_);
  for (int k = 0; k < steps_per_action_; ++k) {
    const sim::StepStatus s = world_.step();
    if (s != sim::StepStatus::Ok) return s;
  }
  return sim::StepStatus::Ok;
}

}  // namespace control
