// How low a robot reaches: the lowest world z of its shapes at given link poses, and the one rule that places a
// robot's root so that it stands on the ground (`--base auto`, `base: auto`).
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

/// The lowest world z of every collision shape of `model` with its links at X_WL, metres; +infinity for a robot
/// without collision shapes (or whose only ones are meshes that `mesh_points` cannot read).
double lowestCollisionZ(const Model& model, const std::vector<Pose>& X_WL, const MeshPoints& mesh_points = {});

/// The base-lift rule of every command and scene: X_WR moved along world z so that the robot's lowest collision
/// point at configuration q (its lowest visual point for a robot without collision geometry) touches
/// z = ground_height; meshes that `mesh_points` cannot read are skipped. Returns X_WR unchanged, and sets
/// `*found` false, for a robot with neither.
Pose liftOntoGround(const Model& model, const Pose& X_WR, const Eigen::VectorXd& q, double ground_height,
                    const MeshPoints& mesh_points = {}, bool* found = nullptr);

}  // namespace robot
