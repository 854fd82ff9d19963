#include "robot/math/rotation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace robot {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d K;
  K << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return K;
}

Eigen::Vector3d unskew(const Eigen::Matrix3d& S) {
  return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d& w) {
  // exp([w]) = I + (sin t / t) [w] + ((1 - cos t) / t^2) [w]^2 with t = |w|; the Taylor series below 1e-4,
  // where the truncation error (t^4 / 120) is below double precision
  const double t2 = w.squaredNorm(), t = std::sqrt(t2);
  double a, b;
  if (t < 1e-4) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  const Eigen::Matrix3d K = skew(w);
  return Eigen::Matrix3d::Identity() + a * K + b * (K * K);
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) { return canonicalExpCoords(expCoordsOf(quaternionOf(R))); }

Eigen::Quaterniond quaternionFromExpCoords(const Eigen::Vector3d& w) {
  const double t = w.norm();
  if (t == 0.0) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d v = (std::sin(t / 2) / t) * w;
  return Eigen::Quaterniond(std::cos(t / 2), v.x(), v.y(), v.z());
}

Eigen::Vector3d expCoordsOf(const Eigen::Quaterniond& q) {
  const double s = q.vec().norm();
  if (s == 0.0) return Eigen::Vector3d::Zero();  // +-(1, 0, 0, 0): angle 0 or 2 pi about any axis; 0 chosen
  const double t = 2.0 * std::atan2(s, q.w());   // in [0, 2 pi]
  return (t / s) * q.vec();
}

Eigen::Vector3d canonicalExpCoords(const Eigen::Vector3d& w) {
  const double t = w.norm();
  if (t == 0.0) return w;
  // reduce the angle to (-pi, pi] along the same axis, then point the axis so that the angle is >= 0
  const Eigen::Vector3d n = w / t;
  double r = std::remainder(t, 2.0 * M_PI);
  Eigen::Vector3d out = r * n;
  if (std::abs(std::abs(r) - M_PI) < 1e-15 * M_PI) {
    // a half turn: n and -n are the same rotation; take the axis whose first non-zero component is positive
    out = M_PI * n;
    for (int k = 0; k < 3; ++k) {
      if (n[k] > 0) break;
      if (n[k] < 0) {
        out = -out;
        break;
      }
    }
  }
  return out;
}

AxisAngle axisAngleOf(const Eigen::Vector3d& w) {
  const double t = w.norm();
  if (t == 0.0) return AxisAngle{};
  return AxisAngle{w / t, t};
}

AxisAngle axisAngleOf(const Eigen::Quaterniond& q) { return axisAngleOf(expCoordsOf(q)); }

Eigen::Matrix3d matrixOf(const Eigen::Quaterniond& q) { return q.toRotationMatrix(); }

Eigen::Quaterniond quaternionOf(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);  // Shepperd's method: robust for every angle
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Quaterniond normalizedQuaternion(const Eigen::Quaterniond& q) {
  const double n = q.coeffs().stableNorm();  // without overflow: (1e308, 1e308, 0, 0) is a rotation too
  if (!(n > 0.0) || !std::isfinite(n)) throw std::domain_error("a zero or non-finite quaternion is no rotation");
  return Eigen::Quaterniond(q.coeffs() / n);
}

Eigen::Quaterniond composeQuaternions(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a * b; }

Eigen::Quaterniond inverseQuaternion(const Eigen::Quaterniond& q) { return q.conjugate(); }

Eigen::Quaterniond slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t) {
  // the great arc of the 3-sphere from a to b: sin((1 - t) W) / sin W a + sin(t W) / sin W b, cos W = <a, b>
  const double c = std::clamp(a.coeffs().dot(b.coeffs()), -1.0, 1.0);
  const double W = std::acos(c);
  const double s = std::sin(W);
  if (s < 1e-12) {
    // a and b are the same point (W = 0): linear interpolation is exact there; W = pi has no unique arc
    if (c > 0) return Eigen::Quaterniond(((1 - t) * a.coeffs() + t * b.coeffs()).normalized());
    throw std::domain_error("slerp between antipodal quaternions has no unique arc");
  }
  const Eigen::Vector4d v = (std::sin((1 - t) * W) / s) * a.coeffs() + (std::sin(t * W) / s) * b.coeffs();
  return Eigen::Quaterniond(v);
}

double geodesicAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // angle of a^-1 b from its quaternion: 2 atan2(|v|, |w|), robust near 0 and pi, unlike acos of a dot product
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

double quaternionL2Distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return (a.coeffs() - b.coeffs()).norm();
}

double antipodalDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

}  // namespace robot
