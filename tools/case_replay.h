// A logged case drawn again as a video from its output folder (a scene's OUT/SCENE or a task episode's
// OUT/NAME/SEED): the robot, cameras, bodies and ground its summary.json names, at the poses of its poses.csv.
#pragma once

#include <string>

#include "tools/cli_values.h"
#include "world/camera_def.h"

namespace tools {

/// What to replay and where to write it.
struct ReplayRequest {
  std::string folder;     ///< the output folder, with summary.json and poses.csv
  std::string case_name;  ///< empty: the only case the log holds
  std::string camera;     ///< a camera the summary lists; empty: its first (or the default camera)
  std::string video;      ///< the MP4 file to write
  int fps = 30;           ///< frames per second of simulated time
  bool shadows = true;    ///< draw the shadow map
  RobotSpec robot;        ///< load options; the robot itself is the summary's
};

/// What a replay wrote.
struct ReplayResult {
  long frames = -1;  ///< -1: stopped by SIGINT or SIGTERM, nothing left of the video
  std::string case_name;  ///< the case drawn
  std::string camera;     ///< the camera drawn from
};

/// Draws `request`'s case into its video through the drawing module.
/// @throws UsageError naming the folder, file or option at fault.
ReplayResult replayCase(const ReplayRequest& request);

}  // namespace tools
