// The dynamics of a model with a free-floating root: the algorithms of robot/dynamics/dynamics_algorithms.h with the
// root's six degrees of freedom ahead of the joints.
#include "robot/dynamics/floating_dynamics.h"

#include "robot/dynamics/dynamics_algorithms.h"

namespace robot {

const Eigen::MatrixXd& floatingMassMatrix(const Model& model, DynamicsData& data,
                                          const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeBodies(data, q);
  DynamicsAccess::sizeMatrices(data, true);
  DynamicsAccess::crba(data, data.M_float, 6);
  return data.M_float;
}

const Eigen::VectorXd& floatingInverseDynamics(const Model& model, DynamicsData& data,
                                               const Eigen::Ref<const Eigen::VectorXd>& q, const Vector6d& V_R,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd, const Vector6d& A_R,
                                               const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::checkSize(model, qdd.size(), "joint accelerations");
  DynamicsAccess::placeBodies(data, q);
  DynamicsAccess::rnea(data, qd, qdd, true, data.use_external, data.tau_float.tail(model.dof()), true, V_R, A_R);
  data.tau_float.head<6>() = data.f_[static_cast<std::size_t>(data.root_)];
  return data.tau_float;
}

const Eigen::VectorXd& floatingForwardDynamics(const Model& model, DynamicsData& data,
                                               const Eigen::Ref<const Eigen::VectorXd>& q, const Vector6d& V_R,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                                               const Eigen::Ref<const Eigen::VectorXd>& tau) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::checkSize(model, tau.size(), "joint torques");
  DynamicsAccess::placeBodies(data, q);
  const Eigen::Index n = model.dof();
  if (!data.has_mimic_) {
    Vector6d A_R;
    DynamicsAccess::aba(data, qd, tau, data.nu_dot.tail(n), true, V_R, &A_R);
    data.nu_dot.head<6>() = A_R;
    return data.nu_dot;
  }
  // M nu_dot = [0; tau] - (the bias forces at zero acceleration)
  DynamicsAccess::rnea(data, qd, data.zero_, true, data.use_external, data.rhs_float_.tail(n), true, V_R,
                       Vector6d::Zero());
  data.rhs_float_.head<6>() = data.f_[static_cast<std::size_t>(data.root_)];
  data.rhs_float_.head<6>() *= -1.0;
  data.rhs_float_.tail(n) = tau - data.rhs_float_.tail(n);
  DynamicsAccess::sizeMatrices(data, true);
  DynamicsAccess::crba(data, data.M_float, 6);
  data.llt_float_.compute(data.M_float);
  data.nu_dot = data.rhs_float_;
  data.llt_float_.solveInPlace(data.nu_dot);
  return data.nu_dot;
}

double floatingKineticEnergy(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Vector6d& V_R, const Eigen::Ref<const Eigen::VectorXd>& qd) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::placeBodies(data, q);
  const auto root = static_cast<std::size_t>(data.root_);
  data.v_[root] = V_R;
  double energy = 0.5 * V_R.dot(data.inertia_[root].apply(V_R));
  for (const DynamicsAccess::Step& s : data.steps_) {
    const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
    data.v_[i] = motionToChild(data.X_PB_[i], data.v_[p]) + s.S * (s.scale * qd[s.q_index]);
    energy += 0.5 * data.v_[i].dot(data.inertia_[i].apply(data.v_[i]));
  }
  return energy;
}

}  // namespace robot
