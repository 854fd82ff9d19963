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
    const Eigen::Matrix3d K = skew(j.axis);
    Step s{Kind::Fixed, j.parent_link, j.child_link, j.q_index, 0, 1.0, j.X_PJ.R, j.X_PJ.R * K,
           j.X_PJ.R * K * K, j.X_PJ.p, j.X_PJ.R * j.axis};
    const bool unrotated = j.X_PJ.R.isIdentity(0.0);
    int unit_axis = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(j.axis[k]) == 1.0) unit_axis = k;
    switch (j.type) {
      case JointType::Fixed: s.kind = unrotated ? Kind::FixedTranslation : Kind::Fixed; break;
      case JointType::Prismatic: s.kind = unrotated ? Kind::PrismaticUnrotated : Kind::Prismatic; break;
      case JointType::Revolute:
      case JointType::Continuous:  // moves like a revolute joint
        s.kind = unrotated && unit_axis >= 0 ? Kind::RevoluteAboutFrameAxis : Kind::Revolute;
        if (unit_axis >= 0) {
          s.axis_index = unit_axis;
          s.axis_sign = j.axis[unit_axis];
        }
        break;
    }
    steps_.push_back(s);
  }
}

void forwardKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data) {
  if (q.size() != model.dof())
    throw ModelError("expected " + std::to_string(model.dof()) + " joint values, got " + std::to_string(q.size()));
  assert(data.X_WL.size() == model.links().size() && "KinematicsData built for another model");
  using Kind = KinematicsData::Kind;

  data.X_WL[data.root_] = data.X_WR;
  for (const KinematicsData::Step& s : data.steps_) {
    const Pose& X_WP = data.X_WL[s.parent];
    Pose& X_WC = data.X_WL[s.child];
    // the joint origin, then the joint's motion about or along its axis
    X_WC.p.noalias() = X_WP.R * s.p_PJ;
    X_WC.p += X_WP.p;
    switch (s.kind) {
      case Kind::RevoluteAboutFrameAxis: {
        // R_WC = R_WP R_k(sign q): the two columns other than the axis turn in their plane
        const double qi = s.axis_sign * q[s.q_index];
        const double sn = std::sin(qi), cs = std::cos(qi);
        const int a = (s.axis_index + 1) % 3, b = (s.axis_index + 2) % 3;
        X_WC.R.col(s.axis_index) = X_WP.R.col(s.axis_index);
        X_WC.R.col(a) = cs * X_WP.R.col(a) + sn * X_WP.R.col(b);
        X_WC.R.col(b) = cs * X_WP.R.col(b) - sn * X_WP.R.col(a);
        break;
      }
      case Kind::Revolute: {
        const double qi = q[s.q_index];
        const double sn = std::sin(qi), vc = 1.0 - std::cos(qi);
        const Eigen::Matrix3d R_PC = s.A + sn * s.B + vc * s.C;
        X_WC.R.noalias() = X_WP.R * R_PC;
        break;
      }
      case Kind::PrismaticUnrotated:
        X_WC.R = X_WP.R;
        X_WC.p.noalias() += X_WP.R * (q[s.q_index] * s.axis_P);
        break;
      case Kind::Prismatic:
        X_WC.R.noalias() = X_WP.R * s.A;
        X_WC.p.noalias() += X_WP.R * (q[s.q_index] * s.axis_P);
        break;
      case Kind::FixedTranslation: X_WC.R = X_WP.R; break;
      case Kind::Fixed: X_WC.R.noalias() = X_WP.R * s.A; break;
    }
  }
}

std::vector<Pose> computeLinkPoses(const Model& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, q, data);
  return data.X_WL;
}

}  // namespace robot
