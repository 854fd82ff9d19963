// Collision meshes as convex hulls: the hull points of a mesh file, computed once per file and scale per process.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "robot/kinematics/lowest_point.h"

namespace sim {

/// Reads a mesh file's vertex positions: metres, in the mesh's own frame, multiplied per axis by `scale`.
/// Throws a std::exception naming the file when it cannot be read. Called from any thread. The robot's own
/// mesh reader type (robot::MeshPoints), so that one reader serves the lift and the simulation.
using MeshVertexReader = robot::MeshPoints;

/// The most points a collision hull keeps (PyBullet's default hulls are of the same order).
inline constexpr int kMaxHullPoints = 256;

/// The vertices of the convex hull of the mesh at `path` (an absolute, resolved path) scaled by `scale`, read
/// through `read` on first use and kept for the process (thread-safe): the hull's own vertices, at most
/// kMaxHullPoints of them (a finer hull is simplified to an approximating one).
/// @throws std::exception from `read`, or std::runtime_error naming the file if its vertices span no volume.
std::shared_ptr<const std::vector<Eigen::Vector3d>> convexHullPoints(const std::string& path,
                                                                     const Eigen::Vector3d& scale,
                                                                     const MeshVertexReader& read);

}  // namespace sim
