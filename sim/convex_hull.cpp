#include "sim/convex_hull.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

namespace sim {
namespace {

std::vector<Eigen::Vector3d> hullOf(const std::string& path, const std::vector<Eigen::Vector3d>& vertices) {
  if (vertices.size() < 4) throw std::runtime_error("mesh " + path + ": fewer than 4 vertices, no volume to collide");
  btConvexHullShape all;
  for (const Eigen::Vector3d& v : vertices) all.addPoint(btVector3(v.x(), v.y(), v.z()), false);
  all.recalcLocalAabb();
  all.optimizeConvexHull();  // the hull's own vertices only
  std::vector<Eigen::Vector3d> out;
  if (all.getNumPoints() > kMaxHullPoints) {
    btShapeHull simple(&all);
    simple.buildHull(0.0);
    for (int i = 0; i < simple.numVertices(); ++i) {
      const btVector3& p = simple.getVertexPointer()[i];
      out.emplace_back(p.x(), p.y(), p.z());
    }
  } else {
    for (int i = 0; i < all.getNumPoints(); ++i) {
      const btVector3& p = all.getUnscaledPoints()[i];
      out.emplace_back(p.x(), p.y(), p.z());
    }
  }
  if (out.size() < 4) throw std::runtime_error("mesh " + path + ": its vertices span no volume to collide");
  return out;
}

}  // namespace

std::shared_ptr<const std::vector<Eigen::Vector3d>> convexHullPoints(const std::string& path,
                                                                     const Eigen::Vector3d& scale,
                                                                     const MeshVertexReader& read) {
  using Key = std::tuple<std::string, double, double, double>;
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const std::vector<Eigen::Vector3d>>> cache;
  const Key key{path, scale.x(), scale.y(), scale.z()};
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  // read outside the lock: two threads may both read a file the first time, and the first to finish is kept
  auto hull = std::make_shared<const std::vector<Eigen::Vector3d>>(hullOf(path, read(path, scale)));
  const std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(hull)).first->second;
}

}  // namespace sim
