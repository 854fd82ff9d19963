// The dynamics of a fixed-base model: the public entry points of robot/dynamics/dynamics.h over the recursive algorithms
// of robot/dynamics/dynamics_algorithms.h, and the model's bodies as DynamicsData holds them.
#include "robot/dynamics/dynamics.h"

#include <cmath>
#include <string>

#include "robot/dynamics/dynamics_algorithms.h"

namespace robot {

DynamicsData::DynamicsData(const Model& model, bool matrices) {
  model.requireOneValuePerJoint("the dynamics");
  const std::size_t links = model.links().size();
  const auto n = static_cast<Eigen::Index>(model.dof());
  root_ = model.rootLink();
  // bodies: each link joins the body of its parent through a fixed joint, or tops a body of its own
  body_of_link_.assign(links, root_);
  X_BL_.assign(links, Pose{});
  step_of_body_.assign(links, -1);
  for (int ji : model.traversal()) {
    const Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    const auto parent = static_cast<std::size_t>(j.parent_link), child = static_cast<std::size_t>(j.child_link);
    const Pose X_BJ = X_BL_[parent] * j.X_PJ;  // the joint frame in the parent's body
    if (!j.movable()) {
      body_of_link_[child] = body_of_link_[parent];
      X_BL_[child] = X_BJ;
      continue;
    }
    body_of_link_[child] = j.child_link;
    JointStep s;
    s.joint = ji;
    s.parent = body_of_link_[parent];
    s.child = j.child_link;
    s.prismatic = j.type == JointType::Prismatic;
    s.q_index = j.q_index;
    s.scale = j.q_scale;
    s.offset = j.q_offset;
    const Eigen::Matrix3d K = skewMatrix(j.axis);
    s.A = X_BJ.R;
    s.B = X_BJ.R * K;
    s.C = X_BJ.R * K * K;
    s.p_PJ = X_BJ.p;
    s.axis_P = X_BJ.R * j.axis;
    s.axis = j.axis;
    for (int k = 0; k < 3; ++k)
      if (std::abs(std::abs(j.axis[k]) - 1.0) == 0.0) {
        s.unit = (s.prismatic ? 0 : 3) + k;
        s.unit_sign = j.axis[k] > 0 ? 1.0 : -1.0;
      }
    s.S.setZero();
    if (s.prismatic)
      s.S.head<3>() = j.axis;
    else
      s.S.tail<3>() = j.axis;
    step_of_body_[child] = static_cast<int>(steps_.size());
    steps_.push_back(s);
  }
  inertia_.resize(links);
  for (std::size_t l = 0; l < links; ++l)
    if (const auto& in = model.links()[l].inertial) {
      const RigidInertia I =
          RigidInertia::fromCentre(in->mass, in->X_LI.p, in->X_LI.R * in->I_I * in->X_LI.R.transpose());
      inertia_[static_cast<std::size_t>(body_of_link_[l])] += I.toParent(X_BL_[l]);
    }
  I6_.resize(links);
  for (std::size_t b = 0; b < links; ++b) I6_[b] = inertia_[b].matrix();
  has_mimic_ = !model.mimicJoints().empty();
  X_PB_.resize(links);
  X_WB_.resize(links);
  v_.assign(links, Vector6d::Zero());
  a_ = f_ = c_bias_ = pA_ = U_ = F_body_ = v_;
  Ic_.resize(links);
  IA_.assign(links, Matrix6d::Zero());
  D_.assign(links, 1.0);
  u_.assign(links, 0.0);
  F_ext.assign(links, Vector6d::Zero());
  tau = g = c = qdd = zero_ = rhs_ = Eigen::VectorXd::Zero(n);
  tau_joint = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.joints().size()));
  tau_float = nu_dot = rhs_float_ = Eigen::VectorXd::Zero(n + 6);
  if (matrices) {
    DynamicsAccess::sizeMatrices(*this, false);
    DynamicsAccess::sizeMatrices(*this, true);
  }
}

const Eigen::VectorXd& inverseDynamics(const Model& model, DynamicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::checkSize(model, qdd.size(), "joint accelerations");
  DynamicsAccess::placeBodies(data, q);
  DynamicsAccess::rnea(data, qd, qdd, true, data.use_external, data.tau);
  return data.tau;
}

const Eigen::MatrixXd& massMatrix(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeBodies(data, q);
  DynamicsAccess::sizeMatrices(data, false);
  DynamicsAccess::crba(data, data.M);
  return data.M;
}

const Eigen::VectorXd& gravityTorques(const Model& model, DynamicsData& data,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeBodies(data, q);
  DynamicsAccess::rnea(data, data.zero_, data.zero_, true, false, data.g);
  return data.g;
}

const Eigen::VectorXd& coriolisTorques(const Model& model, DynamicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::placeBodies(data, q);
  DynamicsAccess::rnea(data, qd, data.zero_, false, false, data.c);
  return data.c;
}

const Eigen::VectorXd& forwardDynamics(const Model& model, DynamicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& tau) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::checkSize(model, tau.size(), "joint torques");
  DynamicsAccess::placeBodies(data, q);
  if (!data.has_mimic_) {
    DynamicsAccess::aba(data, qd, tau, data.qdd);
    return data.qdd;
  }
  // a mimic joint couples two joints of the tree: M qdd = tau - (C qd + g) in the independent values
  DynamicsAccess::rnea(data, qd, data.zero_, true, data.use_external, data.rhs_);
  data.rhs_ = tau - data.rhs_;
  DynamicsAccess::sizeMatrices(data, false);
  DynamicsAccess::crba(data, data.M);
  data.llt_.compute(data.M);
  data.qdd = data.rhs_;
  data.llt_.solveInPlace(data.qdd);
  return data.qdd;
}

double kineticEnergy(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::placeBodies(data, q);
  data.v_[static_cast<std::size_t>(data.root_)].setZero();
  double energy = 0.0;
  for (const DynamicsAccess::Step& s : data.steps_) {
    const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
    data.v_[i] = motionToChild(data.X_PB_[i], data.v_[p]) + s.S * (s.scale * qd[s.q_index]);
    energy += 0.5 * data.v_[i].dot(data.inertia_[i].apply(data.v_[i]));
  }
  return energy;
}

namespace {

// the mass and the first moment (kg, kg m) of every body together, in the world frame; the bodies placed
void massMoment(const std::vector<RigidInertia>& inertia, const std::vector<Pose>& X_WB,
                const std::vector<int>& body_of_link, double& mass, Eigen::Vector3d& moment) {
  mass = 0.0;
  moment.setZero();
  for (std::size_t b = 0; b < inertia.size(); ++b) {
    if (body_of_link[b] != static_cast<int>(b)) continue;  // not the top of a body
    mass += inertia[b].m;
    moment += inertia[b].m * X_WB[b].p + X_WB[b].R * inertia[b].h;
  }
}

}  // namespace

std::vector<BodyInertial> bodyInertials(const Model& model) {
  const DynamicsData data(model, false);  // the bodies' inertias only
  std::vector<BodyInertial> out;
  const auto add = [&](int link) {
    const RigidInertia& I = data.inertia_[static_cast<std::size_t>(link)];
    BodyInertial b;
    b.link = link;
    b.mass = I.m;
    b.com = I.m > 0 ? Eigen::Vector3d(I.h / I.m) : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d C = skewMatrix(b.com);
    b.I_com = I.I_o + I.m * C * C;
    out.push_back(b);
  };
  add(data.root_);
  for (const DynamicsAccess::Step& s : data.steps_) add(s.child);
  return out;
}

double potentialEnergy(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeBodies(data, q, true);
  double mass = 0.0;
  Eigen::Vector3d moment;
  massMoment(data.inertia_, data.X_WB_, data.body_of_link_, mass, moment);
  return -data.gravity_W.dot(moment);
}

Eigen::Vector3d centreOfMass(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeBodies(data, q, true);
  double mass = 0.0;
  Eigen::Vector3d moment;
  massMoment(data.inertia_, data.X_WB_, data.body_of_link_, mass, moment);
  return mass > 0.0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
}

}  // namespace robot
