// Scene files written: a SceneDef's robot, base, world, bodies and trajectory cases as YAML that the scene loader
// reads back to the same definition (what `robosandbox plan -o` writes).
#pragma once

#include <string>

#include "scenes/scene_def.h"

namespace scenes {

/// The YAML text of `scene`: name, robot (a URDF path made absolute, package paths, strict, fixed_base, friction,
/// drives),
/// base (position and quaternion w, x, y, z), world (gravity, timestep, solver iterations where given, ground,
/// feed-forward, drive, drive bandwidth), bodies (every field), cameras, output (joint states, contacts), and its
/// trajectory cases (interpolation, waypoints,
/// steps, log_every, tolerance); numbers in their shortest exact form. Other case kinds are not written.
std::string sceneYaml(const SceneDef& scene);

}  // namespace scenes
