#include "robot/kinematics/point_reacher.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace robot {

PointReacher::PointReacher(const Model& model, int link, const Eigen::Vector3d& p_LP, JointRanges ranges)
    : model_(model),
      link_(link),
      p_LP_(p_LP),
      ranges_(std::move(ranges)),
      data_(model),
      J_(3, model.dof()),
      trial_(model.dof()),
      step_(model.dof()) {
  checkJointRanges(model, ranges_);
  if (link < 0 || link >= static_cast<int>(model.links().size()))
    throw ModelError("link index " + std::to_string(link) + " out of range");
}

Eigen::Vector3d PointReacher::pointAt(const Eigen::Ref<const Eigen::VectorXd>& q) {
  updateKinematics(model_, q, data_);
  return data_.kinematics.X_WL[link_] * p_LP_;
}

double PointReacher::solve(const Eigen::Vector3d& p_W_target, Eigen::VectorXd& q, double tolerance,
                           int max_iterations) {
  Eigen::Vector3d e = p_W_target - pointAt(q);
  double error = e.norm();
  double lambda = 1e-4;  // damping, m^2
  for (int it = 0; it < max_iterations && error > tolerance; ++it) {
    pointJacobian(model_, data_, link_, p_LP_, J_);  // at q, whose kinematics are in data_
    // dq = J^T (J J^T + lambda I)^-1 e: a 3 x 3 solve whatever the number of joints
    Eigen::Matrix3d A;
    A.noalias() = J_ * J_.transpose();
    A.diagonal().array() += lambda;
    const Eigen::Vector3d y = A.ldlt().solve(e);
    step_.noalias() = J_.transpose() * y;
    trial_ = (q + step_).cwiseMax(ranges_.lower).cwiseMin(ranges_.upper);
    const Eigen::Vector3d e_trial = p_W_target - pointAt(trial_);
    if (e_trial.norm() < error) {
      q = trial_;
      e = e_trial;
      error = e.norm();
      lambda = std::max(lambda * 0.2, 1e-12);
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) break;  // stuck at a limit or a local minimum: the target is not reached from here
      pointAt(q);               // restore the kinematics of q for the next Jacobian
    }
  }
  return error;
}

}  // namespace robot
