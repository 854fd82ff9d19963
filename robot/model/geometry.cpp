// Geometry constructors, volumes and solid inertias.
#include <cmath>

#include "robot/model/model.h"

namespace robot {

Geometry Geometry::box(const Eigen::Vector3d& size) {
  Geometry g;
  g.type = GeometryType::Box;
  g.box_size = size;
  return g;
}

Geometry Geometry::cylinder(double radius, double length) {
  Geometry g;
  g.type = GeometryType::Cylinder;
  g.radius = radius;
  g.length = length;
  return g;
}

Geometry Geometry::sphere(double radius) {
  Geometry g;
  g.type = GeometryType::Sphere;
  g.radius = radius;
  return g;
}

Geometry Geometry::capsule(double radius, double length) {
  Geometry g;
  g.type = GeometryType::Capsule;
  g.radius = radius;
  g.length = length;
  return g;
}

double Geometry::volume() const {
  const double r = radius, h = length;
  switch (type) {
    case GeometryType::Box: return box_size.prod();
    case GeometryType::Cylinder: return M_PI * r * r * h;
    case GeometryType::Sphere: return 4.0 / 3.0 * M_PI * r * r * r;
    case GeometryType::Capsule: return M_PI * r * r * h + 4.0 / 3.0 * M_PI * r * r * r;
    case GeometryType::Mesh: return 0.0;
  }
  return 0.0;
}

Eigen::Matrix3d Geometry::solidInertia(double mass) const {
  const double r = radius, h = length;
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  switch (type) {
    case GeometryType::Box: {
      const Eigen::Vector3d s2 = box_size.cwiseProduct(box_size);
      d = mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
      break;
    }
    case GeometryType::Cylinder: {
      const double ixx = mass * (3 * r * r + h * h) / 12.0;
      d = Eigen::Vector3d(ixx, ixx, mass * r * r / 2.0);
      break;
    }
    case GeometryType::Sphere: d.setConstant(0.4 * mass * r * r); break;
    case GeometryType::Capsule: {
      // cylinder of length h plus two hemispheres whose centroids sit 3r/8 beyond the cylinder's ends
      const double vc = M_PI * r * r * h, vs = 4.0 / 3.0 * M_PI * r * r * r;
      const double mc = mass * vc / (vc + vs), ms = mass * vs / (vc + vs);  // ms: both hemispheres
      const double izz = mc * r * r / 2.0 + 0.4 * ms * r * r;
      const double ixx = mc * (3 * r * r + h * h) / 12.0 +
                         ms * (0.4 * r * r + h * h / 4.0 + 3.0 * h * r / 8.0);
      d = Eigen::Vector3d(ixx, ixx, izz);
      break;
    }
    case GeometryType::Mesh: break;
  }
  return d.asDiagonal();
}

double Geometry::boundingRadius() const {
  switch (type) {
    case GeometryType::Box:
      return 0.5 * box_size.norm();
    case GeometryType::Sphere:
      return radius;
    case GeometryType::Cylinder:
      return std::hypot(radius, 0.5 * length);
    case GeometryType::Capsule:
      return radius + 0.5 * length;
    case GeometryType::Mesh:
      break;
  }
  return 0.0;
}

bool boundsOverlap(const Geometry& a, const Eigen::Vector3d& p_Wa, const Geometry& b, const Eigen::Vector3d& p_Wb) {
  const double reach = a.boundingRadius() + b.boundingRadius();
  return (p_Wa - p_Wb).squaredNorm() < reach * reach;
}

}  // namespace robot
