// When a scene's cases take snapshots and what the images are called: shared by the runner, which asks for
// them, and the drawing module, which takes them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "robot/math/pose.h"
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

/// The camera a case's video is taken from: its request's camera, else the scene's first, else the default camera.
/// @throws std::out_of_range for a request naming a camera the scene does not have (checkVideos catches those).
world::CameraDef videoCamera(const SceneDef& scene, const CaseDef& c);
/// The file name of case `c`'s video from the camera `camera`: "CASE_CAMERA.mp4".
std::string videoFileName(const CaseDef& c, const std::string& camera);
/// Every video file the scene's cases ask for, in case order.
std::vector<std::string> videoFileNames(const SceneDef& scene);
/// The steps at which case `c`'s video takes its frames when stepped at `timestep` (s): frame k at the step
/// nearest k / fps s, for every k whose time is within the case. Empty without a video.
std::vector<long> videoFrameSteps(const CaseDef& c, double timestep);
/// Gives every case of `scene` without a video one with the defaults (the scene's first camera, 30 fps; `run
/// --video`) and checks every video: its camera exists and has an even image size (H.264 in yuv420p).
/// @throws SceneError at the video's `camera` (or the case) naming the problem.
void checkVideos(SceneDef& scene, bool every_case = false);

/// Called when a case asks for a snapshot: the case, the step, every link's X_WL and every free body's X_WB.
using SnapshotFn = std::function<void(const CaseDef& c, long step, const std::vector<robot::Pose>& X_WL,
                                      const std::vector<robot::Pose>& X_WB)>;

/// Called for each frame of a case's video (frame 0, 1, ... at videoFrameSteps) with every link's X_WL and every
/// free body's X_WB, then once with frame -1 when the case has ended and its video is to be written (a case that
/// stops early, interrupted or with a failed log, gets no -1: its video is dropped).
using VideoFn = std::function<void(const CaseDef& c, long frame, const std::vector<robot::Pose>& X_WL,
                                   const std::vector<robot::Pose>& X_WB)>;

}  // namespace scenes
