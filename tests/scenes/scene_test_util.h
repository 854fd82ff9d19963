// Helpers shared by the scene loader tests: scene text with a robot header, errors as text, scratch folders.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../io/io_test_util.h"
#include "scenes/scene_loader.h"

namespace scene_test {

/// The message of the SceneError that loading `yaml` as "scene.yaml" throws, "loaded" if none, or a note
/// naming any other exception (which a test then sees as a mismatch).
inline std::string loadError(const std::string& yaml, const std::string& base_dir = ".") {
  try {
    scenes::loadSceneString(yaml, "scene.yaml", base_dir);
    return "loaded";
  } catch (const scenes::SceneError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a SceneError: ") + e.what();
  }
}

/// The scene text `body` after a toy-arm robot section (two lines: the body starts on line 3).
inline std::string withRobot(const std::string& body) { return "robot:\n  urdf: toy_arm\n" + body; }

using io_test::readText;
using io_test::ScratchDir;

}  // namespace scene_test
