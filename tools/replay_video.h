// The video of a logged case drawn again from its pose log, without simulating (`robosandbox replay`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "robot/model.h"
#include "scenes/pose_log_reader.h"
#include "scenes/scene_def.h"

namespace tools {

/// One replay: the robot, what the scene drew besides it, the log and the file to write.
struct ReplayJob {
  const robot::Model* model = nullptr;
  std::string robot_folder;               ///< the URDF's folder, against which meshes resolve; "" for built-ins
  scenes::SceneCamera camera;             ///< the camera filmed from
  std::vector<scenes::BodyDef> bodies;    ///< the scene's free bodies (shape and colour)
  std::optional<double> ground_height;    ///< the ground plane's z, metres; none: the renderer's default at 0
  const scenes::CaseTrack* track = nullptr;
  std::vector<int> link_names;            ///< per model link: its index in track->names
  std::vector<int> body_names;            ///< per body: its index in track->names
  int fps = 30;                           ///< frames per second of simulated time
  bool shadows = true;
  std::string out;                        ///< the MP4 file
};

/// Renders frame k at time k / fps from 0 to the last logged time, each from the log's poses at that time
/// (CaseTrack::posesAt), and writes the video atomically; returns the frames written.
/// @throws render::RenderError naming the camera, a mesh or the file.
long replayVideo(const ReplayJob& job);

}  // namespace tools
