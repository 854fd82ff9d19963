#include "robot/math/pose.h"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace robot {

Pose Pose::fromQuaternion(const Eigen::Quaterniond& q, const Eigen::Vector3d& p) {
  return Pose{q.normalized().toRotationMatrix(), p};
}

Pose Pose::fromRpy(const Eigen::Vector3d& rpy, const Eigen::Vector3d& p) {
  return Pose{rotationFromRpy(rpy), p};
}

Pose Pose::translation(const Eigen::Vector3d& p) { return Pose{Eigen::Matrix3d::Identity(), p}; }

Eigen::Quaterniond Pose::quaternion() const { return canonicalQuaternion(Eigen::Quaterniond(R)); }

Eigen::Matrix4d Pose::matrix() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = p;
  return T;
}

Eigen::Quaterniond canonicalQuaternion(Eigen::Quaterniond q) {
  q.normalize();
  const double c[4] = {q.w(), q.x(), q.y(), q.z()};
  for (double v : c) {
    if (v > 0) return q;
    if (v < 0) return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
  }
  return q;
}

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  // URDF fixed-axis convention: roll about x, then pitch about y, then yaw about z
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r): R20 = -sin p, R21 = cos p sin r, R22 = cos p cos r, R10 = sin y cos p, R00 = cos y cos p
  const double sp = std::clamp(-R(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sp);
  if (std::abs(sp) > 1.0 - 1e-12) {
    // gimbal lock: only roll - yaw (or roll + yaw) is defined; put it all in yaw
    const double yaw = std::atan2(-R(0, 1), R(1, 1));
    return {0.0, pitch, yaw};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Matrix3d rotationAboutAxis(const Eigen::Vector3d& axis, double angle) {
  Eigen::Matrix3d K;
  K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  return Eigen::Matrix3d::Identity() + std::sin(angle) * K + (1.0 - std::cos(angle)) * (K * K);
}

double translationDistance(const Pose& a, const Pose& b) { return (a.p - b.p).norm(); }

double rotationDistance(const Pose& a, const Pose& b) {
  // angle of R_a^T R_b from its quaternion: robust near 0, unlike acos of the trace
  const Eigen::Quaterniond q(Eigen::Matrix3d(a.R.transpose() * b.R));
  const double s = q.vec().norm();
  return 2.0 * std::atan2(s, std::abs(q.w()));
}

std::string formatNumber(double v) {
  if (std::abs(v) < 1e-9) v = 0.0;  // also turns -0 into 0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string formatQpos(const Eigen::VectorXd& q) {
  std::string s = "[";
  for (int i = 0; i < q.size(); ++i) s += (i ? ", " : "") + (std::isnan(q[i]) ? std::string("-") : formatNumber(q[i]));
  return s + "]";
}

std::string formatShort(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string formatPose(const Pose& X) {
  const Eigen::Quaterniond q = X.quaternion();
  return "Pose([" + formatNumber(X.p.x()) + ", " + formatNumber(X.p.y()) + ", " + formatNumber(X.p.z()) + "], [" +
         formatNumber(q.w()) + ", " + formatNumber(q.x()) + ", " + formatNumber(q.y()) + ", " +
         formatNumber(q.z()) + "])";
}

}  // namespace robot
