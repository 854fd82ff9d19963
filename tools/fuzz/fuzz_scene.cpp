// libFuzzer target: scene text into the scene loader (scenes/scene_loader.h). Any text either becomes a scene or
// is refused with scenes::SceneError; a scene of a built-in robot is then checked against that robot, which
// also refuses only with SceneError. Another exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "robot/model/model.h"
#include "scenes/robot_source.h"
#include "scenes/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  scenes::SceneDef scene;
  try {
    // relative file names resolve in a folder that does not exist: the fuzzer never reads the machine's files
    scene = scenes::loadSceneString(yaml, "fuzz.yaml", "/nonexistent");
  } catch (const scenes::SceneError&) {
    return 0;
  }
  if (!scenes::isBuiltinRobot(scene.robot)) return 0;
  const robot::Model model = scenes::loadSceneRobot(scene.robot);
  try {
    scenes::checkSceneAgainstModel(scene, model);
  } catch (const scenes::SceneError&) {
  }
  return 0;
}
