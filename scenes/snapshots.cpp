#include "scenes/snapshots.h"

#include <algorithm>
#include <cmath>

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
  for (const SceneCamera& camera : scene.cameras) cameras.push_back(camera.name);
  if (cameras.empty()) cameras.push_back(SceneCamera{}.name);  // the snapshot handler's default camera
  std::vector<std::string> files;
  for (const CaseDef& c : scene.cases)
    for (const long step : snapshotSteps(c, scene.world.timestep))
      for (const std::string& camera : cameras) files.push_back(snapshotFileName(c, step, camera));
  return files;
}

}  // namespace scenes
