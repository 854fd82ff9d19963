#include "robot/kinematics/lowest_point.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/kinematics/kinematics.h"

namespace robot {

double lowestPointZ(const Geometry& g, const Pose& X_WG, const MeshPoints& mesh_points) {
  const double z = X_WG.p.z();
  const Eigen::RowVector3d up = X_WG.R.row(2);  // the world z axis in the shape's frame
  switch (g.type) {
    case GeometryType::Box:
      return z - 0.5 * (up.cwiseAbs().dot(g.box_size.transpose()));
    case GeometryType::Sphere:
      return z - g.radius;
    case GeometryType::Cylinder: {
      const double c = std::min(1.0, std::abs(up.z()));
      return z - 0.5 * g.length * c - g.radius * std::sqrt(std::max(0.0, 1.0 - c * c));
    }
    case GeometryType::Capsule:
      return z - 0.5 * g.length * std::abs(up.z()) - g.radius;
    case GeometryType::Mesh: {
      if (!mesh_points || g.mesh_path.empty()) return std::numeric_limits<double>::infinity();
      double lowest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& v : mesh_points(g.mesh_path, g.mesh_scale)) lowest = std::min(lowest, (X_WG * v).z());
      return lowest;
    }
  }
  return std::numeric_limits<double>::infinity();
}

double lowestVisualZ(const Model& model, const std::vector<Pose>& X_WL, const MeshPoints& mesh_points) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < model.links().size() && l < X_WL.size(); ++l)
    for (const Shape& s : model.links()[l].visuals)
      lowest = std::min(lowest, lowestPointZ(s.geometry, X_WL[l] * s.X_LG, mesh_points));
  return lowest;
}

double lowestCollisionZ(const Model& model, const std::vector<Pose>& X_WL, const MeshPoints& mesh_points) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < model.links().size() && l < X_WL.size(); ++l)
    for (const Shape& s : model.links()[l].collisions)
      lowest = std::min(lowest, lowestPointZ(s.geometry, X_WL[l] * s.X_LG, mesh_points));
  return lowest;
}

Pose liftOntoGround(const Model& model, const Pose& X_WR, const Eigen::VectorXd& q, double ground_height,
                    const MeshPoints& mesh_points, bool* found) {
  std::vector<Pose> X_WL = computeLinkPoses(model, q);
  for (Pose& X : X_WL) X = X_WR * X;
  // a mesh that cannot be read is skipped, as the simulation leaves it out
  const MeshPoints points = [&mesh_points](const std::string& path, const Eigen::Vector3d& scale) {
    try {
      return mesh_points ? mesh_points(path, scale) : std::vector<Eigen::Vector3d>{};
    } catch (const std::exception&) {
      return std::vector<Eigen::Vector3d>{};
    }
  };
  double lowest = lowestCollisionZ(model, X_WL, points);
  if (!std::isfinite(lowest)) lowest = lowestVisualZ(model, X_WL, points);
  if (found) *found = std::isfinite(lowest);
  Pose lifted = X_WR;
  if (std::isfinite(lowest)) lifted.p.z() += ground_height - lowest;
  return lifted;
}

}  // namespace robot
