// Rigid-body dynamics of a model whose root link floats freely (a legged robot, a humanoid, a drone): the root's
// six degrees of freedom come before q. Its state is its pose data.X_WR (the world frame W), its twist
// V_R = [v; w] (the velocity of its origin and its angular velocity, both in its own frame R) and its
// acceleration A_R = d/dt V_R (the rate of those components: m/s^2, rad/s^2). Generalized velocities are
// nu = [V_R; qd] and accelerations nu_dot = [A_R; qdd], 6 + dof values each. Every call writes into a
// preallocated DynamicsData and allocates nothing.
#pragma once

#include <Eigen/Core>

#include "robot/dynamics/dynamics.h"
#include "robot/model/model.h"
#include "robot/math/spatial.h"

namespace robot {

/// The mass matrix of the floating model at q into data.M_float, (6 + dof) square, symmetric positive definite:
/// the robot's spatial inertia about the root's origin in R (top left), its coupling with the joints, and
/// massMatrix's block. Composite rigid bodies. @throws ModelError "expected N joint values, got M".
const Eigen::MatrixXd& floatingMassMatrix(const Model& model, DynamicsData& data,
                                          const Eigen::Ref<const Eigen::VectorXd>& q);

/// Recursive Newton-Euler for the floating model into data.tau_float: the wrench on the root and the joint torques
/// that give the accelerations (A_R, qdd) at (q, V_R, qd) under gravity, less the external wrenches when used.
/// A free-floating robot moves as forwardDynamics says exactly when the root's wrench is zero.
/// @throws ModelError for vectors of the wrong size.
const Eigen::VectorXd& floatingInverseDynamics(const Model& model, DynamicsData& data,
                                               const Eigen::Ref<const Eigen::VectorXd>& q, const Vector6d& V_R,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd, const Vector6d& A_R,
                                               const Eigen::Ref<const Eigen::VectorXd>& qdd);

/// The accelerations of the free-floating model into data.nu_dot = [A_R; qdd], from (q, V_R, qd), the joint
/// torques tau and gravity, with no wrench on the root but the external ones when used: the articulated-body
/// algorithm with a free root, or for a model with mimic joints the mass matrix and a Cholesky solve.
/// @throws ModelError for vectors of the wrong size.
const Eigen::VectorXd& floatingForwardDynamics(const Model& model, DynamicsData& data,
                                               const Eigen::Ref<const Eigen::VectorXd>& q, const Vector6d& V_R,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                                               const Eigen::Ref<const Eigen::VectorXd>& tau);

/// The kinetic energy of the floating model at (q, V_R, qd), J.
double floatingKineticEnergy(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Vector6d& V_R, const Eigen::Ref<const Eigen::VectorXd>& qd);

}  // namespace robot
