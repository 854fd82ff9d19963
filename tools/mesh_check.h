// The mesh files a URDF names, resolved and read as the renderer would: `check` reports a missing or
// unreadable mesh at once instead of leaving it to the first render.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/model/model.h"

namespace tools {

/// Resolves against `robot_folder` and reads every mesh of every visual and collision of `model`; returns how many
/// it read. @throws mesh::MeshError "link 'L' visual N: mesh ...: WHY" for the first that fails.
int checkMeshFiles(const robot::Model& model, const std::string& robot_folder);

}  // namespace tools
