// When a scene's cases take snapshots and what the images are called: shared by the runner, which asks for
// them, and the drawing module, which takes them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "robot/pose.h"
#include "scenes/scene_def.h"

namespace scenes {

/// The steps at which case `c` asks for a snapshot when stepped at `timestep` (s), ascending, each once: every
/// `snapshot_every` steps from step 0, the step nearest each of `snapshot_times`, and its last step if
/// `snapshot_at_end`. runScene calls RunControl::snapshot at exactly these steps of a case that runs to its end.
std::vector<long> snapshotSteps(const CaseDef& c, double timestep);

/// The file name of the snapshot of case `c` at `step` from the camera `camera`: "CASE_STEP_CAMERA.png".
std::string snapshotFileName(const CaseDef& c, long step, const std::string& camera);

/// Every snapshot file the scene's cases ask for, in case, step and camera order (the scene's cameras, or the
/// default one when it has none).
std::vector<std::string> snapshotFileNames(const SceneDef& scene);

/// Called when a case asks for a snapshot: the case, the step, every link's X_WL and every free body's X_WB.
using SnapshotFn = std::function<void(const CaseDef& c, long step, const std::vector<robot::Pose>& X_WL,
                                      const std::vector<robot::Pose>& X_WB)>;

}  // namespace scenes
