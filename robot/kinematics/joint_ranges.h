// Boxes of configurations: the joint limits as ranges of q, for sampling and for inverse kinematics.
#pragma once

#include <Eigen/Core>

#include "robot/model/model.h"

namespace robot {

/// A closed box of configurations: lower[i] <= q[i] <= upper[i] (rad or m, q order).
struct JointRanges {
  Eigen::VectorXd lower;  ///< per degree of freedom
  Eigen::VectorXd upper;  ///< per degree of freedom, >= lower
};

/// The model's joint limits as ranges; continuous joints get [-pi, pi].
JointRanges jointLimitRanges(const Model& model);
/// Checks that `ranges` has dof() finite entries with lower <= upper. @throws ModelError naming the joint.
void checkJointRanges(const Model& model, const JointRanges& ranges);

}  // namespace robot
