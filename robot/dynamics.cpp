// The recursive algorithms of rigid-body dynamics (Featherstone, "Rigid Body Dynamics Algorithms", 2008) in the
// spatial conventions of robot/spatial.h: every body's quantities in its own frame, movable joints in traversal
// order. Bodies are links welded by fixed joints (DynamicsData), so fixed joints cost nothing per call.
#include "robot/dynamics.h"

#include <cmath>
#include <string>

namespace robot {

struct DynamicsAccess {
  using Step = DynamicsData::JointStep;

  static void checkSize(const Model& model, Eigen::Index size, const char* what) {
    if (size != model.dof())
      throw ModelError("expected " + std::to_string(model.dof()) + " " + what + ", got " + std::to_string(size));
  }

  // every body in its parent body (X_PB_) and, with `world`, in the world (X_WB_) at q
  static void placeBodies(DynamicsData& d, const Eigen::Ref<const Eigen::VectorXd>& q, bool world = false) {
    d.X_WB_[static_cast<std::size_t>(d.root_)] = d.X_WR;
    for (const Step& s : d.steps_) {
      Pose& X = d.X_PB_[static_cast<std::size_t>(s.child)];
      const double th = s.scale * q[s.q_index] + s.offset;
      if (s.prismatic) {
        X.R = s.A;
        X.p = s.p_PJ + th * s.axis_P;
      } else {
        X.R = s.A + std::sin(th) * s.B + (1.0 - std::cos(th)) * s.C;
        X.p = s.p_PJ;
      }
      if (world) d.X_WB_[static_cast<std::size_t>(s.child)] = d.X_WB_[static_cast<std::size_t>(s.parent)] * X;
    }
  }

  // the root's spatial acceleration that stands for gravity: the world accelerating upwards
  static Vector6d rootAcceleration(const DynamicsData& d, bool gravity) {
    Vector6d a = Vector6d::Zero();
    if (gravity) a.head<3>() = -(d.X_WR.R.transpose() * d.gravity_W);
    return a;
  }

  // the external wrenches on the links gathered on their bodies (F_body_), when they are used
  static void gatherExternal(DynamicsData& d) {
    for (Vector6d& F : d.F_body_) F.setZero();
    for (std::size_t l = 0; l < d.F_ext.size(); ++l)
      d.F_body_[static_cast<std::size_t>(d.body_of_link_[l])] += forceToParent(d.X_BL_[l], d.F_ext[l]);
  }

  // recursive Newton-Euler into `out`, the bodies already placed; qd and qdd may be the zero vector
  static void rnea(DynamicsData& d, const Eigen::Ref<const Eigen::VectorXd>& qd,
                   const Eigen::Ref<const Eigen::VectorXd>& qdd, bool gravity, bool external, Eigen::VectorXd& out) {
    if (external) gatherExternal(d);
    const auto root = static_cast<std::size_t>(d.root_);
    d.v_[root].setZero();
    d.a_[root] = rootAcceleration(d, gravity);
    d.f_[root].setZero();
    for (const Step& s : d.steps_) {
      const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
      const Pose& X = d.X_PB_[i];
      const Vector6d vJ = s.S * (s.scale * qd[s.q_index]);
      d.v_[i] = motionToChild(X, d.v_[p]) + vJ;
      d.a_[i] = motionToChild(X, d.a_[p]) + s.S * (s.scale * qdd[s.q_index]) + crossMotion(d.v_[i], vJ);
      const RigidInertia& I = d.inertia_[i];
      d.f_[i] = I.apply(d.a_[i]) + crossForce(d.v_[i], I.apply(d.v_[i]));
      if (external) d.f_[i] -= d.F_body_[i];
    }
    out.setZero();
    for (auto it = d.steps_.rbegin(); it != d.steps_.rend(); ++it) {
      const auto i = static_cast<std::size_t>(it->child), p = static_cast<std::size_t>(it->parent);
      const double tau = it->dotS(d.f_[i]);
      d.tau_joint[it->joint] = tau;
      out[it->q_index] += it->scale * tau;
      d.f_[p] += forceToParent(d.X_PB_[i], d.f_[i]);
    }
  }

  // composite rigid bodies into d.M, the bodies already placed
  static void crba(DynamicsData& d) {
    for (std::size_t b = 0; b < d.Ic_.size(); ++b) d.Ic_[b] = d.inertia_[b];
    for (auto it = d.steps_.rbegin(); it != d.steps_.rend(); ++it)
      d.Ic_[static_cast<std::size_t>(it->parent)] +=
          d.Ic_[static_cast<std::size_t>(it->child)].toParent(d.X_PB_[static_cast<std::size_t>(it->child)]);
    d.M.setZero();
    for (std::size_t si = 0; si < d.steps_.size(); ++si) {
      const Step& s = d.steps_[si];
      Vector6d F = d.Ic_[static_cast<std::size_t>(s.child)].apply(s.S);
      d.M(s.q_index, s.q_index) += s.scale * s.scale * s.dotS(F);
      // up the tree: the joints between this body and the root, each in its own child body's frame
      for (int k = s.child;;) {
        F = forceToParent(d.X_PB_[static_cast<std::size_t>(k)], F);
        k = d.steps_[static_cast<std::size_t>(d.step_of_body_[static_cast<std::size_t>(k)])].parent;
        const int sk = d.step_of_body_[static_cast<std::size_t>(k)];
        if (sk < 0) break;
        const Step& up = d.steps_[static_cast<std::size_t>(sk)];
        const double value = s.scale * up.scale * up.dotS(F);
        d.M(up.q_index, s.q_index) += value;
        d.M(s.q_index, up.q_index) += value;
      }
    }
  }

  // the articulated-body algorithm into d.qdd (models without mimic joints: one joint per value of q)
  static void aba(DynamicsData& d, const Eigen::Ref<const Eigen::VectorXd>& qd,
                  const Eigen::Ref<const Eigen::VectorXd>& tau) {
    const bool external = d.use_external;
    if (external) gatherExternal(d);
    const auto root = static_cast<std::size_t>(d.root_);
    d.v_[root].setZero();
    d.IA_[root].setZero();  // the root is welded: what it gathers is not used
    d.pA_[root].setZero();
    for (const Step& s : d.steps_) {
      const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
      const Vector6d vJ = s.S * qd[s.q_index];
      d.v_[i] = motionToChild(d.X_PB_[i], d.v_[p]) + vJ;
      d.c_bias_[i] = crossMotion(d.v_[i], vJ);
      d.IA_[i] = d.I6_[i];
      d.pA_[i] = crossForce(d.v_[i], d.inertia_[i].apply(d.v_[i]));
      if (external) d.pA_[i] -= d.F_body_[i];
    }
    for (auto it = d.steps_.rbegin(); it != d.steps_.rend(); ++it) {
      const Step& s = *it;
      const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
      d.U_[i] = s.timesS(d.IA_[i]);
      d.D_[i] = s.dotS(d.U_[i]);
      d.u_[i] = tau[s.q_index] - s.dotS(d.pA_[i]);
      const Vector6d U_over_D = d.U_[i] / d.D_[i];
      d.IA_[i].noalias() -= d.U_[i] * U_over_D.transpose();
      const Vector6d pa = d.pA_[i] + d.IA_[i] * d.c_bias_[i] + U_over_D * d.u_[i];
      d.IA_[p] += inertiaToParent(d.X_PB_[i], d.IA_[i]);
      d.pA_[p] += forceToParent(d.X_PB_[i], pa);
    }
    d.a_[root] = rootAcceleration(d, true);
    for (const Step& s : d.steps_) {
      const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
      d.a_[i] = motionToChild(d.X_PB_[i], d.a_[p]) + d.c_bias_[i];
      const double qdd = (d.u_[i] - d.U_[i].dot(d.a_[i])) / d.D_[i];
      d.qdd[s.q_index] = qdd;
      d.a_[i] += s.S * qdd;
    }
  }
};

DynamicsData::DynamicsData(const Model& model) {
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
  M = Eigen::MatrixXd::Zero(n, n);
  llt_ = Eigen::LLT<Eigen::MatrixXd>(n);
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
  DynamicsAccess::crba(data);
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
    DynamicsAccess::aba(data, qd, tau);
    return data.qdd;
  }
  // a mimic joint couples two joints of the tree: M qdd = tau - (C qd + g) in the independent values
  DynamicsAccess::rnea(data, qd, data.zero_, true, data.use_external, data.rhs_);
  data.rhs_ = tau - data.rhs_;
  DynamicsAccess::crba(data);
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
  const DynamicsData data(model);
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
