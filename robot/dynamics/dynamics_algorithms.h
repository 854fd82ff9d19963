// The recursive algorithms of rigid-body dynamics (Featherstone, "Rigid Body Dynamics Algorithms", 2008) in the
// spatial conventions of robot/math/spatial.h: every body's quantities in its own frame, movable joints in traversal
// order. Bodies are links welded by fixed joints (DynamicsData), so fixed joints cost nothing per call. Private to
// robot/: the .cpp files of the dynamics include it, nothing else does.
#pragma once

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

#include "robot/dynamics/dynamics.h"

namespace robot {

struct DynamicsAccess {
  using Step = DynamicsData::JointStep;

  static void checkSize(const Model& model, Eigen::Index size, const char* what) {
    if (size != model.dof())
      throw ModelError("expected " + std::to_string(model.dof()) + " " + what + ", got " + std::to_string(size));
  }

  // sizes the mass matrix and its factorisation (`floating`: those of the floating base) unless they are already
  static void sizeMatrices(DynamicsData& d, bool floating) {
    const Eigen::Index n = d.tau.size() + (floating ? 6 : 0);
    Eigen::MatrixXd& M = floating ? d.M_float : d.M;
    if (M.rows() == n) return;
    M = Eigen::MatrixXd::Zero(n, n);
    // sized by a first factorisation: Eigen's LLT(n) leaves its status unset, which a copy then reads
    (floating ? d.llt_float_ : d.llt_).compute(Eigen::MatrixXd::Identity(n, n));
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

  // recursive Newton-Euler into `out` (indexed from `offset`), the bodies already placed; qd and qdd may be the
  // zero vector. With `floating`, the root moves with twist V_R and acceleration A_R (root frame) and f_[root]
  // ends as the wrench on it; otherwise it is welded and they are not read.
  static void rnea(DynamicsData& d, const Eigen::Ref<const Eigen::VectorXd>& qd,
                   const Eigen::Ref<const Eigen::VectorXd>& qdd, bool gravity, bool external,
                   Eigen::Ref<Eigen::VectorXd> out, bool floating = false, const Vector6d& V_R = Vector6d::Zero(),
                   const Vector6d& A_R = Vector6d::Zero()) {
    if (external) gatherExternal(d);
    const auto root = static_cast<std::size_t>(d.root_);
    d.v_[root] = floating ? V_R : Vector6d::Zero();
    d.a_[root] = rootAcceleration(d, gravity);
    d.f_[root].setZero();
    if (floating) {
      d.a_[root] += A_R;
      const RigidInertia& I = d.inertia_[root];
      d.f_[root] = I.apply(d.a_[root]) + crossForce(d.v_[root], I.apply(d.v_[root]));
      if (external) d.f_[root] -= d.F_body_[root];
    }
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

  // each body's composite inertia (its own and its descendants') into Ic_, the bodies already placed
  static void composite(DynamicsData& d) {
    for (std::size_t b = 0; b < d.Ic_.size(); ++b) d.Ic_[b] = d.inertia_[b];
    for (auto it = d.steps_.rbegin(); it != d.steps_.rend(); ++it)
      d.Ic_[static_cast<std::size_t>(it->parent)] +=
          d.Ic_[static_cast<std::size_t>(it->child)].toParent(d.X_PB_[static_cast<std::size_t>(it->child)]);
  }

  // the inertia each independent joint moves with every other joint locked, S^T Ic S, into out (q order)
  static void jointInertias(const Model& model, DynamicsData& d, Eigen::VectorXd& out) {
    composite(d);
    out.setZero(model.dof());
    for (const Step& s : d.steps_)
      if (!model.joints()[static_cast<std::size_t>(s.joint)].mimics())
        out[s.q_index] = s.dotS(d.Ic_[static_cast<std::size_t>(s.child)].apply(s.S));
  }

  // the same per joint (index into Model::joints(); 0 for a fixed joint), mimic joints too, each moving its own
  // subtree
  static void eachJointInertia(const Model& model, DynamicsData& d, Eigen::VectorXd& out) {
    composite(d);
    out.setZero(static_cast<Eigen::Index>(model.joints().size()));
    for (const Step& s : d.steps_) out[s.joint] = s.dotS(d.Ic_[static_cast<std::size_t>(s.child)].apply(s.S));
  }

  // composite rigid bodies into M, the bodies already placed: the joints' block from row and column `offset`;
  // with offset 6, a floating root's block and its coupling with the joints in the first six
  static void crba(DynamicsData& d, Eigen::Ref<Eigen::MatrixXd> M, int offset = 0) {
    composite(d);
    M.setZero();
    const bool floating = offset == 6;
    if (floating) M.topLeftCorner<6, 6>() = d.Ic_[static_cast<std::size_t>(d.root_)].matrix();
    for (std::size_t si = 0; si < d.steps_.size(); ++si) {
      const Step& s = d.steps_[si];
      const int qs = offset + s.q_index;
      Vector6d F = d.Ic_[static_cast<std::size_t>(s.child)].apply(s.S);
      M(qs, qs) += s.scale * s.scale * s.dotS(F);
      // up the tree: the joints between this body and the root, each in its own child body's frame
      for (int k = s.child;;) {
        F = forceToParent(d.X_PB_[static_cast<std::size_t>(k)], F);
        k = d.steps_[static_cast<std::size_t>(d.step_of_body_[static_cast<std::size_t>(k)])].parent;
        const int sk = d.step_of_body_[static_cast<std::size_t>(k)];
        if (sk < 0) {  // F is now in the root's frame
          if (floating) {
            M.block<6, 1>(0, qs) += s.scale * F;
            M.block<1, 6>(qs, 0) += s.scale * F.transpose();
          }
          break;
        }
        const Step& up = d.steps_[static_cast<std::size_t>(sk)];
        const double value = s.scale * up.scale * up.dotS(F);
        M(offset + up.q_index, qs) += value;
        M(qs, offset + up.q_index) += value;
      }
    }
  }

  // the articulated-body algorithm into qdd (models without mimic joints: one joint per value of q). With
  // `floating`, the root moves freely with twist V_R (no wrench on it but the external ones) and its
  // acceleration goes into A_R; otherwise it is welded.
  static void aba(DynamicsData& d, const Eigen::Ref<const Eigen::VectorXd>& qd,
                  const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> qdd,
                  bool floating = false, const Vector6d& V_R = Vector6d::Zero(), Vector6d* A_R = nullptr) {
    const bool external = d.use_external;
    if (external) gatherExternal(d);
    const auto root = static_cast<std::size_t>(d.root_);
    d.v_[root].setZero();
    d.IA_[root].setZero();  // a welded root: what it gathers is not used
    d.pA_[root].setZero();
    if (floating) {
      d.v_[root] = V_R;
      d.IA_[root] = d.I6_[root];
      d.pA_[root] = crossForce(V_R, d.inertia_[root].apply(V_R));
      if (external) d.pA_[root] -= d.F_body_[root];
    }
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
    // accelerations with gravity's share: the world accelerating upwards (for a free root, what balances its
    // articulated inertia; its own acceleration is that less gravity's share)
    d.a_[root] = rootAcceleration(d, true);
    if (floating) {
      const Vector6d a_shifted = -Eigen::LDLT<Matrix6d>(d.IA_[root]).solve(d.pA_[root]);
      *A_R = a_shifted - d.a_[root];
      d.a_[root] = a_shifted;
    }
    for (const Step& s : d.steps_) {
      const auto i = static_cast<std::size_t>(s.child), p = static_cast<std::size_t>(s.parent);
      d.a_[i] = motionToChild(d.X_PB_[i], d.a_[p]) + d.c_bias_[i];
      const double acc = (d.u_[i] - d.U_[i].dot(d.a_[i])) / d.D_[i];
      qdd[s.q_index] = acc;
      d.a_[i] += s.S * acc;
    }
  }
};


}  // namespace robot
