// The sections of a scene file, each read into its part of SceneDef (internal to the scene loader).
#pragma once

#include "robot/math/pose.h"
#include "scenes/scene_def.h"
#include "scenes/yaml_fields.h"

namespace scenes::sections {

/// The most steps one case may run.
inline constexpr long kMaxSteps = 1000000000;

/// A pose from the keys `position` (m, default 0) and `rpy` (rad, URDF roll-pitch-yaw) or `quaternion`
/// ([w, x, y, z], unit length within 1e-3) of `m`, both optional; giving rpy and quaternion fails.
robot::Pose readPlacement(const yaml_fields::Mapping& m);
/// The optional `bodies` sequence of the scene into scene.bodies: unique names, shapes and their sizes.
void readBodies(const yaml_fields::Mapping& top, SceneDef& scene);
/// The optional `cameras` sequence of the scene into scene.cameras.
void readCameras(const yaml_fields::Mapping& top, SceneDef& scene);
/// The required `cases` sequence of the scene into scene.cases; needs scene.world.timestep already read.
void readCases(const yaml_fields::Mapping& top, SceneDef& scene);

}  // namespace scenes::sections
