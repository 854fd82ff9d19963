// The video of a logged case drawn again from its pose log, without simulating (`robosandbox replay`).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "scenes/pose_log_reader.h"
#include "scenes/scene_def.h"

namespace drawing {

/// One replay: the robot, what the scene drew besides it, the log and the file to write.
struct ReplayJob {
  const robot::Model* model = nullptr;
  std::string robot_folder;               ///< the URDF's folder, against which meshes resolve; "" for built-ins
  world::CameraDef camera;             ///< the camera filmed from
  std::vector<world::BodyDef> bodies;    ///< the scene's free bodies (shape and colour)
  std::optional<double> ground_height;    ///< the ground plane's z, metres; none: the renderer's default at 0
  const scenes::CaseTrack* track = nullptr;
  std::vector<int> link_names;            ///< per model link: its index in track->names
  std::vector<int> body_names;            ///< per body: its index in track->names
  int fps = 30;                           ///< frames per second of simulated time
  bool shadows = true;
  std::string out;                        ///< the MP4 file
  /// Polled before each frame: when set, the video is abandoned (its temporary file removed) and -1 returned.
  const std::atomic<bool>* stop = nullptr;
};

/// The most frames a replay draws (two hours at 30 fps): a log whose times run to 1e300 s is refused, not drawn.
constexpr long kMaxReplayFrames = 216000;

/// Renders frame k at time k / fps from 0 to the last logged time, each from the log's poses at that time
/// (CaseTrack::posesAt), and writes the video atomically; returns the frames written, or -1 when `stop` was set.
/// @throws render::RenderError naming the camera, a mesh or the file, or for more than kMaxReplayFrames frames.
long replayVideo(const ReplayJob& job);

}  // namespace drawing
