// Inverse kinematics of one link: the joint values that put its frame at a target pose (or its origin at a
// target position), within the joint limits, by damped least squares with random restarts. Allocation-free per
// solve after construction, like forwardKinematics.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <limits>
#include <random>

#include "robot/kinematics/jacobian.h"
#include "robot/math/pose.h"
#include "robot/model/model.h"

namespace robot {

/// What an inverse-kinematics solve aims for and how hard it tries. Plain data; checked once by the solver.
struct IkOptions {
  bool position_only = false;        ///< reach the link origin's position in any orientation
  double position_tolerance = 1e-6;  ///< m: the largest distance of the link origin from the target that converges
  double rotation_tolerance = 1e-6;  ///< rad: the largest rotation angle from the target that converges
  int max_iterations = 100;          ///< per attempt, each one forward-kinematics pass
  /// random starts, uniform within the limits, tried after the seed's own attempt fails (0: the seed only)
  int restarts = 50;
  /// converged restarts compared before answering: the one nearest the seed (max norm of q - seed) wins
  int candidates = 1;
  unsigned random_seed = 0;  ///< of the restarts, reseeded every solve: the same inputs give the same answer
};

/// What a solve found.
struct IkResult {
  bool converged = false;  ///< within both tolerances (the position tolerance alone when position_only)
  double position_error = std::numeric_limits<double>::infinity();  ///< m, of the answer
  double rotation_error = std::numeric_limits<double>::infinity();  ///< rad, of the answer
  int iterations = 0;  ///< forward-kinematics passes over all attempts
  int attempts = 0;    ///< 1 for the seed, plus the restarts used
};

/// Solves for the joint values that put link `link` of a model at X_RT, the target in the robot's root frame R
/// (the world, for a robot at the origin). Levenberg-Marquardt on the 6-vector error [p_T - p; log(R_T R^T)]
/// (world-aligned at the link origin), the damping adapted per step, joints a step would carry past a limit
/// pinned there and the rest solved again;
/// a mimic joint's limits bound its leader. Continuous joints are unbounded and answered within pi of the seed.
/// The model must outlive the solver; one solver per thread.
class InverseKinematics {
 public:
  /// @throws ModelError for a link index out of range, a model with floating or planar joints (give the base a
  /// pose instead), or options out of range (tolerances <= 0, iterations < 1, restarts < 0, candidates < 1).
  InverseKinematics(const Model& model, int link, const IkOptions& options = {});

  /// Solves from the seed q (dof values; clamped into the limits first), writing the answer into q: the seed's
  /// own solution if it converges, else the converged restart nearest the seed among the first
  /// options.candidates, else the attempt that came closest. Allocates nothing.
  /// @throws ModelError if q does not have dof() values or X_RT is not finite.
  IkResult solve(const Pose& X_RT, Eigen::VectorXd& q);

  /// The options the solver was made with.
  const IkOptions& options() const { return options_; }
  /// The link solved for.
  int link() const { return link_; }
  /// The joint limits the answers keep to (mimic joints' folded into their leaders'; +-inf for continuous joints).
  const Eigen::VectorXd& lower() const { return lower_; }
  /// See lower().
  const Eigen::VectorXd& upper() const { return upper_; }

 private:
  // one damped least-squares descent from q (in place), at most max_iterations passes; returns its errors
  IkResult descend(const Pose& X_RT, Eigen::VectorXd& q);
  // the error of the link at data_'s configuration against the target, into e (3 or 6 rows)
  void error(const Pose& X_RT, Eigen::Ref<Eigen::VectorXd> e, double& position, double& rotation) const;
  bool converged(double position, double rotation) const;
  void clamp(Eigen::VectorXd& q) const;

  const Model& model_;
  int link_;
  IkOptions options_;
  int rows_;  // 3 (position only) or 6
  Eigen::VectorXd lower_, upper_, seed_, best_, candidate_, trial_, dq_, e_, e_trial_, g_, rhs_;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> fixed_;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> continuous_;
  JacobianData data_;
  Matrix6Xd J6_;
  Eigen::MatrixXd J_, A_, H_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  std::mt19937 rng_;
};

}  // namespace robot
