// The joints' spring-damper drives (SAPIEN's drive properties) and the joint forces a user sets (set_qf): each
// step, torques added to the btMultiBody before Bullet integrates it, with no motor constraint.
#include <algorithm>
#include <cmath>
#include <string>

#include "sim/world_bullet.h"

namespace sim {

void World::setDriveProperty(int qi, const DriveProperty& drive) {
  const robot::Joint& j = checkedJoint(qi);
  const auto refuse = [&](const std::string& what, double v) {
    throw SimError("joint '" + j.name + "': drive " + what + ", got " + robot::formatNumber(v));
  };
  if (!(drive.stiffness >= 0.0) || !std::isfinite(drive.stiffness)) refuse("stiffness must be >= 0", drive.stiffness);
  if (!(drive.damping >= 0.0) || !std::isfinite(drive.damping)) refuse("damping must be >= 0", drive.damping);
  if (!(drive.force_limit > 0.0)) refuse("force limit must be > 0", drive.force_limit);
  if (!pd_) {
    pd_ = std::make_unique<robot::DynamicsData>(model_);
    pd_->gravity_W = config_.gravity;
    pd_->X_WR = config_.X_WR;
    pd_q_ = Eigen::VectorXd::Zero(model_.dof());
    pd_qd_ = Eigen::VectorXd::Zero(model_.dof());
  }
  if (motor_mode_[qi] != MotorMode::Pd) pd_velocity_[qi] = 0.0;
  drives_[static_cast<std::size_t>(qi)] = drive;
  motor_mode_[qi] = MotorMode::Pd;
  if (bt_->motors[qi]) bt_->motors[qi]->setMaxAppliedImpulse(0.0);
  any_drive_ = true;
}

void World::setJointForces(const Eigen::Ref<const Eigen::VectorXd>& qf) {
  if (qf.size() != model_.dof())
    throw robot::ModelError("expected " + std::to_string(model_.dof()) + " joint forces, got " +
                            std::to_string(qf.size()));
  if (!qf.allFinite()) throw robot::ModelError("joint forces must be finite numbers");
  qf_ = qf;
  any_qf_ = !qf_.isZero(0.0);
}

void World::applyJointDrives() {
  btMultiBody& mb = *bt_->body;
  if (any_qf_)
    for (int qi = 0; qi < model_.dof(); ++qi) mb.addJointTorque(plan_.body_of_q[qi] - 1, qf_[qi]);
  if (!any_drive_) return;
  readJointState(pd_q_, pd_qd_);
  if (!config_.fixed_base) pd_->X_WR = basePose();
  // each joint's own inertia, for the implicit step of its spring and damper
  const Eigen::MatrixXd& M = robot::massMatrix(model_, *pd_, pd_q_);
  bool gravity = false;
  for (const DriveProperty& d : drives_) gravity = gravity || d.gravity_compensation;
  const Eigen::VectorXd* g = gravity ? &robot::gravityTorques(model_, *pd_, pd_q_) : nullptr;
  const double h = config_.timestep;
  for (int qi = 0; qi < model_.dof(); ++qi) {
    if (motor_mode_[qi] != MotorMode::Pd) continue;
    const DriveProperty& d = drives_[static_cast<std::size_t>(qi)];
    // implicit Euler of I qdd = K (q* - q) + D (v* - v): the torque that gives the velocity at the step's end
    // from the position and velocity there, I (v' - v) / h = K (q* - q - h v') + D (v* - v')
    const double I = M(qi, qi);
    double t = d.stiffness * (targets_[qi] - pd_q_[qi] - h * pd_qd_[qi]) + d.damping * (pd_velocity_[qi] - pd_qd_[qi]);
    if (I > 0.0) t /= 1.0 + (d.stiffness * h * h + d.damping * h) / I;
    if (g) t += d.gravity_compensation ? (*g)[qi] : 0.0;
    t = std::clamp(t, -d.force_limit, d.force_limit);
    if (!std::isfinite(t)) t = 0.0;
    mb.addJointTorque(plan_.body_of_q[qi] - 1, t);
    pd_applied_[qi] = t;
  }
}

}  // namespace sim
