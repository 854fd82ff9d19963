// How low a robot reaches: the lowest world z of its visual shapes at given link poses, for placing a robot's
// root so that it stands on the ground.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "robot/model/model.h"

namespace robot {

/// Reads a mesh file's vertices (in the file's frame, metres) scaled per axis by `scale`; throws to refuse.
using MeshPoints = std::function<std::vector<Eigen::Vector3d>(const std::string& path, const Eigen::Vector3d& scale)>;

/// The lowest world z of `shape` placed at X_WG (exact for boxes, spheres, cylinders and capsules; meshes
/// through `mesh_points`, skipped when it is unset or the mesh was not found), metres; +infinity if skipped.
double lowestPointZ(const Geometry& shape, const Pose& X_WG, const MeshPoints& mesh_points = {});

/// The lowest world z of every visual of `model` with its links at X_WL (Model::links() order), metres;
/// +infinity for a robot without visuals.
double lowestVisualZ(const Model& model, const std::vector<Pose>& X_WL, const MeshPoints& mesh_points = {});

}  // namespace robot
