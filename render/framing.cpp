#include "render/framing.h"

#include <cmath>
#include <random>

#include "robot/kinematics/kinematics.h"
#include "render/render_error.h"
#include "render/renderer.h"

namespace render {

CameraDef framePoints(const std::vector<Eigen::Vector3d>& points, const FramingDef& def) {
  if (points.empty()) throw RenderError("framing: expected points to frame, got none");
  if (!(def.fill > 0.0 && def.fill <= 1.0))
    throw RenderError("framing fill: expected a fraction in (0, 1], got " + std::to_string(def.fill));
  const Eigen::Vector3d dir = def.view_direction;
  if (!dir.allFinite() || dir.norm() < 1e-9 || dir.normalized().head<2>().norm() < 1e-6)
    throw RenderError("framing view_direction: expected a finite direction that is not vertical");
  Aabb b;
  for (const Eigen::Vector3d& p : points) b.extend(p);
  if (def.above_ground && b.max.z() > 0.0) b.min.z() = std::max(b.min.z(), 0.0);
  const Eigen::Vector3d centre = b.centre(), d = dir.normalized();
  const double radius = std::max(0.5 * (b.max - b.min).norm(), 1e-3);
  CameraDef c;
  c.fov_y_deg = def.fov_y_deg;
  c.width = def.width;
  c.height = def.height;
  c.look_at = centre;
  c.up = Eigen::Vector3d::UnitZ();
  // every point in front of the camera and inside the filled part of the image
  const double half_w = def.fill * def.width / 2.0, half_h = def.fill * def.height / 2.0;
  auto fits = [&](double distance) {
    c.position = centre + d * distance;
    const Camera cam = Camera::create(c);
    for (const Eigen::Vector3d& point : points) {
      Eigen::Vector3d p = point;
      if (def.above_ground && b.max.z() > 0.0) p.z() = std::max(p.z(), 0.0);
      const Eigen::Vector3d uvz = cam.project(p);
      if (uvz.z() <= c.near_m) return false;
      if (std::abs(uvz.x() - cam.cx()) > half_w || std::abs(uvz.y() - cam.cy()) > half_h) return false;
    }
    return true;
  };
  double lo = 0.0, hi = radius * 4.0;
  c.position = centre + d * hi;
  Camera::create(c);  // validates the size and field of view before the search
  for (int i = 0; i < 60 && !fits(hi); ++i) hi *= 2.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? hi : lo) = mid;
  }
  c.position = centre + d * hi;
  c.far_m = std::max(c.far_m, 4.0 * (hi + radius));
  return c;
}

CameraDef frameBox(const Aabb& box, const FramingDef& def) {
  if (box.empty()) throw RenderError("framing: expected a non-empty box to frame");
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(),
                         (k & 4) ? box.max.z() : box.min.z());
  return framePoints(corners, def);
}

std::vector<Eigen::Vector3d> workspacePoints(const robot::Model& model, const Renderer& renderer, int samples,
                                             unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  robot::KinematicsData data(model);
  Eigen::VectorXd q = model.neutralConfiguration();  // a floating joint stays at its origin
  std::vector<Eigen::Vector3d> points;
  for (int s = 0; s <= samples; ++s) {
    if (s > 0)
      for (int j : model.movableJoints()) {
        const robot::Joint& joint = model.joints()[static_cast<size_t>(j)];
        if (joint.type == robot::JointType::Floating) continue;
        const bool bounded = joint.limited() && joint.upper > joint.lower;
        const double lo = bounded ? joint.lower : (joint.limited() ? joint.lower : -M_PI);
        const double hi = bounded ? joint.upper : (joint.limited() ? joint.lower : M_PI);
        q[joint.q_index] = lo + (hi - lo) * unit(rng);
      }
    robot::forwardKinematics(model, q, data);
    renderer.shapeCorners(data.X_WL, points);
  }
  for (Eigen::Vector3d& p : points) p.z() = std::max(p.z(), 0.0);
  return points;
}

Aabb workspaceBounds(const robot::Model& model, const Renderer& renderer, int samples, unsigned seed) {
  Aabb b;
  for (const Eigen::Vector3d& p : workspacePoints(model, renderer, samples, seed)) b.extend(p);
  return b;
}

}  // namespace render
