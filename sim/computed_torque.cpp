// The computed-torque drive: each step, the joint torques that give the accelerations of a critically damped PD
// law toward the targets, from the model's inverse dynamics, applied without Bullet's motor constraints.
#include <algorithm>
#include <cmath>

#include "sim/world_bullet.h"

namespace sim {

void World::applyComputedTorque() {
  btMultiBody& mb = *bt_->body;
  const double w = config_.drive_bandwidth;
  readJointState(ff_q_, ff_qd_);
  for (int qi = 0; qi < model_.dof(); ++qi) {
    if (motor_mode_[qi] != MotorMode::Position) {
      ct_qdd_[qi] = 0.0;  // a released joint: taken as unaccelerated (its torque is zero)
      continue;
    }
    // an outer position loop asks for a speed, no more than the URDF's limit nor than the braking allows; an
    // inner loop at twice the bandwidth tracks it: together s^2 + 2 w s + w^2, critically damped
    const double e = targets_[qi] - ff_q_[qi];
    double speed = std::min(0.5 * w * std::abs(e), std::sqrt(2.0 * brake_accel_[qi] * std::abs(e)));
    const double v_limit = model_.joints()[model_.movableJoints()[qi]].velocity;
    if (v_limit > 0) speed = std::min(speed, v_limit);
    const double v_cmd = std::copysign(speed, e) + ref_speed_[qi];
    ct_qdd_[qi] = ff_qdd_ref_[qi] + 2.0 * w * (v_cmd - ff_qd_[qi]);
  }
  const Eigen::VectorXd& tau = robot::inverseDynamics(model_, *ff_, ff_q_, ff_qd_, ct_qdd_);
  for (int qi = 0; qi < model_.dof(); ++qi) {
    ff_applied_[qi] = 0.0;
    if (motor_mode_[qi] != MotorMode::Position) continue;
    const double t = std::clamp(tau[qi], -ff_effort_[qi], ff_effort_[qi]);
    if (!std::isfinite(t)) continue;
    mb.addJointTorque(plan_.body_of_q[qi] - 1, t);
    ff_applied_[qi] = t;
  }
}

}  // namespace sim
