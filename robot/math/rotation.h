// Rotations of 3-D space in every form the sandbox prints: rotation matrices, skew matrices [w], exponential
// coordinates (the exponential map of so(3) and its inverse), axis-angle and unit quaternions (w, x, y, z),
// with composition, inversion, normalisation, interpolation and distances. Angles are radians throughout.
//
// The double cover, made explicit: a unit quaternion r = (cos(t/2), sin(t/2) n), t in [0, 2 pi], and -r give
// the same rotation. expCoordsOf(r) = t n and expCoordsOf(-r) = (t - 2 pi) n: they lie on the same axis, 2 pi
// apart. canonicalExpCoords picks the representative with angle in [0, pi].
#pragma once

#include <Eigen/Geometry>

namespace robot {

/// A rotation by `angle` radians about the unit vector `axis`, right-handed.
struct AxisAngle {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit axis (any unit vector when angle is 0)
  double angle = 0.0;                               ///< radians
};

/// The skew-symmetric matrix [w] of w, so that [w] v = w x v.
Eigen::Matrix3d skew(const Eigen::Vector3d& w);
/// The vector w of the skew-symmetric part of S: unskew(skew(w)) = w.
Eigen::Vector3d unskew(const Eigen::Matrix3d& S);

/// exp([w]): the rotation by |w| radians about w / |w| (Rodrigues' formula, series-exact near w = 0).
Eigen::Matrix3d expSO3(const Eigen::Vector3d& w);
/// log(R): the canonical exponential coordinates of a rotation matrix, |w| in [0, pi] (see canonicalExpCoords).
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);

/// The unit quaternion (cos(|w|/2), sin(|w|/2) w/|w|) of exponential coordinates w; w = 0 gives (1, 0, 0, 0).
Eigen::Quaterniond quaternionFromExpCoords(const Eigen::Vector3d& w);
/// The exponential coordinates t n of a unit quaternion (cos(t/2), sin(t/2) n) with t = 2 atan2(|v|, w) in
/// [0, 2 pi]: no hemisphere is chosen, so q and -q give coordinates 2 pi apart along the same axis.
Eigen::Vector3d expCoordsOf(const Eigen::Quaterniond& q);
/// The representative of the same rotation with angle in [0, pi] (t n with t > pi becomes (t - 2 pi) n);
/// at exactly pi the axis whose first non-zero component is positive.
Eigen::Vector3d canonicalExpCoords(const Eigen::Vector3d& w);

/// The axis and angle of exponential coordinates: angle |w| radians, axis w / |w| (UnitX when w = 0).
AxisAngle axisAngleOf(const Eigen::Vector3d& w);
/// The axis and angle of a unit quaternion, angle in [0, 2 pi] as expCoordsOf.
AxisAngle axisAngleOf(const Eigen::Quaterniond& q);
/// The rotation matrix of a unit quaternion.
Eigen::Matrix3d matrixOf(const Eigen::Quaterniond& q);
/// The unit quaternion of a rotation matrix, in the hemisphere w >= 0 (robust for every angle).
Eigen::Quaterniond quaternionOf(const Eigen::Matrix3d& R);

/// q / |q|. @throws std::domain_error for a zero (or non-finite) quaternion, which is no rotation.
Eigen::Quaterniond normalizedQuaternion(const Eigen::Quaterniond& q);
/// The Hamilton product a b: the rotation b followed, in the fixed frame, by a (matrixOf(a b) = M(a) M(b)).
Eigen::Quaterniond composeQuaternions(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);
/// The inverse rotation of a unit quaternion: its conjugate.
Eigen::Quaterniond inverseQuaternion(const Eigen::Quaterniond& q);
/// Spherical linear interpolation from unit a (t = 0) to unit b (t = 1) along the great arc between them as
/// given; pass -b to take the other arc. The arc's midpoint is the normalised (a + b) / 2.
Eigen::Quaterniond slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t);

/// The geodesic distance of the rotations of unit quaternions: the angle of a^-1 b, radians in [0, pi]; the
/// same for b and -b.
double geodesicAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);
/// The plain L2 distance |a - b| of the quaternions' four components: not a distance of rotations, since
/// |a - (-a)| = 2 for one and the same rotation.
double quaternionL2Distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);
/// The antipodal-aware distance min(|a - b|, |a + b|) of unit quaternions: zero exactly for equal rotations,
/// equal to 2 sin(geodesicAngle / 4).
double antipodalDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace robot
