// The solid of a mesh as the simulation collides with it: the uniform solid filling its convex hull, for the
// inertials assumed of kinematics-only links (robot/model/assumed_inertials.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "robot/model/assumed_inertials.h"
#include "sim/convex_hull.h"

namespace sim {

/// The uniform solid at unit density (1 kg/m^3) filling the convex hull of `points` (metres, frame G): its mass is
/// the hull's volume (m^3), X_LI its centroid, I_I its inertia there in G's axes. Nothing for fewer than four
/// points or a hull with no volume.
std::optional<robot::Inertial> convexSolid(const std::vector<Eigen::Vector3d>& points);

/// A robot::MeshSolid that reads a mesh through `read` (the collision hulls' reader, sim/convex_hull.h) and gives
/// the solid of its convex hull; nothing when the mesh cannot be read.
robot::MeshSolid hullSolid(const MeshVertexReader& read);

/// `model` with inertials assumed for its kinematics-only links, and its root for a `floating_base`
/// (robot::withAssumedInertials, meshes as their
/// convex hulls read through `read`), one warning per link added to `warnings`: "link 'a' moves but has no
/// <inertial>; simulated as 2.1 kg, a solid of its collision geometry at 1000 kg/m^3, as MuJoCo infers it".
robot::Model withSimulatedInertials(const robot::Model& model, const MeshVertexReader& read,
                                    std::vector<std::string>& warnings, bool floating_base = false);

}  // namespace sim
