#include "sim/hull_solid.h"

#include <LinearMath/btConvexHullComputer.h>

#include <cmath>

namespace sim {

std::optional<robot::Inertial> convexSolid(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return std::nullopt;
  btConvexHullComputer hull;
  std::vector<double> coords;
  coords.reserve(3 * points.size());
  Eigen::Vector3d r = Eigen::Vector3d::Zero();  // a point inside the hull: the tetrahedra's shared apex
  for (const Eigen::Vector3d& p : points) {
    coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    r += p;
  }
  r /= static_cast<double>(points.size());
  hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(points.size()), 0, 0);
  const auto vertex = [&](int i) -> Eigen::Vector3d {
    const btVector3& v = hull.vertices[i];
    return Eigen::Vector3d(v.x(), v.y(), v.z()) - r;
  };
  // each face fanned into triangles, each triangle the base of a tetrahedron with its apex at r:
  // volume a.(b x c)/6, first moment V (a + b + c)/4, second moment V/20 (a a' + b b' + c c' + s s'), s = a + b + c
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    const int v0 = start->getSourceVertex();
    for (const btConvexHullComputer::Edge* e = start->getNextEdgeOfFace(); e != start; e = e->getNextEdgeOfFace()) {
      if (e->getSourceVertex() == v0 || e->getTargetVertex() == v0) continue;
      const Eigen::Vector3d a = vertex(v0), b = vertex(e->getSourceVertex()), c = vertex(e->getTargetVertex());
      const Eigen::Vector3d s = a + b + c;
      const double v = a.dot(b.cross(c)) / 6.0;
      volume += v;
      first += v * s / 4.0;
      second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  }
  if (volume < 0) volume = -volume, first = -first, second = -second;  // faces wound the other way
  if (!(volume > 1e-18) || !std::isfinite(volume)) return std::nullopt;
  const Eigen::Vector3d com = first / volume;
  const Eigen::Matrix3d about_com = second - volume * com * com.transpose();
  robot::Inertial in;
  in.mass = volume;
  in.X_LI = robot::Pose::translation(r + com);
  in.I_I = about_com.trace() * Eigen::Matrix3d::Identity() - about_com;
  in.I_I = 0.5 * (in.I_I + in.I_I.transpose()).eval();
  return in;
}

robot::MeshSolid hullSolid(const MeshVertexReader& read) {
  if (!read) return {};
  return [read](const robot::Geometry& mesh) -> std::optional<robot::Inertial> {
    try {
      return convexSolid(*convexHullPoints(mesh.mesh_path, mesh.mesh_scale, read));
    } catch (const std::exception&) {
      return std::nullopt;  // unreadable: its collider is left out with a warning, and the visual geometry serves
    }
  };
}

robot::Model withSimulatedInertials(const robot::Model& model, const MeshVertexReader& read,
                                    std::vector<std::string>& warnings, bool floating_base) {
  std::vector<robot::AssumedInertial> assumed;
  robot::Model out = robot::withAssumedInertials(model, hullSolid(read), &assumed, floating_base);
  for (const robot::AssumedInertial& a : assumed)
    warnings.push_back("link '" + a.link + "' moves but has no <inertial>; simulated as " + robot::formatShort(a.mass) +
                       " kg, " +
                       (a.source == robot::AssumedInertial::Source::PyBulletDefault
                            ? std::string("PyBullet's default for a link with no shape")
                            : std::string("a solid of its ") +
                                  (a.source == robot::AssumedInertial::Source::Collision ? "collision" : "visual") +
                                  " geometry at " + robot::formatNumber(robot::kAssumedDensity) +
                                  " kg/m^3, as MuJoCo infers it"));
  return out;
}

}  // namespace sim
