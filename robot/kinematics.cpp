#include "robot/kinematics.h"

#include <cassert>
#include <cmath>

namespace robot {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d K;
  K << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return K;
}

}  // namespace

KinematicsData::KinematicsData(const Model& model) : X_WL(model.links().size()), root_(model.rootLink()) {
  steps_.reserve(model.traversal().size());
  for (int ji : model.traversal()) {
    const Joint& j = model.joints()[ji];
    // continuous joints move like revolute ones
    const JointType type = j.type == JointType::Continuous ? JointType::Revolute : j.type;
    const Eigen::Matrix3d K = skew(j.axis);
    steps_.push_back(Step{type, j.parent_link, j.child_link, j.q_index, j.X_PJ.R, j.X_PJ.R * K,
                          j.X_PJ.R * K * K, j.X_PJ.p, j.X_PJ.R * j.axis});
  }
}

void forwardKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data) {
  if (q.size() != model.dof())
    throw ModelError("expected " + std::to_string(model.dof()) + " joint values, got " + std::to_string(q.size()));
  assert(data.X_WL.size() == model.links().size() && "KinematicsData built for another model");

  data.X_WL[data.root_] = data.X_WR;
  for (const KinematicsData::Step& s : data.steps_) {
    const Pose& X_WP = data.X_WL[s.parent];
    Pose& X_WC = data.X_WL[s.child];
    // the joint origin, then the joint's motion about or along its axis
    X_WC.p.noalias() = X_WP.R * s.p_PJ;
    X_WC.p += X_WP.p;
    switch (s.type) {
      case JointType::Revolute: {
        const double qi = q[s.q_index];
        const double sn = std::sin(qi), vc = 1.0 - std::cos(qi);
        const Eigen::Matrix3d R_PC = s.A + sn * s.B + vc * s.C;
        X_WC.R.noalias() = X_WP.R * R_PC;
        break;
      }
      case JointType::Prismatic:
        X_WC.R.noalias() = X_WP.R * s.A;
        X_WC.p.noalias() += X_WP.R * (q[s.q_index] * s.axis_P);
        break;
      default:
        X_WC.R.noalias() = X_WP.R * s.A;
        break;
    }
  }
}

std::vector<Pose> computeLinkPoses(const Model& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, q, data);
  return data.X_WL;
}

}  // namespace robot
