#include "sim/dynamics_check.h"

#include <algorithm>
#include <cmath>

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
  if (!config.fixed_base || !model.mimicJoints().empty()) return;
  data_ = std::make_unique<robot::DynamicsData>(model);
  data_->X_WR = config.X_WR;
  data_->gravity_W = config.gravity;
}

void DynamicsCheck::before(const World& world) {
  if (data_) world.readJointState(q0_, qd0_);
}

void DynamicsCheck::after(const World& world) {
  if (!data_) return;
  world.readJointState(q1_, qd1_);
  const double margin = std::max(1e-6, 2.0 * dt_ * qd0_.cwiseAbs().maxCoeff());
  if (world.contactPointCount() > 0 || !insideLimits(model_, q0_, margin) || !insideLimits(model_, q1_, margin))
    return;
  const Eigen::VectorXd& qdd = robot::forwardDynamics(model_, *data_, q0_, qd0_, zero_);
  double worst = 0;
  for (int i = 0; i < model_.dof(); ++i) worst = std::max(worst, std::abs((qd1_[i] - qd0_[i]) / dt_ - qdd[i]));
  const double e = worst / std::max(1.0, qdd.cwiseAbs().maxCoeff());
  error_ = std::isnan(e) || std::isnan(error_) ? std::nan("") : std::max(error_, e);
  ++steps_;
}

std::vector<std::string> DynamicsCheck::suspects(const World& world) const {
  std::vector<std::string> out;
  const std::vector<robot::BodyInertial> urdf = robot::bodyInertials(model_);
  for (const BodyInertia& b : world.bodyInertias())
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
