#include "render/light_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace render {

LightFrame lightFrame(const Eigen::Vector3d& to_light, const std::vector<Eigen::Vector3d>& points, double ground_z) {
  LightFrame f;
  f.l = to_light.normalized();
  const Eigen::Vector3d helper = std::abs(f.l.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  f.x = helper.cross(f.l).normalized();
  f.y = f.l.cross(f.x);
  // the points' box in the light's axes
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = Eigen::Vector3d::Constant(-inf);
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q(f.x.dot(p), f.y.dot(p), f.l.dot(p));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Eigen::Vector3d half = 0.5 * (hi - lo);
  const double margin = 0.02 * std::max(half.x(), half.y()) + 0.01;
  f.rx = half.x() + margin;
  f.ry = half.y() + margin;
  const Eigen::Vector2d c = 0.5 * (lo + hi).head<2>();
  f.eye = c.x() * f.x + c.y() * f.y + (hi.z() + 1.0) * f.l;
  // deep enough for the ground under every corner of the rectangle
  double far = hi.z() - lo.z() + 2.0;
  for (double a : {-f.rx, f.rx})
    for (double b : {-f.ry, f.ry}) {
      const Eigen::Vector3d p = f.eye + a * f.x + b * f.y;
      far = std::max(far, (p.z() - ground_z) / f.l.z() + 1.0);
    }
  const double near = 0.01;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = f.x.transpose();
  view.block<1, 3>(1, 0) = f.y.transpose();
  view.block<1, 3>(2, 0) = f.l.transpose();
  view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * f.eye;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1.0 / f.rx;
  ortho(1, 1) = 1.0 / f.ry;
  ortho(2, 2) = -2.0 / (far - near);
  ortho(2, 3) = -(far + near) / (far - near);
  f.clip_from_world = ortho * view;
  Eigen::Matrix4d to_texture = Eigen::Matrix4d::Identity() * 0.5;
  to_texture(3, 3) = 1.0;
  to_texture.block<3, 1>(0, 3).setConstant(0.5);
  f.texture_from_world = to_texture * f.clip_from_world;
  return f;
}

Aabb shadowFootprint(const LightFrame& f, double ground_z) {
  Aabb b;
  for (double a : {-f.rx, f.rx})
    for (double c : {-f.ry, f.ry}) {
      const Eigen::Vector3d p = f.eye + a * f.x + c * f.y;
      b.extend(Eigen::Vector3d(p - ((p.z() - ground_z) / f.l.z()) * f.l));
    }
  return b;
}

}  // namespace render
