#include "robot/kinematics/inverse_kinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace robot {
namespace {

// the damping's range and its changes per accepted or refused step, relative to diag(J^T J) + 1 (chosen on the
// 7-DoF arm's 10,000 benchmark targets from the zero seed: 0.1 converges from the seed most often)
constexpr double kInitialDamping = 0.1, kMinDamping = 1e-12, kMaxDamping = 1e8;
// the most joints a step pins at their limits, one pass each, before taking what it has
constexpr int kLimitPasses = 4;
constexpr double kDampingDown = 1.0 / 3.0, kDampingUp = 4.0;

}  // namespace

InverseKinematics::InverseKinematics(const Model& model, int link, const IkOptions& options)
    : model_(model), link_(link), options_(options), rows_(options.position_only ? 3 : 6), data_(model),
      rng_(options.random_seed) {
  for (const Joint& j : model.joints()) {
    if (j.type == JointType::Floating || j.planar)
      throw ModelError("inverse kinematics: joint '" + j.name + "' is " +
                       (j.planar ? std::string("part of a planar joint") : std::string("floating")) +
                       "; solve for the arm with its base placed instead");
  }
  if (link < 0 || link >= static_cast<int>(model.links().size()))
    throw ModelError("inverse kinematics: link index " + std::to_string(link) + " out of range");
  if (!(options.position_tolerance > 0) || !(options.rotation_tolerance > 0) || options.max_iterations < 1 ||
      options.restarts < 0 || options.candidates < 1)
    throw ModelError("inverse kinematics: tolerances must be > 0, max_iterations and candidates >= 1, restarts >= 0");
  const int n = model.dof();
  lower_.setConstant(n, -std::numeric_limits<double>::infinity());
  upper_.setConstant(n, std::numeric_limits<double>::infinity());
  continuous_.setConstant(n, false);
  std::vector<char> turns_move(static_cast<std::size_t>(n), 0);  // leaders of followers with a fractional scale
  for (const Joint& j : model.joints()) {
    if (!j.movable()) continue;
    const int qi = j.q_index;
    if (!j.mimics()) {
      if (j.limited()) {
        lower_[qi] = std::max(lower_[qi], j.lower);
        upper_[qi] = std::min(upper_[qi], j.upper);
      } else if (j.type == JointType::Continuous) {
        continuous_[qi] = true;
      }
      continue;
    }
    if (j.q_scale != std::round(j.q_scale)) turns_move[qi] = 1;  // a turn of 2 pi would move the follower
    if (!j.limited() || j.q_scale == 0.0) continue;
    // a follower within [lower, upper] bounds its leader (of q) to (bound - offset) / scale, with the scale and
    // offset composed along a chain of mimics
    const double a = (j.lower - j.q_offset) / j.q_scale;
    const double b = (j.upper - j.q_offset) / j.q_scale;
    lower_[qi] = std::max(lower_[qi], std::min(a, b));
    upper_[qi] = std::min(upper_[qi], std::max(a, b));
  }
  for (int qi = 0; qi < n; ++qi) continuous_[qi] = continuous_[qi] && !turns_move[static_cast<std::size_t>(qi)];
  for (int qi = 0; qi < n; ++qi)
    if (lower_[qi] > upper_[qi])
      throw ModelError("inverse kinematics: the limits of q[" + std::to_string(qi) +
                       "] and of the joints that mimic it leave no value");
  seed_.resize(n);
  best_.resize(n);
  candidate_.resize(n);
  trial_.resize(n);
  dq_.resize(n);
  g_.resize(n);
  e_.resize(rows_);
  e_trial_.resize(rows_);
  J6_.resize(6, model.nv());
  J_.resize(rows_, n);
  A_.resize(n, n);
  H_.resize(n, n);
  rhs_.resize(n);
  fixed_.setConstant(n, false);
  llt_ = Eigen::LLT<Eigen::MatrixXd>(n);
}

void InverseKinematics::clamp(Eigen::VectorXd& q) const { q = q.cwiseMax(lower_).cwiseMin(upper_); }

bool InverseKinematics::converged(double position, double rotation) const {
  return position <= options_.position_tolerance && (options_.position_only || rotation <= options_.rotation_tolerance);
}

void InverseKinematics::error(const Pose& X_RT, Eigen::Ref<Eigen::VectorXd> e, double& position,
                              double& rotation) const {
  const Pose& X = data_.kinematics.X_WL[static_cast<std::size_t>(link_)];
  e.head<3>() = X_RT.p - X.p;
  position = e.head<3>().norm();
  // the rotation from the link's orientation to the target's, as an angle-axis vector in the root frame
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(X_RT.R * X.R.transpose()));
  rotation = std::abs(aa.angle());
  if (rows_ == 6) e.tail<3>() = aa.angle() * aa.axis();
}

IkResult InverseKinematics::descend(const Pose& X_RT, Eigen::VectorXd& q) {
  IkResult r;
  updateKinematics(model_, q, data_);
  error(X_RT, e_, r.position_error, r.rotation_error);
  r.iterations = 1;
  double cost = e_.squaredNorm(), damping = kInitialDamping;
  bool fresh_jacobian = false;
  while (!converged(r.position_error, r.rotation_error) && r.iterations < options_.max_iterations) {
    if (!fresh_jacobian) {
      // the space Jacobian moved to the link origin: v_origin = v_space + w x p
      linkJacobian(model_, data_, link_, TwistFrame::Space, J6_);
      const Eigen::Vector3d& p = data_.kinematics.X_WL[static_cast<std::size_t>(link_)].p;
      for (Eigen::Index c = 0; c < J6_.cols(); ++c) {
        const Eigen::Vector3d w = J6_.col(c).tail<3>();
        J_.col(c).head<3>() = J6_.col(c).head<3>() + w.cross(p);
        if (rows_ == 6) J_.col(c).tail<3>() = w;
      }
      A_.noalias() = J_.transpose() * J_;
      g_.noalias() = J_.transpose() * e_;
      fresh_jacobian = true;
    }
    // (J^T J + lambda (diag(J^T J) + I)) dq = J^T e, lambda adapted: smaller after a step that lowers the error
    // (Gauss-Newton near the answer), larger after one that does not (gradient descent far from it). A joint the
    // step would carry past a limit is pinned there and the others solved again (an active set), so that a limit
    // does not stall the rest of the arm.
    fixed_.setConstant(false);
    for (int pass = 0; pass < kLimitPasses; ++pass) {
      H_ = A_;
      H_.diagonal() += damping * (A_.diagonal().array() + 1.0).matrix();
      rhs_ = g_;
      for (Eigen::Index i = 0; i < H_.rows(); ++i) {
        if (!fixed_[i]) continue;
        rhs_ -= H_.col(i) * dq_[i];
        H_.row(i).setZero();
        H_.col(i).setZero();
        H_(i, i) = 1.0;
        rhs_[i] = dq_[i];
      }
      llt_.compute(H_);
      dq_ = llt_.solve(rhs_);
      bool pinned = false;
      for (Eigen::Index i = 0; i < dq_.size(); ++i) {
        const double to = q[i] + dq_[i];
        if (fixed_[i] || (to <= upper_[i] && to >= lower_[i])) continue;
        fixed_[i] = true;
        dq_[i] = (to > upper_[i] ? upper_[i] : lower_[i]) - q[i];
        pinned = true;
      }
      if (!pinned) break;
    }
    trial_ = q + dq_;
    clamp(trial_);
    updateKinematics(model_, trial_, data_);
    ++r.iterations;
    double position = 0, rotation = 0;
    error(X_RT, e_trial_, position, rotation);
    const double trial_cost = e_trial_.squaredNorm();
    if (trial_cost < cost) {
      q.swap(trial_);
      e_.swap(e_trial_);
      cost = trial_cost;
      r.position_error = position;
      r.rotation_error = rotation;
      damping = std::max(kMinDamping, damping * kDampingDown);
      fresh_jacobian = false;
    } else {
      damping *= kDampingUp;
      if (damping > kMaxDamping) break;  // no step lowers the error: a local minimum or a limit
    }
  }
  r.converged = converged(r.position_error, r.rotation_error);
  return r;
}

IkResult InverseKinematics::solve(const Pose& X_RT, Eigen::VectorXd& q) {
  if (q.size() != model_.dof())
    throw ModelError("inverse kinematics: expected a seed of " + std::to_string(model_.dof()) + " joint values, got " +
                     std::to_string(q.size()));
  if (!X_RT.p.allFinite() || !X_RT.R.allFinite())
    throw ModelError("inverse kinematics: the target pose is not finite");
  clamp(q);
  seed_ = q;
  rng_.seed(options_.random_seed);  // the same restarts for every solve: the same inputs give the same answer
  IkResult total = descend(X_RT, q);
  total.attempts = 1;
  if (!total.converged) {
    best_ = q;
    IkResult best = total;
    int found = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < options_.restarts && found < options_.candidates; ++k) {
      for (Eigen::Index i = 0; i < candidate_.size(); ++i) {
        const double lo = std::isfinite(lower_[i]) ? lower_[i] : -M_PI, hi = std::isfinite(upper_[i]) ? upper_[i] : M_PI;
        candidate_[i] = std::uniform_real_distribution<double>(lo, hi)(rng_);
      }
      const IkResult r = descend(X_RT, candidate_);
      total.iterations += r.iterations;
      ++total.attempts;
      if (r.converged) {
        ++found;
        const double distance = (candidate_ - seed_).lpNorm<Eigen::Infinity>();
        if (!best.converged || distance < nearest) {
          nearest = distance;
          best = r;
          best_ = candidate_;
        }
      } else if (!best.converged && r.position_error + r.rotation_error < best.position_error + best.rotation_error) {
        best = r;
        best_ = candidate_;
      }
    }
    q = best_;
    total.converged = best.converged;
    total.position_error = best.position_error;
    total.rotation_error = best.rotation_error;
  }
  // continuous joints: the turn nearest the seed (the same pose)
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (continuous_[i] && std::isinf(lower_[i]) && std::isinf(upper_[i]))
      q[i] = seed_[i] + std::remainder(q[i] - seed_[i], 2.0 * M_PI);
  return total;
}

}  // namespace robot
