// The part of a run's summary.json that a replay of its logs reads (tools/scene_summary.h): the cameras, the
// free and static bodies and the ground, written once for the scenes' summaries and the task episodes'.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "world/body_def.h"
#include "world/camera_def.h"

namespace scenes {

/// Sets `summary`'s keys "cameras" (name, position, look_at, up, fov_deg, width, height), "bodies" (name, shape,
/// size or radius and length, m; color; static) and "ground" (its height, m, or null without one).
void putDrawnWorld(nlohmann::ordered_json& summary, const std::vector<world::CameraDef>& cameras,
                   const std::vector<world::BodyDef>& bodies, const world::GroundDef& ground);

}  // namespace scenes
