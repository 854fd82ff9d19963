#include "drawing/scene_video.h"

#include <filesystem>
#include <memory>

#include "image/video.h"
#include "render/renderer.h"
#include "drawing/scene_snapshots.h"
#include "scenes/robot_source.h"

namespace drawing {
namespace {

// what the handler keeps between frames
struct VideoState {
  const robot::Model* model = nullptr;
  render::RenderOptions options;
  std::vector<world::BodyDef> props;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<image::VideoWriter> video;  // the case being filmed
  std::optional<render::Camera> camera;
  render::Frame frame;
};

}  // namespace

scenes::VideoFn makeVideoWriter(const scenes::SceneDef& scene, const robot::Model& model, const std::string& folder) {
  auto state = std::make_shared<VideoState>();
  state->model = &model;
  if (!scenes::isBuiltinRobot(scene.robot))
    state->options.robot_folder = std::filesystem::path(scene.robot).parent_path().string();
  if (scene.world.ground.enabled) state->options.ground_height = scene.world.ground.height;
  state->props = scene.bodies;
  const scenes::SceneDef* s = &scene;
  return [state, s, folder](const scenes::CaseDef& c, long frame, const std::vector<robot::Pose>& X_WL,
                            const std::vector<robot::Pose>& X_WB) {
    VideoState& v = *state;
    if (frame < 0) {
      if (v.video) v.video->finish();
      v.video.reset();
      return;
    }
    if (frame == 0) {
      const world::CameraDef camera = scenes::videoCamera(*s, c);
      v.camera = render::Camera::create(camera);
      image::VideoDef video;
      video.width = camera.width;
      video.height = camera.height;
      video.fps = c.video->fps;
      v.video = std::make_unique<image::VideoWriter>(folder + "/" + scenes::videoFileName(c, camera.name), video);
    }
    if (!v.video) return;  // a frame of a case whose video could not start
    if (!v.renderer) v.renderer = std::make_unique<render::Renderer>(*v.model, v.props, v.options);
    v.renderer->render(X_WL, X_WB, *v.camera, render::RenderOutputs{}, v.frame);
    v.video->addFrame(v.frame.colour);
  };
}

}  // namespace drawing
