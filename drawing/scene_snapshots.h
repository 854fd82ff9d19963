// Snapshots of scene runs (the drawing of a scene description, used by the command line's drawing module and
// the Python package): the robot and the scene's free bodies rendered off-screen from each of the scene's
// cameras when a case asks.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/prop.h"
#include "scenes/snapshots.h"

namespace drawing {

/// Makes the snapshot handler of one scene: each snapshot renders the robot and the free bodies at their poses
/// from every camera of the scene (or one default camera) over the scene's ground height, and writes
/// CASE_STEP_CAMERA.png into `folder`, atomically. Returns an empty handler if the scene's output turns images
/// off. The renderer is created at the first snapshot, in the calling thread.
scenes::SnapshotFn makeSnapshotWriter(const scenes::SceneDef& scene, const robot::Model& model,
                                      const std::string& folder);

}  // namespace drawing
