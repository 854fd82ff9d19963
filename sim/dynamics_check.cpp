#include "sim/dynamics_check.h"

#include <algorithm>
#include <cmath>

#include "robot/dynamics/floating_dynamics.h"

namespace sim {
namespace {

// true when q is inside every limit of the model by more than `margin` (rad or m): no limit constraint acts
bool insideLimits(const robot::Model& model, const Eigen::VectorXd& q, double margin) {
  for (int i = 0; i < model.dof(); ++i) {
    const int ji = model.movableJoints()[static_cast<std::size_t>(i)];
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    if (j.limited() && (q[i] <= j.lower + margin || q[i] >= j.upper - margin)) return false;
  }
  return true;
}

// the body a link moves with: up through fixed joints to the root or a movable joint's child
int bodyTop(const robot::Model& model, int link) {
  while (link != model.rootLink()) {
    const int ji = model.links()[static_cast<std::size_t>(link)].parent_joint;
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    if (j.movable()) break;
    link = j.parent_link;
  }
  return link;
}

}  // namespace

DynamicsCheck::DynamicsCheck(const robot::Model& model, const WorldConfig& config)
    : model_(model),
      dt_(config.timestep),
      q0_(model.dof()),
      qd0_(model.dof()),
      q1_(model.dof()),
      qd1_(model.dof()),
      zero_(Eigen::VectorXd::Zero(model.dof())) {
  if (!model.mimicJoints().empty()) return;
  data_ = std::make_unique<robot::DynamicsData>(model, false);  // the articulated-body algorithm only
  data_->X_WR = config.X_WR;
  data_->gravity_W = config.gravity;
  floating_ = !config.fixed_base;
  const std::vector<robot::BodyInertial> bodies = robot::bodyInertials(model);
  com_R_ = bodies.front().com;
}

void DynamicsCheck::baseVelocities(const robot::Pose& X_WR, const robot::Vector6d& V_R, Eigen::Vector3d& w_W,
                                   Eigen::Vector3d& v_com_W) const {
  w_W = X_WR.R * V_R.tail<3>();
  v_com_W = X_WR.R * (V_R.head<3>() + V_R.tail<3>().cross(com_R_));
}

void DynamicsCheck::before(const World& world) {
  if (!data_) return;
  world.readJointState(q0_, qd0_);
  if (floating_) {
    X_WR0_ = world.basePose();
    V0_ = world.baseTwist();
  }
}

void DynamicsCheck::after(const World& world) {
  if (!data_) return;
  ++calls_;
  world.readJointState(q1_, qd1_);
  // a joint at Bullet's speed cap was clamped there, as the model is not: named, and the step not compared
  bool at_cap = false;
  capped_joint_.resize(static_cast<std::size_t>(model_.dof()), false);
  for (int i = 0; i < model_.dof(); ++i) {
    if (!(std::abs(qd1_[i]) >= world.speedCap() * (1.0 - 1e-9))) continue;
    at_cap = true;
    if (capped_joint_[static_cast<std::size_t>(i)]) continue;
    capped_joint_[static_cast<std::size_t>(i)] = true;
    const robot::Joint& j = model_.joints()[static_cast<std::size_t>(model_.movableJoints()[i])];
    capped_.push_back("joint '" + j.name + "' reached Bullet's joint speed cap of " +
                      robot::formatNumber(world.speedCap()) +
                      (j.type == robot::JointType::Prismatic ? " m/s" : " rad/s") + " at step " +
                      std::to_string(calls_));
  }
  // Bullet clamps the floating base's six velocities alike
  if (floating_ && world.baseTwist().cwiseAbs().maxCoeff() >= world.speedCap() * (1.0 - 1e-9)) {
    at_cap = true;
    if (!base_capped_)
      capped_.push_back("the floating base reached Bullet's speed cap of " + robot::formatNumber(world.speedCap()) +
                        " m/s or rad/s at step " + std::to_string(calls_));
    base_capped_ = true;
  }
  if (at_cap) return;
  // infinity norms: 0 for a robot with no joints, where maxCoeff is undefined
  const double margin = std::max(1e-6, 2.0 * dt_ * qd0_.lpNorm<Eigen::Infinity>());
  if (world.contactPointCount() > 0 || !insideLimits(model_, q0_, margin) || !insideLimits(model_, q1_, margin))
    return;
  double worst = 0, scale = 1.0;
  int worst_joint = -3;  // -1: the base's angular acceleration, -2: its centre of mass's, -3: none (not finite)
  const auto track = [&](double d, int joint) {
    if (d > worst) worst = d, worst_joint = joint;
  };
  if (!floating_) {
    const Eigen::VectorXd& qdd = robot::forwardDynamics(model_, *data_, q0_, qd0_, zero_);
    for (int i = 0; i < model_.dof(); ++i) track(std::abs((qd1_[i] - qd0_[i]) / dt_ - qdd[i]), i);
    scale = std::max(scale, qdd.lpNorm<Eigen::Infinity>());
  } else {
    data_->X_WR = X_WR0_;
    const Eigen::VectorXd& nu_dot = robot::floatingForwardDynamics(model_, *data_, q0_, V0_, qd0_, zero_);
    const Eigen::Index n = model_.dof();
    for (Eigen::Index i = 0; i < n; ++i)
      track(std::abs((qd1_[i] - qd0_[i]) / dt_ - nu_dot[6 + i]), static_cast<int>(i));
    scale = std::max(scale, nu_dot.tail(n).lpNorm<Eigen::Infinity>());
    // the base's angular acceleration and its centre of mass's, in the world frame, from the model's A_R
    const robot::Vector6d& V = V0_;
    const Eigen::Matrix3d& R = X_WR0_.R;
    Eigen::Vector3d w0, v0, w1, v1;  // at the step's start and end
    baseVelocities(X_WR0_, V0_, w0, v0);
    baseVelocities(world.basePose(), world.baseTwist(), w1, v1);
    const Eigen::Vector3d alpha_W = R * nu_dot.segment<3>(3), r_W = R * com_R_;
    const Eigen::Vector3d a_origin_W = R * (nu_dot.head<3>() + V.tail<3>().cross(V.head<3>()));
    const Eigen::Vector3d a_com_W = a_origin_W + alpha_W.cross(r_W) + w0.cross(w0.cross(r_W));
    track(((w1 - w0) / dt_ - alpha_W).cwiseAbs().maxCoeff(), -1);
    track(((v1 - v0) / dt_ - a_com_W).cwiseAbs().maxCoeff(), -2);
    scale = std::max({scale, alpha_W.cwiseAbs().maxCoeff(), a_com_W.cwiseAbs().maxCoeff()});
  }
  const double e = worst / scale;
  error_ = std::isnan(e) || std::isnan(error_) ? std::nan("") : std::max(error_, e);
  ++steps_;
  if (first_.empty() && !(e <= tolerance_)) {
    const std::string what =
        worst_joint >= 0
            ? "joint '" + model_.joints()[static_cast<std::size_t>(model_.movableJoints()[worst_joint])].name + "'"
            : worst_joint == -1 ? std::string("the base's angular acceleration")
            : worst_joint == -2 ? std::string("the acceleration of the base's centre of mass")
                                : std::string("a value that left the finite numbers");
    first_ = "step " + std::to_string(calls_) + " (" + robot::formatShort(static_cast<double>(calls_) * dt_) +
             " s), " + what + ": mismatch " + robot::formatShort(e);
  }
}

std::vector<std::string> DynamicsCheck::suspects(const World& world) const {
  std::vector<std::string> out;
  const std::vector<robot::BodyInertial> urdf = robot::bodyInertials(model_);
  for (const robot::BodyInertial& b : world.bodyInertials())
    for (const robot::BodyInertial& u : urdf) {
      if (u.link != b.link) continue;
      const double scale = std::max(1.0, u.I_com.cwiseAbs().maxCoeff());
      if (std::abs(b.mass - u.mass) <= 1e-9 * std::max(1.0, u.mass) && (b.com - u.com).norm() <= 1e-9 &&
          (b.I_com - u.I_com).cwiseAbs().maxCoeff() <= 1e-9 * scale)
        continue;
      const std::size_t before = out.size();
      for (std::size_t l = 0; l < model_.links().size(); ++l)
        if (bodyTop(model_, static_cast<int>(l)) == b.link && model_.links()[l].inertial)
          out.push_back(model_.links()[l].name);
      if (out.size() == before) out.push_back(model_.links()[static_cast<std::size_t>(b.link)].name);
    }
  return out;
}

}  // namespace sim
