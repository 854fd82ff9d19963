// The recursive algorithms of rigid-body dynamics (Featherstone, "Rigid Body Dynamics Algorithms", 2008) in the
// spatial conventions of robot/spatial.h: every link's quantities in its own frame, joints in traversal order.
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

  // the joint's value, rate and acceleration from those of its value of q
  static double value(const Step& s, const Eigen::Ref<const Eigen::VectorXd>& q) {
    return s.scale * q[s.q_index] + s.offset;
  }

  // every link in its parent (X_PL_) and in the world (X_WL) at q
  static void placeLinks(DynamicsData& d, const Eigen::Ref<const Eigen::VectorXd>& q) {
    d.X_WL[static_cast<std::size_t>(d.root_)] = d.X_WR;
    for (const Step& s : d.steps_) {
      Pose& X = d.X_PL_[static_cast<std::size_t>(s.child)];
      if (!s.movable) {
        X.R = s.A;
        X.p = s.p_PJ;
      } else if (s.prismatic) {
        X.R = s.A;
        X.p = s.p_PJ + value(s, q) * s.axis_P;
      } else {
        const double th = value(s, q);
        X.R = s.A + std::sin(th) * s.B + (1.0 - std::cos(th)) * s.C;
        X.p = s.p_PJ;
      }
      d.X_WL[static_cast<std::size_t>(s.child)] = d.X_WL[static_cast<std::size_t>(s.parent)] * X;
    }
  }

  // the root's spatial acceleration that stands for gravity: the world accelerating upwards
  static Vector6d rootAcceleration(const DynamicsData& d, bool gravity) {
    Vector6d a = Vector6d::Zero();
    if (gravity) a.head<3>() = -(d.X_WR.R.transpose() * d.gravity_W);
    return a;
  }

  // recursive Newton-Euler into `out`, the links already placed; qd and qdd may be the zero vector
  static void rnea(DynamicsData& d, const Eigen::Ref<const Eigen::VectorXd>& qd,
                   const Eigen::Ref<const Eigen::VectorXd>& qdd, bool gravity, bool external, Eigen::VectorXd& out) {
    const auto root = static_cast<std::size_t>(d.root_);
    d.v_[root].setZero();
    d.a_[root] = rootAcceleration(d, gravity);
    d.f_[root].setZero();
    for (const Step& s : d.steps_) {
      const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
      const Pose& X = d.X_PL_[i];
      d.v_[i] = motionToChild(X, d.v_[p]);
      d.a_[i] = motionToChild(X, d.a_[p]);
      if (s.movable) {
        const Vector6d vJ = s.S * (s.scale * qd[s.q_index]);
        d.v_[i] += vJ;
        d.a_[i] += s.S * (s.scale * qdd[s.q_index]) + crossMotion(d.v_[i], vJ);
      }
      const RigidInertia& I = d.inertia_[i];
      d.f_[i] = I.apply(d.a_[i]) + crossForce(d.v_[i], I.apply(d.v_[i]));
      if (external) d.f_[i] -= d.F_ext[i];
    }
    out.setZero();
    for (auto it = d.steps_.rbegin(); it != d.steps_.rend(); ++it) {
      const auto i = static_cast<std::size_t>(it->child), p = static_cast<std::size_t>(it->parent);
      if (it->movable) out[it->q_index] += it->scale * it->S.dot(d.f_[i]);
      d.f_[p] += forceToParent(d.X_PL_[i], d.f_[i]);
    }
  }

  // composite rigid bodies into d.M, the links already placed
  static void crba(DynamicsData& d) {
    for (std::size_t l = 0; l < d.Ic_.size(); ++l) d.Ic_[l] = d.inertia_[l];
    for (auto it = d.steps_.rbegin(); it != d.steps_.rend(); ++it)
      d.Ic_[static_cast<std::size_t>(it->parent)] += d.Ic_[static_cast<std::size_t>(it->child)].toParent(
          d.X_PL_[static_cast<std::size_t>(it->child)]);
    d.M.setZero();
    for (std::size_t si = 0; si < d.steps_.size(); ++si) {
      const Step& s = d.steps_[si];
      if (!s.movable) continue;
      Vector6d F = d.Ic_[static_cast<std::size_t>(s.child)].apply(s.S);
      for (int k = s.child;;) {
        const int sk = d.step_of_link_[static_cast<std::size_t>(k)];
        if (sk < 0) break;
        const Step& up = d.steps_[static_cast<std::size_t>(sk)];
        if (up.movable) {
          const double value = s.scale * up.scale * up.S.dot(F);
          if (static_cast<std::size_t>(sk) == si) {
            d.M(s.q_index, s.q_index) += value;
          } else {
            d.M(up.q_index, s.q_index) += value;
            d.M(s.q_index, up.q_index) += value;
          }
        }
        F = forceToParent(d.X_PL_[static_cast<std::size_t>(k)], F);
        k = up.parent;
      }
    }
  }

  // the articulated-body algorithm into d.qdd (models without mimic joints: one joint per value of q)
  static void aba(DynamicsData& d, const Eigen::Ref<const Eigen::VectorXd>& qd,
                  const Eigen::Ref<const Eigen::VectorXd>& tau) {
    const auto root = static_cast<std::size_t>(d.root_);
    d.v_[root].setZero();
    d.IA_[root] = d.inertia_[root].matrix();
    d.pA_[root].setZero();
    for (const Step& s : d.steps_) {
      const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
      d.v_[i] = motionToChild(d.X_PL_[i], d.v_[p]);
      d.c_bias_[i].setZero();
      if (s.movable) {
        const Vector6d vJ = s.S * qd[s.q_index];
        d.v_[i] += vJ;
        d.c_bias_[i] = crossMotion(d.v_[i], vJ);
      }
      const RigidInertia& I = d.inertia_[i];
      d.IA_[i] = I.matrix();
      d.pA_[i] = crossForce(d.v_[i], I.apply(d.v_[i]));
      if (d.use_external) d.pA_[i] -= d.F_ext[i];
    }
    for (auto it = d.steps_.rbegin(); it != d.steps_.rend(); ++it) {
      const auto i = static_cast<std::size_t>(it->child), p = static_cast<std::size_t>(it->parent);
      Matrix6d Ia = d.IA_[i];
      Vector6d pa = d.pA_[i] + d.IA_[i] * d.c_bias_[i];
      if (it->movable) {
        d.U_[i] = d.IA_[i] * it->S;
        d.D_[i] = it->S.dot(d.U_[i]);
        d.u_[i] = tau[it->q_index] - it->S.dot(d.pA_[i]);
        Ia.noalias() -= d.U_[i] * (d.U_[i].transpose() / d.D_[i]);
        pa = d.pA_[i] + Ia * d.c_bias_[i] + d.U_[i] * (d.u_[i] / d.D_[i]);
      }
      const Matrix6d X = motionToChildMatrix(d.X_PL_[i]);
      d.IA_[p].noalias() += X.transpose() * Ia * X;
      d.pA_[p] += forceToParent(d.X_PL_[i], pa);
    }
    d.a_[root] = rootAcceleration(d, true);
    for (const Step& s : d.steps_) {
      const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
      d.a_[i] = motionToChild(d.X_PL_[i], d.a_[p]) + d.c_bias_[i];
      if (s.movable) {
        const double qdd = (d.u_[i] - d.U_[i].dot(d.a_[i])) / d.D_[i];
        d.qdd[s.q_index] = qdd;
        d.a_[i] += s.S * qdd;
      }
    }
  }
};

DynamicsData::DynamicsData(const Model& model) {
  const std::size_t links = model.links().size();
  const auto n = static_cast<Eigen::Index>(model.dof());
  root_ = model.rootLink();
  step_of_link_.assign(links, -1);
  for (int ji : model.traversal()) {
    const Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    JointStep s;
    s.joint = ji;
    s.parent = j.parent_link;
    s.child = j.child_link;
    s.movable = j.movable();
    s.prismatic = j.type == JointType::Prismatic;
    s.q_index = j.q_index;
    s.scale = j.q_scale;
    s.offset = j.q_offset;
    const Eigen::Matrix3d K = skewMatrix(j.axis);
    s.A = j.X_PJ.R;
    s.B = j.X_PJ.R * K;
    s.C = j.X_PJ.R * K * K;
    s.p_PJ = j.X_PJ.p;
    s.axis_P = j.X_PJ.R * j.axis;
    s.S.setZero();
    if (s.prismatic)
      s.S.head<3>() = j.axis;
    else if (s.movable)
      s.S.tail<3>() = j.axis;
    step_of_link_[static_cast<std::size_t>(s.child)] = static_cast<int>(steps_.size());
    steps_.push_back(s);
  }
  inertia_.resize(links);
  for (std::size_t l = 0; l < links; ++l)
    if (const auto& in = model.links()[l].inertial)
      inertia_[l] = RigidInertia::fromCentre(in->mass, in->X_LI.p, in->X_LI.R * in->I_I * in->X_LI.R.transpose());
  has_mimic_ = !model.mimicJoints().empty();
  X_WL.resize(links);
  X_PL_.resize(links);
  v_.assign(links, Vector6d::Zero());
  a_ = f_ = c_bias_ = pA_ = U_ = v_;
  Ic_.resize(links);
  IA_.assign(links, Matrix6d::Zero());
  D_.assign(links, 1.0);
  u_.assign(links, 0.0);
  F_ext.assign(links, Vector6d::Zero());
  tau = g = c = qdd = zero_ = rhs_ = Eigen::VectorXd::Zero(n);
  M = Eigen::MatrixXd::Zero(n, n);
  llt_ = Eigen::LLT<Eigen::MatrixXd>(n);
}

const Eigen::VectorXd& inverseDynamics(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::checkSize(model, qdd.size(), "joint accelerations");
  DynamicsAccess::placeLinks(data, q);
  DynamicsAccess::rnea(data, qd, qdd, true, data.use_external, data.tau);
  return data.tau;
}

const Eigen::MatrixXd& massMatrix(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeLinks(data, q);
  DynamicsAccess::crba(data);
  return data.M;
}

const Eigen::VectorXd& gravityTorques(const Model& model, DynamicsData& data,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeLinks(data, q);
  DynamicsAccess::rnea(data, data.zero_, data.zero_, true, false, data.g);
  return data.g;
}

const Eigen::VectorXd& coriolisTorques(const Model& model, DynamicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::checkSize(model, qd.size(), "joint velocities");
  DynamicsAccess::placeLinks(data, q);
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
  DynamicsAccess::placeLinks(data, q);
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
  DynamicsAccess::placeLinks(data, q);
  const auto root = static_cast<std::size_t>(data.root_);
  data.v_[root].setZero();
  double energy = 0.0;
  for (const DynamicsAccess::Step& s : data.steps_) {
    const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
    data.v_[i] = motionToChild(data.X_PL_[i], data.v_[p]);
    if (s.movable) data.v_[i] += s.S * (s.scale * qd[s.q_index]);
    energy += 0.5 * data.v_[i].dot(data.inertia_[i].apply(data.v_[i]));
  }
  return energy;
}

double potentialEnergy(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeLinks(data, q);
  double energy = 0.0;
  for (std::size_t l = 0; l < data.X_WL.size(); ++l) {
    const RigidInertia& I = data.inertia_[l];
    energy -= data.gravity_W.dot(I.m * data.X_WL[l].p + data.X_WL[l].R * I.h);
  }
  return energy;
}

Eigen::Vector3d centreOfMass(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  DynamicsAccess::checkSize(model, q.size(), "joint values");
  DynamicsAccess::placeLinks(data, q);
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t l = 0; l < data.X_WL.size(); ++l) {
    const RigidInertia& I = data.inertia_[l];
    mass += I.m;
    moment += I.m * data.X_WL[l].p + data.X_WL[l].R * I.h;
  }
  return mass > 0.0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
}

}  // namespace robot
