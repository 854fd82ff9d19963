#include "robot/kinematics/jacobian.h"

#include <cmath>
#include <string>

#include "robot/kinematics/kinematic_chain.h"

namespace robot {
namespace {

void checkLink(const Model& model, int link) {
  if (link < 0 || link >= static_cast<int>(model.links().size()))
    throw ModelError("link index " + std::to_string(link) + " out of range");
}

void checkColumns(const Model& model, Eigen::Index cols, const char* what) {
  if (cols != model.nv())
    throw ModelError(std::string(what) + " has " + std::to_string(cols) + " columns, expected " +
                     std::to_string(model.nv()));
}

}  // namespace

JacobianData::JacobianData(const Model& model) : kinematics(model) {
  begin_.reserve(model.links().size() + 1);
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    begin_.push_back(static_cast<int>(chain_.size()));
    const std::vector<int> joints = movableChainToLink(model, l);
    bool any_mimic = false;
    for (int ji : joints) any_mimic = any_mimic || model.joints()[ji].mimics();
    const int first = static_cast<int>(chain_.size());
    for (int ji : joints) {
      const Joint& j = model.joints()[ji];
      if (j.type == JointType::Floating) {  // three prismatic then three revolute joints along the child's axes
        for (int k = 0; k < 6; ++k)
          chain_.push_back(ChainJoint{j.child_link, j.v_index + k, 1.0, k < 3, Eigen::Vector3d::Unit(k % 3), k % 3,
                                      1.0});
        continue;
      }
      ChainJoint c{j.child_link, j.v_index, j.q_scale, j.type == JointType::Prismatic, j.axis.normalized(), -1, 1.0};
      for (int k = 0; k < 3; ++k)
        if (std::abs(c.axis_C[k]) == 1.0) {
          c.axis_index = k;
          c.axis_sign = c.axis_C[k];
        }
      chain_.push_back(c);
    }
    every_.push_back(!any_mimic && static_cast<int>(chain_.size()) - first == model.nv());
  }
  begin_.push_back(static_cast<int>(chain_.size()));
}

void updateKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, JacobianData& data) {
  forwardKinematics(model, q, data.kinematics);
}

void linkJacobian(const Model& model, const JacobianData& data, int link, TwistFrame frame, Eigen::Ref<Matrix6Xd> J) {
  checkLink(model, link);
  checkColumns(model, J.cols(), "the Jacobian");
  // every column written once, or (joints not moving the link, mimic joints adding to their leader's) summed
  const bool once = data.movedByEveryJoint(link);
  if (!once) J.setZero();
  const std::vector<Pose>& X_WL = data.kinematics.X_WL;
  const Pose& X_WT = X_WL[link];  // the link whose Jacobian this is, T for target
  for (const JacobianData::ChainJoint* c = data.chainBegin(link); c != data.chainEnd(link); ++c) {
    const Pose& X_WC = X_WL[c->child_link];
    const Eigen::Vector3d a_W = c->axisInWorld(X_WC.R);  // the axis is fixed in the child frame
    Eigen::Vector3d v, w;
    if (frame == TwistFrame::Space) {
      if (c->prismatic) {
        v = a_W;
        w.setZero();
      } else {
        v = X_WC.p.cross(a_W);  // -w x p for the point at W's origin, with p_WC on the axis
        w = a_W;
      }
    } else if (c->prismatic) {
      v.noalias() = X_WT.R.transpose() * a_W;
      w.setZero();
    } else {
      const Eigen::Vector3d v_W = a_W.cross(X_WT.p - X_WC.p);  // velocity of T's origin per unit q-dot
      v.noalias() = X_WT.R.transpose() * v_W;
      w.noalias() = X_WT.R.transpose() * a_W;
    }
    if (once) {
      J.col(c->column).head<3>() = v;
      J.col(c->column).tail<3>() = w;
    } else {
      J.col(c->column).head<3>() += c->scale * v;
      J.col(c->column).tail<3>() += c->scale * w;
    }
  }
}

void pointJacobian(const Model& model, const JacobianData& data, int link, const Eigen::Vector3d& p_LP,
                   Eigen::Ref<Matrix3Xd> Jv_WP) {
  checkLink(model, link);
  checkColumns(model, Jv_WP.cols(), "the point Jacobian");
  Jv_WP.setZero();
  const std::vector<Pose>& X_WL = data.kinematics.X_WL;
  const Eigen::Vector3d p_WP = X_WL[link] * p_LP;
  for (const JacobianData::ChainJoint* c = data.chainBegin(link); c != data.chainEnd(link); ++c) {
    const Pose& X_WC = X_WL[c->child_link];
    const Eigen::Vector3d a_W = c->axisInWorld(X_WC.R);
    if (c->prismatic)
      Jv_WP.col(c->column) += c->scale * a_W;
    else
      Jv_WP.col(c->column) += c->scale * a_W.cross(p_WP - X_WC.p);
  }
}

Eigen::Vector3d pointVelocity(const Model& model, const JacobianData& data, int link, const Eigen::Vector3d& p_LP,
                              const Eigen::Ref<const Eigen::VectorXd>& qdot) {
  checkLink(model, link);
  if (qdot.size() != model.nv())
    throw ModelError("expected " + std::to_string(model.nv()) + " joint velocities, got " +
                     std::to_string(qdot.size()));
  const std::vector<Pose>& X_WL = data.kinematics.X_WL;
  const Eigen::Vector3d p_WP = X_WL[link] * p_LP;
  Eigen::Vector3d v_WP = Eigen::Vector3d::Zero();
  for (const JacobianData::ChainJoint* c = data.chainBegin(link); c != data.chainEnd(link); ++c) {
    const Pose& X_WC = X_WL[c->child_link];
    const Eigen::Vector3d a_W = c->axisInWorld(X_WC.R);
    const double qd = c->scale * qdot[c->column];
    v_WP += c->prismatic ? Eigen::Vector3d(qd * a_W) : Eigen::Vector3d(qd * a_W.cross(p_WP - X_WC.p));
  }
  return v_WP;
}

}  // namespace robot
