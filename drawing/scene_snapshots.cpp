#include "drawing/scene_snapshots.h"

#include <filesystem>
#include <memory>

#include "io/atomic_file.h"
#include "scenes/snapshots.h"
#include "scenes/robot_source.h"
#include "image/png.h"
#include "render/renderer.h"

namespace drawing {

scenes::SnapshotFn makeSnapshotWriter(const scenes::SceneDef& scene, const robot::Model& model,
                                      const std::string& folder) {
  if (!scene.output.images) return {};
  std::vector<world::CameraDef> cameras = scene.cameras;
  if (cameras.empty()) cameras.push_back(world::CameraDef{});
  // the cameras are checked now, so that a bad one fails the scene before it runs
  auto checked = std::make_shared<std::vector<std::pair<std::string, render::Camera>>>();
  for (const world::CameraDef& c : cameras) checked->emplace_back(c.name, render::Camera::create(c));
  auto renderer = std::make_shared<std::unique_ptr<render::Renderer>>();
  const robot::Model* m = &model;
  render::RenderOptions options;
  if (!scenes::isBuiltinRobot(scene.robot))
    options.robot_folder = std::filesystem::path(scene.robot).parent_path().string();
  if (scene.world.ground.enabled) options.ground_height = scene.world.ground.height;
  auto props = std::make_shared<const std::vector<world::BodyDef>>(scene.bodies);
  auto frame = std::make_shared<render::Frame>();
  auto png = std::make_shared<std::string>();
  return [checked, renderer, m, folder, options, props, frame, png](const scenes::CaseDef& c, long step,
                                                               const std::vector<robot::Pose>& X_WL,
                                                               const std::vector<robot::Pose>& X_WB) {
    if (!*renderer) *renderer = std::make_unique<render::Renderer>(*m, *props, options);
    for (const auto& [name, camera] : *checked) {
      (*renderer)->render(X_WL, X_WB, camera, render::RenderOutputs{}, *frame);
      image::encodePng(frame->colour, *png);
      io::writeFileAtomically(folder + "/" + scenes::snapshotFileName(c, step, name), *png,
                              io::ExistingPath::Replace);
    }
  };
}

}  // namespace drawing
