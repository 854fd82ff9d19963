// The inertia each joint of a model moves, at a configuration: what a joint drive has to accelerate.
#pragma once

#include <Eigen/Core>

#include "robot/model/model.h"

namespace robot {

/// For every movable joint (q order), the inertia of everything beyond it with all other joints locked at q:
/// kg m^2 about a revolute or continuous joint's axis, kg along a prismatic joint's axis. This is the diagonal
/// of the joint-space mass matrix M(q). Allocates (one forward-kinematics pass).
/// @throws ModelError "expected N joint values, got M" if q has the wrong size.
Eigen::VectorXd jointInertias(const Model& model, const Eigen::VectorXd& q);

}  // namespace robot
