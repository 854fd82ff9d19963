// Videos of scene cases: the robot and the scene's free bodies rendered from the case's camera at every frame the
// runner hands over (scenes::VideoFn), encoded as H.264 into CASE_CAMERA.mp4 in the scene's folder.
#pragma once

#include <string>

#include "robot/model/model.h"
#include "scenes/snapshots.h"

namespace drawing {

/// Makes the video writer of one scene: for each case with a video, frame 0 opens CASE_CAMERA.mp4 (a temporary
/// file until the case ends), every frame renders the robot and the bodies as the case's camera sees them over the
/// scene's ground, and frame -1 finishes the file. A case that stops early leaves no file. The renderer is created
/// at the first frame, in the calling thread. @throws render::RenderError, image::VideoError from the handler.
scenes::VideoFn makeVideoWriter(const scenes::SceneDef& scene, const robot::Model& model, const std::string& folder);

}  // namespace drawing
