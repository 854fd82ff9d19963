// Conversions between Eigen / robot::Pose and Bullet types. Bullet's quaternion is (x, y, z, w); Eigen's
// constructor takes (w, x, y, z). Needs float64 Bullet (BT_USE_DOUBLE_PRECISION).
#pragma once

#include <LinearMath/btTransform.h>

#include "robot/math/pose.h"

static_assert(sizeof(btScalar) == sizeof(double), "robosandbox needs float64 Bullet (BT_USE_DOUBLE_PRECISION)");

namespace sim {

/// Eigen vector to Bullet.
inline btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
/// Bullet vector to Eigen.
inline Eigen::Vector3d fromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
/// Eigen rotation matrix to Bullet.
inline btMatrix3x3 toBt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
}
/// Bullet rotation matrix to Eigen.
inline Eigen::Matrix3d fromBt(const btMatrix3x3& M) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = M[r][c];
  return R;
}
/// A rotation matrix as a Bullet quaternion (x, y, z, w).
inline btQuaternion toBtQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
/// Pose to Bullet transform.
inline btTransform toBt(const robot::Pose& X) { return btTransform(toBt(X.R), toBt(X.p)); }
/// Bullet transform to pose.
inline robot::Pose fromBt(const btTransform& T) { return robot::Pose{fromBt(T.getBasis()), fromBt(T.getOrigin())}; }

}  // namespace sim
