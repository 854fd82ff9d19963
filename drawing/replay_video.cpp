#include "drawing/replay_video.h"

#include <cmath>

#include "image/video.h"
#include "robot/math/pose.h"
#include "render/render_error.h"
#include "render/renderer.h"
#include "drawing/scene_snapshots.h"

namespace drawing {

long replayVideo(const ReplayJob& job) {
  const scenes::CaseTrack& track = *job.track;
  render::RenderOptions options;
  options.robot_folder = job.robot_folder;
  options.shadows = job.shadows;
  if (job.ground_height) options.ground_height = *job.ground_height;
  const double end = track.times.back();
  const double frames = std::floor(end * job.fps + 1e-9) + 1;
  if (!(frames <= kMaxReplayFrames))
    throw render::RenderError("the log's last time, " + robot::formatNumber(end) + " s, makes " +
                              robot::formatNumber(frames) + " frames at " + std::to_string(job.fps) +
                              " fps; a replay draws at most " + std::to_string(kMaxReplayFrames));
  render::Renderer renderer(*job.model, job.bodies, options);
  const render::CameraDef& def = job.camera;
  const render::Camera camera = render::Camera::create(def);
  try {
    image::VideoDef video;
    video.width = def.width;
    video.height = def.height;
    video.fps = job.fps;
    image::VideoWriter writer(job.out, video);
    std::vector<robot::Pose> logged, X_WL(job.link_names.size()), X_WB(job.body_names.size());
    render::Frame frame;
    for (long k = 0; k / double(job.fps) <= end + 1e-9; ++k) {
      if (job.stop && job.stop->load()) return -1;  // the writer's destructor removes the temporary file
      track.posesAt(k / double(job.fps), logged);
      for (std::size_t i = 0; i < X_WL.size(); ++i) X_WL[i] = logged[static_cast<std::size_t>(job.link_names[i])];
      for (std::size_t i = 0; i < X_WB.size(); ++i) X_WB[i] = logged[static_cast<std::size_t>(job.body_names[i])];
      renderer.render(X_WL, X_WB, camera, render::RenderOutputs{}, frame);
      writer.addFrame(frame.colour);
    }
    writer.finish();
    return writer.frames();
  } catch (const image::VideoError& e) {
    throw render::RenderError(e.what());
  }
}

}  // namespace drawing
