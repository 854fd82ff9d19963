// The joints' spring-damper drives (SAPIEN's drive properties) and the joint forces a user sets (set_qf): each
// step, torques added to the btMultiBody before Bullet integrates it, with no motor constraint.
#include <algorithm>
#include <cmath>
#include <string>

#include "robot/dynamics/joint_inertia.h"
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
    pd_ = std::make_unique<robot::DynamicsData>(model_, false);
    pd_inertia_ = Eigen::VectorXd::Zero(model_.dof());
    pd_->gravity_W = config_.gravity;
    pd_->X_WR = config_.X_WR;
    pd_q_ = Eigen::VectorXd::Zero(model_.dof());
    pd_qd_ = Eigen::VectorXd::Zero(model_.dof());
    const int n = model_.dof();
    pd_joints_.reserve(static_cast<std::size_t>(n));
    pd_A_.resize(n, n);
    pd_b_.resize(n);
    pd_dv_.resize(n);
    pd_llt_ = Eigen::LLT<Eigen::MatrixXd>(n);
  }
  if (motor_mode_[qi] != MotorMode::Pd) pd_velocity_[qi] = 0.0;
  drives_[static_cast<std::size_t>(qi)] = drive;
  motor_mode_[qi] = MotorMode::Pd;
  if (bt_->motors[qi]) bt_->motors[qi]->setMaxAppliedImpulse(0.0);
  setMimicCouplings(qi, false);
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

void World::setMimicCouplings(int qi, bool on) {
  for (std::size_t k = 0; k < plan_.mimic_bodies.size(); ++k)
    if (model_.joints()[static_cast<std::size_t>(plan_.bodies[plan_.mimic_bodies[k]].joint)].q_index == qi)
      bt_->couplings[k]->setMaxAppliedImpulse(on ? SIMD_INFINITY : 0.0);
}

namespace {

// implicit Euler of I qdd = K (q* - q) + D (v* - v): the torque that gives the velocity at the step's end from the
// position and velocity there, I (v' - v) / h = K (q* - q - h v') + D (v* - v'), within the force limit
double driveTorque(const DriveProperty& d, double I, double h, double q, double v, double q_target, double v_target) {
  double t = d.stiffness * (q_target - q - h * v) + d.damping * (v_target - v);
  if (I > 0.0) t /= 1.0 + (d.stiffness * h * h + d.damping * h) / I;
  return t;
}

}  // namespace

void World::applyJointDrives() {
  btMultiBody& mb = *bt_->body;
  if (any_qf_)
    for (int qi = 0; qi < model_.dof(); ++qi) mb.addJointTorque(plan_.body_of_q[qi] - 1, qf_[qi]);
  if (!any_drive_) return;
  readJointState(pd_q_, pd_qd_);
  if (!config_.fixed_base) pd_->X_WR = basePose();
  const double h = config_.timestep;
  pd_joints_.clear();
  for (int qi = 0; qi < model_.dof(); ++qi)
    if (motor_mode_[qi] == MotorMode::Pd) pd_joints_.push_back(qi);
  const int n = static_cast<int>(pd_joints_.size());
  const bool together = n >= 2 && config_.fixed_base;
  // the inertia each joint moves in Bullet by itself, for the implicit step of its spring and damper: with more
  // inertia assumed than the joint has, a stiff drive overshoots and diverges. Without mimic joints it is the
  // mass matrix's diagonal, which a step of the joints together has already.
  const bool mimics = !plan_.mimic_bodies.empty();
  if (!together || mimics) robot::eachJointInertia(model_, *pd_, pd_q_, pd_inertia_);
  bool gravity = false;
  for (const DriveProperty& d : drives_) gravity = gravity || d.gravity_compensation;
  if (gravity) robot::gravityTorques(model_, *pd_, pd_q_);  // fills each joint's own share, tau_joint
  // Several driven joints of a fixed base move each other: each alone, a stiff or damped joint whose motion the
  // others take up (two parallel axes turning against each other) sees far less inertia than its own and its
  // implicit step goes unstable. Together: (M_dd / h + h K + D) dv = b, b = K (q* - q - h v) + D (v* - v), and
  // each joint gets b - (h K + D) dv, the torque of the velocity at the step's end. M_dd's diagonal is each
  // joint's own inertia, as alone (a single driven joint gets exactly driveTorque).
  if (together) {
    const Eigen::MatrixXd& M = robot::massMatrix(model_, *pd_, pd_q_);
    for (int a = 0; a < n; ++a) {
      const int qa = pd_joints_[static_cast<std::size_t>(a)];
      const DriveProperty& d = drives_[static_cast<std::size_t>(qa)];
      pd_b_[a] = d.stiffness * (targets_[qa] - pd_q_[qa] - h * pd_qd_[qa]) + d.damping * (pd_velocity_[qa] - pd_qd_[qa]);
      for (int c = 0; c < n; ++c) pd_A_(a, c) = M(qa, pd_joints_[static_cast<std::size_t>(c)]) / h;
      const double I = mimics ? pd_inertia_[model_.movableJoints()[qa]] : M(qa, qa);
      pd_A_(a, a) = I / h + h * d.stiffness + d.damping;
    }
    pd_llt_.compute(pd_A_.topLeftCorner(n, n));
    pd_dv_.head(n) = pd_b_.head(n);
    pd_llt_.solveInPlace(pd_dv_.head(n));
  }
  for (int a = 0; a < n; ++a) {
    const int qi = pd_joints_[static_cast<std::size_t>(a)];
    const DriveProperty& d = drives_[static_cast<std::size_t>(qi)];
    const int ji = model_.movableJoints()[qi];
    double t = together && pd_llt_.info() == Eigen::Success
                   ? pd_b_[a] - (h * d.stiffness + d.damping) * pd_dv_[a]
                   : driveTorque(d, pd_inertia_[ji], h, pd_q_[qi], pd_qd_[qi], targets_[qi], pd_velocity_[qi]);
    // each joint's own gravity torque (g(q) adds a mimic joint's share to its leader's; it gets its own below)
    if (gravity && d.gravity_compensation) t += pd_->tau_joint[ji];
    t = std::clamp(t, -d.force_limit, d.force_limit);
    if (!std::isfinite(t)) t = 0.0;
    mb.addJointTorque(plan_.body_of_q[qi] - 1, t);
    pd_applied_[qi] = t;
  }
  // a mimic joint of a driven leader has the leader's drive, aimed at multiplier x the leader's target + offset
  // (its coupling is off: two fingers each press with the drive's force, as one gripper motor makes them)
  for (int body : plan_.mimic_bodies) {
    const int ji = plan_.bodies[static_cast<std::size_t>(body)].joint;
    const robot::Joint& j = model_.joints()[static_cast<std::size_t>(ji)];
    if (motor_mode_[j.q_index] != MotorMode::Pd) continue;
    const DriveProperty& d = drives_[static_cast<std::size_t>(j.q_index)];
    const double q = mb.getJointPos(body - 1), v = mb.getJointVel(body - 1);
    double t = driveTorque(d, pd_inertia_[ji], h, q, v, j.q_scale * targets_[j.q_index] + j.q_offset,
                           j.q_scale * pd_velocity_[j.q_index]);
    if (gravity && d.gravity_compensation) t += pd_->tau_joint[ji];
    t = std::clamp(t, -d.force_limit, d.force_limit);
    mb.addJointTorque(body - 1, std::isfinite(t) ? t : 0.0);
  }
}

}  // namespace sim
