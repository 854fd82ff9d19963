#include "ray_cast.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

namespace render_test {
namespace {

constexpr double kInf = 1e300;

// smallest t >= 0 with |o + t d|^2 = r^2 (o relative to the centre), or kInf
double sphereHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r) {
  const double b = o.dot(d), c = o.squaredNorm() - r * r, disc = b * b - c;
  if (disc < 0) return kInf;
  const double s = std::sqrt(disc), t0 = -b - s, t1 = -b + s;
  return t0 >= 0 ? t0 : (t1 >= 0 ? 0.0 : kInf);  // inside: hit at 0
}

// an infinite cylinder along z of radius r, kept where |z| <= h
double sideHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double h) {
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-15) return kInf;
  const double b = o.x() * d.x() + o.y() * d.y(), c = o.x() * o.x() + o.y() * o.y() - r * r, disc = b * b - a * c;
  if (disc < 0) return kInf;
  for (double t : {(-b - std::sqrt(disc)) / a, (-b + std::sqrt(disc)) / a})
    if (t >= 0 && std::abs(o.z() + t * d.z()) <= h) return t;
  return kInf;
}

double boxHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& half) {
  double t0 = -kInf, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(o[i]) > half[i]) return kInf;
      continue;
    }
    double a = (-half[i] - o[i]) / d[i], b = (half[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1 || t1 < 0) return kInf;
  return std::max(t0, 0.0);
}

double shapeHit(const robot::Geometry& g, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double h = g.length / 2;
  switch (g.type) {
    case robot::GeometryType::Box: return boxHit(o, d, g.box_size / 2);
    case robot::GeometryType::Sphere: return sphereHit(o, d, g.radius);
    case robot::GeometryType::Capsule:
      return std::min({sideHit(o, d, g.radius, h), sphereHit(o - Eigen::Vector3d(0, 0, h), d, g.radius),
                       sphereHit(o + Eigen::Vector3d(0, 0, h), d, g.radius)});
    case robot::GeometryType::Cylinder: {
      double t = sideHit(o, d, g.radius, h);
      if (std::abs(d.z()) > 1e-15)
        for (double zc : {h, -h}) {
          const double tc = (zc - o.z()) / d.z();
          const Eigen::Vector3d p = o + tc * d;
          if (tc >= 0 && p.head<2>().norm() <= g.radius) t = std::min(t, tc);
        }
      return t;
    }
    case robot::GeometryType::Mesh: return kInf;
  }
  return kInf;
}

}  // namespace

JsonCamera JsonCamera::parse(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  JsonCamera c;
  c.width = j.at("width").get<int>();
  c.height = j.at("height").get<int>();
  c.fx = j.at("fx").get<double>();
  c.fy = j.at("fy").get<double>();
  c.cx = j.at("cx").get<double>();
  c.cy = j.at("cy").get<double>();
  c.depth_unit_m = j.at("depth_unit_m").get<double>();
  const auto& m = j.at("world_to_camera");
  REQUIRE(m.size() == 4);
  for (int r = 0; r < 4; ++r) {
    REQUIRE(m[r].size() == 4);
    for (int k = 0; k < 4; ++k) c.world_to_camera(r, k) = m[r][k].get<double>();
  }
  return c;
}

Eigen::Vector3d JsonCamera::project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p = (world_to_camera * p_W.homogeneous()).head<3>();
  return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy, p.z()};
}

Eigen::Vector3d JsonCamera::eye() const {
  const Eigen::Matrix3d R = world_to_camera.block<3, 3>(0, 0);
  return -R.transpose() * world_to_camera.block<3, 1>(0, 3);
}

Eigen::Vector3d JsonCamera::ray(double u, double v) const {
  const Eigen::Matrix3d R = world_to_camera.block<3, 3>(0, 0);
  return (R.transpose() * Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0)).normalized();
}

Hit castRay(const robot::Model& model, const std::vector<robot::Pose>& X_WL, const Eigen::Vector3d& origin,
            const Eigen::Vector3d& dir, bool ground, double ground_half_size) {
  Hit best;
  for (size_t l = 0; l < model.links().size(); ++l)
    for (const robot::Shape& s : model.links()[l].visuals) {
      const robot::Pose X_GW = (X_WL[l] * s.X_LG).inverse();
      const double t = shapeHit(s.geometry, X_GW * origin, X_GW.R * dir);
      if (t < best.t) best = {static_cast<int>(l), t};
    }
  if (ground && std::abs(dir.z()) > 1e-15) {
    const double t = -origin.z() / dir.z();
    const Eigen::Vector3d p = origin + t * dir;
    if (t > 0 && t < best.t && std::abs(p.x()) <= ground_half_size && std::abs(p.y()) <= ground_half_size)
      best = {-1, t};
  }
  return best;
}

robot::Model boxModel(const Eigen::Vector3d& size, const robot::Pose& X_LG) {
  robot::ModelDef def;
  def.name = "box";
  robot::LinkDef link;
  link.name = "box";
  robot::Shape shape;
  shape.X_LG = X_LG;
  shape.geometry = robot::Geometry::box(size);
  link.visuals.push_back(shape);
  def.links.push_back(link);
  return robot::Model::create(def);
}

}  // namespace render_test
