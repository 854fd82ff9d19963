// Forward kinematics as a closed-form expression: the pose X_WL(q) of one link as a 4x4 matrix whose entries
// are TrigPolynomials in the joint variables of the chain from the root to that link.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/analysis/trig_polynomial.h"

namespace robot {

/// The pose of a link as expressions: X_WL(q) = [R(q) p(q); 0 0 0 1], with the root at the world origin.
struct SymbolicPose {
  int link = -1;                                   ///< the link's index in the model
  std::array<std::array<TrigPolynomial, 3>, 3> R;  ///< R_WL(q), dimensionless
  std::array<TrigPolynomial, 3> p;                 ///< p_WL(q), metres
  std::vector<int> joints;  ///< the movable joints of the chain, root first; q_{i+1} is q[joints' q_index]
  int decimals = 6;         ///< the decimal places constants are printed with (see symbolicForwardKinematics)

  /// The pose at q (one value per movable joint of the model, q order).
  Pose evaluate(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Plain text: four bracketed rows with aligned columns, e.g. "[ cos(q1 + q2)  sin(q1 + q2)  0  ... ]".
  std::string text() const;
  /// LaTeX: a bmatrix environment, rows separated by \\ .
  std::string latex() const;
  /// Entry (r, c) of the 4x4 matrix as plain text (rows 0-2 columns 0-2 rotation, column 3 translation).
  std::string entryText(int r, int c) const;
};

/// Derives X_WL(q) of `link` by multiplying the chain's joint transforms as expressions and simplifying after
/// each joint, so that consecutive revolute joints about parallel axes come out as one angle sum. Constants are
/// printed to the precision of the model's joint data: the fewest decimals (at least 1, at most 6) that write
/// every joint origin's translation and axis exactly.
/// @throws ModelError if `link` is not a link index.
SymbolicPose symbolicForwardKinematics(const Model& model, int link);

}  // namespace robot
