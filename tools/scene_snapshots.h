// Snapshots of scene runs: the robot rendered off-screen from each of the scene's cameras when a case asks.
#pragma once

#include <string>

#include "scenes/scene_runner.h"

namespace tools {

/// Makes the snapshot handler of one scene: each snapshot renders the robot from every camera of the scene (or
/// one default camera) and writes CASE_STEP_CAMERA.png into `folder`, atomically. Returns an empty handler if
/// the scene's output turns images off. The renderer is created at the first snapshot, in the calling thread.
/// Free bodies are not drawn yet.
scenes::SnapshotFn makeSnapshotWriter(const scenes::SceneDef& scene, const robot::Model& model,
                                      const std::string& folder);

}  // namespace tools
