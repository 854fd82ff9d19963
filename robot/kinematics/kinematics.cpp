#include "robot/kinematics/kinematics.h"

#include "robot/math/sin_cos.h"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>
#include <limits>

namespace robot {
namespace {

// Entries of a joint's origin rotation or axis within this of 0 or +-1 count as exactly 0 or +-1: quarter turns
// written as rpy come out of cos(pi/2) as 6e-17 and its products; dropping such an entry moves a frame by less
// than 1e-15.
constexpr double kExact = 4 * std::numeric_limits<double>::epsilon();

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d K;
  K << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return K;
}

// The index m with v = sign e_m (sign +-1, the other entries zero, all to kExact), or -1.
int unitIndex(const Eigen::Vector3d& v, double& sign) {
  for (int m = 0; m < 3; ++m)
    if (std::abs(std::abs(v[m]) - 1.0) <= kExact && std::abs(v[(m + 1) % 3]) <= kExact &&
        std::abs(v[(m + 2) % 3]) <= kExact) {
      sign = v[m] > 0 ? 1.0 : -1.0;
      return m;
    }
  return -1;
}

// Writes a pose from its origin and the columns of its rotation, evaluated before the first write.
inline void setPose(Pose& X, const Eigen::Vector3d& p, const Eigen::Vector3d& c0, const Eigen::Vector3d& c1,
                    const Eigen::Vector3d& c2) {
  X.p = p;
  X.R.col(0) = c0;
  X.R.col(1) = c1;
  X.R.col(2) = c2;
}

}  // namespace

KinematicsData::KinematicsData(const Model& model) : X_WL(model.links().size()), root_(model.rootLink()) {
  steps_.reserve(model.traversal().size());
  for (int ji : model.traversal()) {
    const Joint& j = model.joints()[ji];
    const Eigen::Matrix3d& R = j.X_PJ.R;
    const bool revolute = j.type == JointType::Revolute || j.type == JointType::Continuous;
    Step s;
    s.parent = j.parent_link;
    s.child = j.child_link;
    s.t = j.X_PJ.p;
    // the child column that stays a signed parent column: a revolute joint's axis, or any for the others
    const bool unrotated = (R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= kExact;
    double axis_sign = 1.0;
    int k = -1, m = -1;
    if (j.type == JointType::Floating) {
      s.kind = Kind::Free;
      s.rotation = static_cast<int>(rotations_.size());
      rotations_.push_back(Rotation{R, R, Eigen::Matrix3d::Zero()});
      motions_.push_back(Motion{static_cast<int>(steps_.size()), j.q_index, 1.0, 0.0, MotionKind::Floating, j.X_PJ.p,
                                Eigen::Vector3d::Zero()});
      steps_.push_back(s);
      continue;
    }
    if (revolute) {
      k = unitIndex(j.axis, axis_sign);
      if (k >= 0) m = unitIndex(R.col(k), s.sigma);
    } else if (!unrotated) {
      for (int c = 0; c < 3 && m < 0; ++c) {
        k = c;
        m = unitIndex(R.col(c), s.sigma);
      }
    }
    if (m >= 0) {
      s.kind = Kind::Planar;
      s.k = static_cast<unsigned char>(k);
      s.a = static_cast<unsigned char>((k + 1) % 3);
      s.b = static_cast<unsigned char>((k + 2) % 3);
      s.m = static_cast<unsigned char>(m);
      s.i = static_cast<unsigned char>((m + 1) % 3);
      s.j = static_cast<unsigned char>((m + 2) % 3);
      // R_PC = R_PJ R_k(axis_sign q): columns a and b turn in their plane, c = cos q, s = sin q
      // R_PC(r, a) = c R(r, a) + axis_sign s R(r, b),  R_PC(r, b) = c R(r, b) - axis_sign s R(r, a)
      s.G << R(s.i, s.a), R(s.j, s.a), R(s.i, s.b), R(s.j, s.b);
      s.H << R(s.i, s.b), R(s.j, s.b), -R(s.i, s.a), -R(s.j, s.a);
      s.H *= revolute ? axis_sign : 0.0;
    } else if (revolute || !unrotated) {
      s.kind = revolute ? Kind::Revolute : Kind::Rotated;
      s.rotation = static_cast<int>(rotations_.size());
      const Eigen::Matrix3d K = skew(j.axis);
      rotations_.push_back(Rotation{R, R * K, R * K * K});
    }
    if (j.movable())
      motions_.push_back(Motion{static_cast<int>(steps_.size()), j.q_index, j.q_scale, j.q_offset,
                                j.type == JointType::Prismatic ? MotionKind::Prismatic : MotionKind::Revolute,
                                j.X_PJ.p, R * j.axis});
    steps_.push_back(s);
  }
}

void forwardKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data) {
  if (q.size() != model.dof())
    throw ModelError("expected " + std::to_string(model.dof()) + " joint values, got " + std::to_string(q.size()));
  assert(data.X_WL.size() == model.links().size() && "KinematicsData built for another model");
  using Kind = KinematicsData::Kind;

  // the joint values first, so that the chain below is arithmetic only
  for (const KinematicsData::Motion& mo : data.motions_) {
    KinematicsData::Step& s = data.steps_[mo.step];
    if (mo.kind == KinematicsData::MotionKind::Floating) {
      KinematicsData::Rotation& r = data.rotations_[s.rotation];
      const Eigen::Quaterniond quat(q[mo.q_index + 3], q[mo.q_index + 4], q[mo.q_index + 5], q[mo.q_index + 6]);
      s.t = mo.p_PJ + r.A * q.segment<3>(mo.q_index);
      r.B.noalias() = r.A * quat.normalized().toRotationMatrix();
      continue;
    }
    const double qi = mo.scale * q[mo.q_index] + mo.offset;
    if (mo.kind == KinematicsData::MotionKind::Prismatic)
      s.t = mo.p_PJ + qi * mo.axis_P;
    else
      sinCos(qi, s.sin_q, s.cos_q);
  }

  // Every pose is written and read a column at a time (16 + 8 bytes, as Eigen moves a Vector3d), and each step
  // reads its parent before it writes the child, so that the loads are served by store forwarding and the
  // compiler need not reload after a store that might alias the parent.
  setPose(data.X_WL[data.root_], data.X_WR.p, data.X_WR.R.col(0), data.X_WR.R.col(1), data.X_WR.R.col(2));
  for (const KinematicsData::Step& s : data.steps_) {
    const Pose& X_WP = data.X_WL[s.parent];
    Pose& X_WC = data.X_WL[s.child];
    // the joint origin (moved along a prismatic axis), then the rotation about or of the joint frame
    const Eigen::Vector3d p = X_WP.R * s.t + X_WP.p;
    switch (s.kind) {
      case Kind::Same: setPose(X_WC, p, X_WP.R.col(0), X_WP.R.col(1), X_WP.R.col(2)); break;
      case Kind::Planar: {
        const Eigen::Vector3d P_m = X_WP.R.col(s.m), P_i = X_WP.R.col(s.i), P_j = X_WP.R.col(s.j);
        const Eigen::Vector4d g = s.cos_q * s.G + s.sin_q * s.H;
        X_WC.p = p;
        X_WC.R.col(s.k) = s.sigma * P_m;
        X_WC.R.col(s.a) = g[0] * P_i + g[1] * P_j;
        X_WC.R.col(s.b) = g[2] * P_i + g[3] * P_j;
        break;
      }
      case Kind::Rotated: {
        const Eigen::Matrix3d& A = data.rotations_[s.rotation].A;
        setPose(X_WC, p, X_WP.R * A.col(0), X_WP.R * A.col(1), X_WP.R * A.col(2));
        break;
      }
      case Kind::Revolute: {
        const KinematicsData::Rotation& r = data.rotations_[s.rotation];
        const Eigen::Matrix3d R_PC = r.A + s.sin_q * r.B + (1.0 - s.cos_q) * r.C;
        setPose(X_WC, p, X_WP.R * R_PC.col(0), X_WP.R * R_PC.col(1), X_WP.R * R_PC.col(2));
        break;
      }
      case Kind::Free: {
        const Eigen::Matrix3d& B = data.rotations_[s.rotation].B;
        setPose(X_WC, p, X_WP.R * B.col(0), X_WP.R * B.col(1), X_WP.R * B.col(2));
        break;
      }
    }
  }
}

std::vector<Pose> computeLinkPoses(const Model& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, q, data);
  return data.X_WL;
}

}  // namespace robot
