// Spatial algebra in the README's conventions: twists [v; w] (the velocity of the frame's origin, then the
// angular velocity), wrenches [f; n] (the force, then the moment about the frame's origin), both expressed in the
// frame they are named for; X_PC is frame C in frame P.
#pragma once

#include <Eigen/Core>

#include "robot/math/pose.h"

namespace robot {

/// A twist [v; w] or a spatial acceleration: m/s and rad/s (or their rates), in one frame.
using Vector6d = Eigen::Matrix<double, 6, 1>;
/// A spatial inertia or transform acting on [v; w].
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// The cross-product matrix of a: skew(a) b = a x b.
inline Eigen::Matrix3d skewMatrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

/// A twist of P's frame moved to C's frame: X_PC = (R, p), V_P at P's origin in P -> V at C's origin in C.
inline Vector6d motionToChild(const Pose& X_PC, const Vector6d& V_P) {
  Vector6d out;
  out.tail<3>() = X_PC.R.transpose() * V_P.tail<3>();
  out.head<3>() = X_PC.R.transpose() * (V_P.head<3>() - X_PC.p.cross(V_P.tail<3>()));
  return out;
}

/// A wrench at C's origin in C moved to P's origin in P.
inline Vector6d forceToParent(const Pose& X_PC, const Vector6d& F_C) {
  Vector6d out;
  out.head<3>() = X_PC.R * F_C.head<3>();
  out.tail<3>() = X_PC.R * F_C.tail<3>() + X_PC.p.cross(out.head<3>());
  return out;
}

/// The motion cross product V x M of two twists in one frame (the rate of M carried by a frame moving with V).
inline Vector6d crossMotion(const Vector6d& V, const Vector6d& M) {
  Vector6d out;
  out.head<3>() = V.tail<3>().cross(M.head<3>()) + V.head<3>().cross(M.tail<3>());
  out.tail<3>() = V.tail<3>().cross(M.tail<3>());
  return out;
}

/// The force cross product V x* F of a twist and a wrench in one frame.
inline Vector6d crossForce(const Vector6d& V, const Vector6d& F) {
  Vector6d out;
  out.head<3>() = V.tail<3>().cross(F.head<3>());
  out.tail<3>() = V.tail<3>().cross(F.tail<3>()) + V.head<3>().cross(F.head<3>());
  return out;
}

/// The 6x6 matrix of motionToChild(X_PC, .); its transpose is that of forceToParent(X_PC, .).
inline Matrix6d motionToChildMatrix(const Pose& X_PC) {
  Matrix6d X = Matrix6d::Zero();
  const Eigen::Matrix3d Rt = X_PC.R.transpose();
  X.topLeftCorner<3, 3>() = Rt;
  X.topRightCorner<3, 3>() = -Rt * skewMatrix(X_PC.p);
  X.bottomRightCorner<3, 3>() = Rt;
  return X;
}

/// A skew(p), in 18 products.
inline Eigen::Matrix3d timesSkew(const Eigen::Matrix3d& A, const Eigen::Vector3d& p) {
  Eigen::Matrix3d out;
  out.col(0) = A.col(1) * p.z() - A.col(2) * p.y();
  out.col(1) = A.col(2) * p.x() - A.col(0) * p.z();
  out.col(2) = A.col(0) * p.y() - A.col(1) * p.x();
  return out;
}

/// skew(p) A, in 18 products.
inline Eigen::Matrix3d skewTimes(const Eigen::Vector3d& p, const Eigen::Matrix3d& A) {
  Eigen::Matrix3d out;
  out.row(0) = A.row(2) * p.y() - A.row(1) * p.z();
  out.row(1) = A.row(0) * p.z() - A.row(2) * p.x();
  out.row(2) = A.row(1) * p.x() - A.row(0) * p.y();
  return out;
}

/// R S R^T of a symmetric S, its lower triangle computed and mirrored.
inline Eigen::Matrix3d rotateSymmetric(const Eigen::Matrix3d& R, const Eigen::Matrix3d& S) {
  const Eigen::Matrix3d T = R * S;
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j) out(i, j) = out(j, i) = T.row(i).dot(R.row(j));
  return out;
}

/// A (possibly articulated) spatial inertia I_C about C's origin in C, symmetric, seen from P: X^T I_C X with X
/// the matrix of motionToChild(X_PC, .), in 3x3 blocks (a fraction of the 6x6 products).
inline Matrix6d inertiaToParent(const Pose& X_PC, const Matrix6d& I_C) {
  const Eigen::Matrix3d& R = X_PC.R;
  const Eigen::Vector3d& p = X_PC.p;
  const Eigen::Matrix3d A = rotateSymmetric(R, I_C.topLeftCorner<3, 3>());
  const Eigen::Matrix3d B = R * I_C.topRightCorner<3, 3>() * R.transpose();
  const Eigen::Matrix3d C = rotateSymmetric(R, I_C.bottomRightCorner<3, 3>());
  // [[1, 0], [P, 1]] [[A, B], [B^T, C]] [[1, -P], [0, 1]] with P = skew(p)
  const Eigen::Matrix3d PA_Bt = skewTimes(p, A) + B.transpose();
  Matrix6d out;
  out.topLeftCorner<3, 3>() = A;
  out.topRightCorner<3, 3>() = B - timesSkew(A, p);
  out.bottomLeftCorner<3, 3>() = PA_Bt;
  out.bottomRightCorner<3, 3>() = C + skewTimes(p, B) - timesSkew(PA_Bt, p);
  return out;
}

/// The inertia of a rigid body about a frame's origin, in that frame: mass m (kg), first moment h = m c (kg m,
/// c the centre of mass), rotational inertia about the origin (kg m^2). Sums of bodies in one frame add.
struct RigidInertia {
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_o = Eigen::Matrix3d::Zero();

  /// The inertia of a body of mass m whose centre of mass is at c, with rotational inertia I_c about it.
  static RigidInertia fromCentre(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c) {
    const Eigen::Matrix3d C = skewMatrix(c);
    return {m, m * c, I_c - m * C * C};
  }
  /// The momentum [m v - h x w; h x v + I_o w] of the body moving with twist V.
  Vector6d apply(const Vector6d& V) const {
    Vector6d out;
    out.head<3>() = m * V.head<3>() - h.cross(V.tail<3>());
    out.tail<3>() = h.cross(V.head<3>()) + I_o * V.tail<3>();
    return out;
  }
  /// The same body seen from P, given X_PC with the inertia in C.
  RigidInertia toParent(const Pose& X_PC) const {
    const Eigen::Vector3d Rh = X_PC.R * h;
    const Eigen::Matrix3d P = skewMatrix(X_PC.p), H = skewMatrix(Rh);
    return {m, Rh + m * X_PC.p, X_PC.R * I_o * X_PC.R.transpose() - m * P * P - P * H - H * P};
  }
  /// The 6x6 matrix of apply().
  Matrix6d matrix() const {
    Matrix6d M;
    const Eigen::Matrix3d H = skewMatrix(h);
    M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    M.topRightCorner<3, 3>() = -H;
    M.bottomLeftCorner<3, 3>() = H;
    M.bottomRightCorner<3, 3>() = I_o;
    return M;
  }
  RigidInertia& operator+=(const RigidInertia& o) {
    m += o.m;
    h += o.h;
    I_o += o.I_o;
    return *this;
  }
};

}  // namespace robot
