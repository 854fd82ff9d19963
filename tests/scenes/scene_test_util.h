// Helpers shared by the scene loader tests: scene text with a robot header, errors as text, scratch folders.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

/// The bytes of the file at `path` (empty if it cannot be read).
inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh empty folder under the system's temporary folder, removed when the object goes.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("robosandbox_scene_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(++counter));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// The folder.
  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to the file `name` in the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

}  // namespace scene_test
