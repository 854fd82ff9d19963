#include "scenes/snapshots.h"

#include <stdexcept>

#include <algorithm>
#include <cmath>

#include "scenes/scene_loader.h"
#include "scenes/yaml_fields.h"

namespace scenes {

std::vector<long> snapshotSteps(const CaseDef& c, double timestep) {
  std::vector<long> steps;
  if (c.snapshot_every > 0)
    for (long step = 0; step <= c.steps; step += c.snapshot_every) steps.push_back(step);
  for (double t : c.snapshot_times) {
    const long step = std::lround(t / timestep);
    if (step >= 0 && step <= c.steps) steps.push_back(step);
  }
  if (c.snapshot_at_end) steps.push_back(c.steps);
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

std::string snapshotFileName(const CaseDef& c, long step, const std::string& camera) {
  return c.name + "_" + std::to_string(step) + "_" + camera + ".png";
}

std::vector<std::string> snapshotFileNames(const SceneDef& scene) {
  std::vector<std::string> cameras;
  for (const world::CameraDef& camera : scene.cameras) cameras.push_back(camera.name);
  if (cameras.empty()) cameras.push_back(world::CameraDef{}.name);  // the snapshot handler's default camera
  std::vector<std::string> files;
  for (const CaseDef& c : scene.cases)
    for (const long step : snapshotSteps(c, scene.world.timestep))
      for (const std::string& camera : cameras) files.push_back(snapshotFileName(c, step, camera));
  return files;
}

world::CameraDef videoCamera(const SceneDef& scene, const CaseDef& c) {
  if (!c.video || c.video->camera.empty()) return scene.cameras.empty() ? world::CameraDef{} : scene.cameras.front();
  for (const world::CameraDef& camera : scene.cameras)
    if (camera.name == c.video->camera) return camera;
  throw std::out_of_range("case '" + c.name + "': no camera '" + c.video->camera + "'");
}

std::string videoFileName(const CaseDef& c, const std::string& camera) { return c.name + "_" + camera + ".mp4"; }

std::vector<std::string> videoFileNames(const SceneDef& scene) {
  std::vector<std::string> files;
  for (const CaseDef& c : scene.cases)
    if (c.video) files.push_back(videoFileName(c, videoCamera(scene, c).name));
  return files;
}

std::vector<long> videoFrameSteps(const CaseDef& c, double timestep) {
  std::vector<long> steps;
  if (!c.video) return steps;
  const double end = c.steps * timestep;
  for (long k = 0; k / double(c.video->fps) <= end + 0.5 * timestep; ++k)
    steps.push_back(std::min<long>(c.steps, std::lround(k / double(c.video->fps) / timestep)));
  return steps;
}

void checkVideos(SceneDef& scene, bool every_case) {
  for (CaseDef& c : scene.cases) {
    if (!c.video && every_case) c.video = VideoRequest{"", 30, {}};
    if (!c.video) continue;
    const SourceMark at = c.video->mark.line > 0 ? c.video->mark : c.mark;
    std::vector<std::string> names;
    for (const world::CameraDef& camera : scene.cameras) names.push_back(camera.name);
    if (!c.video->camera.empty() && std::find(names.begin(), names.end(), c.video->camera) == names.end())
      throw SceneError(scene.source, at,
                       "case '" + c.name + "': video: no camera '" + c.video->camera + "'" +
                           (names.empty() ? std::string(" (the scene has no cameras)")
                                          : " (the cameras are " + yaml_fields::joinNames(names) + ")"));
    const world::CameraDef camera = videoCamera(scene, c);
    if (camera.width % 2 || camera.height % 2)
      throw SceneError(scene.source, at,
                       "case '" + c.name + "': video: camera '" + camera.name + "' is " + std::to_string(camera.width) +
                           "x" + std::to_string(camera.height) + " pixels; a video needs an even width and height");
  }
}

}  // namespace scenes
