// A robot (and a scene's free bodies) as one binary glTF 2.0 file (.glb): every link a node at its pose, its
// visuals as meshes with their colours and textures, and optionally a logged case as an animation.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/math/pose.h"
#include "scenes/pose_log_reader.h"
#include "scenes/scene_def.h"

namespace drawing {

/// What one .glb holds. Frames: W is the robot's world (z up, metres); the file's root node turns it into glTF's
/// y-up frame (a rotation of -90 degrees about x), so every other node keeps its pose in W.
struct GltfJob {
  const robot::Model* model = nullptr;
  std::string robot_folder;             ///< the URDF's folder, against which meshes resolve; "" for built-ins
  std::vector<robot::Pose> X_WL;        ///< per model link, its pose in W (the nodes' transforms)
  std::vector<world::BodyDef> bodies;  ///< free bodies (shape, colour), nodes named "body/NAME"
  std::vector<robot::Pose> X_WB;        ///< per body, its pose in W
  /// A logged case to animate, or null for a still file: per link and body a translation and a rotation channel
  /// sampled at every logged time (s), LINEAR.
  const scenes::CaseTrack* track = nullptr;
  std::vector<int> link_names;          ///< with a track: per model link, its index in track->names
  std::vector<int> body_names;          ///< with a track: per body, its index in track->names
  std::string animation_name;           ///< the animation's name (the case)
};

/// The fallback colour (linear RGB in [0, 1]) of a visual with no URDF colour and no material of its own.
inline constexpr double kGltfDefaultGrey = 0.7;

/// The .glb file of `job` as bytes: the 12-byte header, the JSON chunk and the BIN chunk (vertex data, indices,
/// animation samples and embedded texture images). @throws render::RenderError naming a mesh or texture that
/// cannot be read, or a job whose poses or indices do not match its model.
std::string gltfBytes(const GltfJob& job);

/// Writes gltfBytes(job) to `path` atomically (complete or absent); returns the bytes written.
/// @throws render::RenderError as gltfBytes, io::OutputError naming the path.
std::size_t writeGltf(const GltfJob& job, const std::string& path);

}  // namespace drawing
