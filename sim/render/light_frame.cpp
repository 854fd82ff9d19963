#include "sim/render/light_frame.h"

#include <algorithm>
#include <cmath>

namespace sim::render {

LightFrame lightFrame(const Eigen::Vector3d& to_light, const Eigen::Vector3d& c, double r) {
  LightFrame f;
  f.l = to_light.normalized();
  f.r = r;
  f.eye = c + f.l * (r + 1.0);
  const Eigen::Vector3d helper = std::abs(f.l.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  f.x = helper.cross(f.l).normalized();
  f.y = f.l.cross(f.x);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = f.x.transpose();
  view.block<1, 3>(1, 0) = f.y.transpose();
  view.block<1, 3>(2, 0) = f.l.transpose();
  view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * f.eye;
  const double near = 0.01, far = (f.eye.z() + r) / std::max(f.l.z(), 0.2) + 2.0 * r + 1.0;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1.0 / r;
  ortho(1, 1) = 1.0 / r;
  ortho(2, 2) = -2.0 / (far - near);
  ortho(2, 3) = -(far + near) / (far - near);
  f.clip_from_world = ortho * view;
  Eigen::Matrix4d to_texture = Eigen::Matrix4d::Identity() * 0.5;
  to_texture(3, 3) = 1.0;
  to_texture.block<3, 1>(0, 3).setConstant(0.5);
  f.texture_from_world = to_texture * f.clip_from_world;
  return f;
}

Aabb shadowFootprint(const LightFrame& f) {
  Aabb b;
  for (double a : {-f.r, f.r})
    for (double c : {-f.r, f.r}) {
      const Eigen::Vector3d p = f.eye + a * f.x + c * f.y;
      b.extend(Eigen::Vector3d(p - (p.z() / f.l.z()) * f.l));
    }
  return b;
}

}  // namespace sim::render
