// The inertia each joint of a model moves, at a configuration: what a joint drive has to accelerate.
#pragma once

#include <Eigen/Core>

#include "robot/dynamics/dynamics.h"
#include "robot/model/model.h"

namespace robot {

/// For every movable joint (q order), the inertia of everything beyond it with all other joints locked at q:
/// kg m^2 about a revolute or continuous joint's axis, kg along a prismatic joint's axis. This is the diagonal
/// of the joint-space mass matrix M(q). Allocates (one forward-kinematics pass).
/// @throws ModelError "expected N joint values, got M" if q has the wrong size.
Eigen::VectorXd jointInertias(const Model& model, const Eigen::VectorXd& q);

/// The inertia each movable joint moves by itself at q, into `out` indexed like Model::joints() (0 for a fixed
/// joint), on the workspace `data` made for `model`; allocates nothing after the first call. A mimic joint is
/// counted on its own here, as a simulator that moves it on its own joint sees it: its leader moves only the
/// leader's subtree (the mass matrix's diagonal adds the mimic joint's share to the leader's).
/// @throws ModelError "expected N joint values, got M" if q has the wrong size.
void eachJointInertia(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      Eigen::VectorXd& out);

}  // namespace robot
