// The camera JSON written beside every image: the intrinsics and the world-to-camera extrinsics (OpenCV
// convention), the depth unit and the segmentation labels, so that a user can project points into the image.
#pragma once

#include <string>
#include <vector>

#include "robot/model/model.h"
#include "render/camera.h"
#include "render/prop.h"

namespace render {

/// The camera as JSON text: {"width", "height", "fx", "fy", "cx", "cy" (pixels), "world_to_camera" (X_CW as
/// 4x4 row-major, metres), "depth_unit_m" (0.001), "labels" ({"1": first link's name, ...}: segmentation value
/// = link index in `model` + 1, then each prop's name under its propLabel)}. Numbers at full double precision.
std::string cameraJson(const Camera& camera, const robot::Model& model, const std::vector<world::BodyDef>& props = {});

}  // namespace render
