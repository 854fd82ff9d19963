// Rigid transforms and rotations on Eigen, shared by the analytic model and the simulator.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace robot {

/// A rigid transform X_AB: the pose of frame B measured in frame A.
/// R maps coordinates expressed in B to coordinates expressed in A; p is the origin of B in A, in metres.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< rotation R_AB
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< translation p_AB, metres

  /// The identity transform.
  static Pose identity() { return Pose{}; }
  /// A pose from a (not necessarily unit) quaternion, Eigen order (w, x, y, z), and a translation in metres.
  static Pose fromQuaternion(const Eigen::Quaterniond& q, const Eigen::Vector3d& p);
  /// A pose from URDF roll-pitch-yaw angles (radians, R = Rz(yaw) Ry(pitch) Rx(roll)) and a translation.
  static Pose fromRpy(const Eigen::Vector3d& rpy, const Eigen::Vector3d& p);
  /// A pure translation, metres.
  static Pose translation(const Eigen::Vector3d& p);

  /// Composition X_AC = X_AB * X_BC.
  Pose operator*(const Pose& X_BC) const { return Pose{R * X_BC.R, R * X_BC.p + p}; }
  /// Maps a point p_B expressed in B to A: p_A = R p_B + p.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_B) const { return R * p_B + p; }
  /// The inverse transform X_BA.
  Pose inverse() const { return Pose{R.transpose(), -(R.transpose() * p)}; }
  /// The rotation as a unit quaternion in the canonical hemisphere (w >= 0; if w == 0, the first
  /// non-zero of x, y, z is positive), so that printed poses are unique.
  Eigen::Quaterniond quaternion() const;
  /// The homogeneous 4x4 matrix [R p; 0 1].
  Eigen::Matrix4d matrix() const;
};

/// URDF roll-pitch-yaw (radians) to a rotation matrix: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);
/// The roll-pitch-yaw angles (radians) of a rotation matrix; pitch in [-pi/2, pi/2].
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R);
/// The rotation by `angle` radians about the unit vector `axis` (Rodrigues' formula).
Eigen::Matrix3d rotationAboutAxis(const Eigen::Vector3d& axis, double angle);
/// The canonical-hemisphere form of a quaternion (see Pose::quaternion), normalised.
Eigen::Quaterniond canonicalQuaternion(Eigen::Quaterniond q);

/// Euclidean distance between the origins of two poses, metres.
double translationDistance(const Pose& a, const Pose& b);
/// The geodesic angle between the rotations of two poses, radians in [0, pi].
double rotationDistance(const Pose& a, const Pose& b);

/// Formats one number with six significant digits (printf %g); magnitudes below 1e-9 print as 0.
std::string formatNumber(double v);

/// A joint vector as "[a, b, c]": formatNumber for each value, NaN (no position target) as "-".
std::string formatQpos(const Eigen::VectorXd& q);
/// Formats one number with three significant digits (printf %.3g), small magnitudes kept ("2.5e-13").
std::string formatShort(double v);
/// Formats a pose as `Pose([x, y, z], [w, x, y, z])` with formatNumber for each value.
std::string formatPose(const Pose& X);

}  // namespace robot
