// Loading one scene of a batch: its file and its robot's file each read once, the robot built and placed, the
// scene checked against it, and the fingerprint of its inputs taken from the same bytes.
#pragma once

#include <memory>
#include <string>

#include "robot/model/model.h"
#include "scenes/batch_plan.h"
#include "scenes/scene_def.h"
#include "sim/world.h"

namespace scenes {

/// A scene loaded and checked, ready to run.
struct PreparedScene {
  SceneDef scene;
  std::unique_ptr<robot::Model> model;
  std::string inputs;  ///< inputsFingerprint of the scene text, the robot and the tolerance override
};

/// How a batch loads its scenes.
struct LoadOptions {
  double tolerance = -1;  ///< if >= 0, replaces every case's tolerance (m and rad)
  /// reads collision mesh vertices, for `base: auto` (the lowest collision point at q = 0 on the ground) and the
  /// assumed inertials of mesh links
  sim::MeshVertexReader mesh_vertices = &mesh::readMeshVertices;
};

/// Makes `loaded` ready to simulate and `scene` ready to run on it, as every command that simulates does:
/// inertials assumed for the robot's kinematics-only links (warnings appended to scene.robot_warnings), the scene
/// checked against the robot, `base: auto` resolved by robot::liftOntoGround at q = 0, and the robot's defaults
/// filled in: the solver iterations when the scene gives none (defaultSolverIterations) and, for every drive case,
/// the time its joints need (driveTime), which is its length when it gives none (defaultDriveSteps).
/// @throws SceneError for a scene the robot does not fit.
robot::Model prepareRun(SceneDef& scene, const robot::Model& loaded, const sim::MeshVertexReader& mesh_vertices);

/// Loads `source`: the scene (its name defaulting to the file's stem), its robot (warnings recorded in
/// scene.robot_warnings), then prepareRun. `name`, if given, receives
/// the scene's name as soon as the scene is read, also when a later step throws.
/// @throws SceneError naming the file, line and column (the robot's own errors at the scene's `urdf:` key),
/// sim::SimError for a world the robot cannot be placed in.
PreparedScene prepareScene(const SceneSource& source, const LoadOptions& options, std::string* name = nullptr);

}  // namespace scenes
