// Position inverse kinematics of a point fixed on a link, within joint ranges: the membership test behind the
// workspace volume estimate (is a point reachable?).
#pragma once

#include <Eigen/Core>

#include "robot/kinematics/jacobian.h"
#include "robot/kinematics/joint_ranges.h"
#include "robot/model/model.h"

namespace robot {

/// Moves a point P fixed on a link (p_LP, metres, in L) to target positions in W by damped least squares
/// (Levenberg-Marquardt) on the position error, clamping q to the ranges after every step. Preallocated:
/// solve() allocates nothing. The model must outlive the reacher.
class PointReacher {
 public:
  /// @throws ModelError if the ranges do not fit the model.
  PointReacher(const Model& model, int link, const Eigen::Vector3d& p_LP, JointRanges ranges);

  /// Starting from q (within the ranges; updated in place), iterates at most `max_iterations` steps or until the
  /// point is within `tolerance` metres of p_W_target. Returns the remaining distance, metres.
  double solve(const Eigen::Vector3d& p_W_target, Eigen::VectorXd& q, double tolerance = 1e-9, int max_iterations = 60);
  /// The point's world position p_WP at q (one forward-kinematics pass).
  Eigen::Vector3d pointAt(const Eigen::Ref<const Eigen::VectorXd>& q);

 private:
  const Model& model_;
  int link_;
  Eigen::Vector3d p_LP_;
  JointRanges ranges_;
  JacobianData data_;
  Matrix3Xd J_;
  Eigen::VectorXd trial_, step_;
};

}  // namespace robot
