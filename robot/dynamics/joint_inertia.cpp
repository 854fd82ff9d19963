#include "robot/dynamics/joint_inertia.h"

#include "robot/dynamics/dynamics_algorithms.h"

namespace robot {

Eigen::VectorXd jointInertias(const Model& model, const Eigen::VectorXd& q) {
  // composite rigid bodies without the mass matrix: linear in the links, where summing every link beyond every
  // joint was quadratic (a 10,000-joint chain took seconds per call)
  DynamicsData data(model, false);
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeBodies(data, q);
  Eigen::VectorXd out;
  DynamicsAccess::jointInertias(model, data, out);
  return out;
}

void eachJointInertia(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      Eigen::VectorXd& out) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeBodies(data, q);
  DynamicsAccess::eachJointInertia(model, data, out);
}

}  // namespace robot
