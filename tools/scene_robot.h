// What collide and plan check against: a scene file's bodies and base with its robot or --robot's, and the SRDF
// pairs that robot leaves out.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/urdf/srdf_reader.h"
#include "scenes/scene_def.h"
#include "tools/cli_values.h"

namespace tools {

/// A scene (empty without a file) and the robot placed in it, prepared as every command that simulates prepares
/// one (scenes::prepareRun: `base: auto` resolved, the scene checked against the robot).
struct SceneRobot {
  scenes::SceneDef scene;
  std::unique_ptr<robot::Model> model;
};

/// The scene at `scene_path` ("" for none) with its own robot, or with `spec`'s when `robot_given` or there is
/// no scene. @throws the loaders' located errors.
SceneRobot loadSceneRobot(const std::string& scene_path, const RobotSpec& spec, bool robot_given);

/// The link pairs the SRDF `srdf` disables: "" the one beside the robot's URDF (none for a built-in robot),
/// "none" none. `used` receives the file read ("" if none); its warnings go to `warnings`.
std::vector<robot::DisabledCollision> srdfPairs(const std::string& srdf, const scenes::SceneDef& scene,
                                                const robot::Model& model, std::vector<std::string>* warnings,
                                                std::string* used = nullptr);

}  // namespace tools
