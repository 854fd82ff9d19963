// What the task tests share: the panda of ../shared/robots (null where the folder is absent: those tests are
// skipped), parameters set from text, a file's text and a temporary folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

#include "robot/urdf/urdf_loader.h"
#include "tasks/task_registry.h"

namespace task_testing {

/// The panda's model and its task robot (panda_hand_tcp, panda_finger_joint1).
struct Panda {
  robot::Model model;
  tasks::TaskRobot arm;
};

/// The panda, loaded once; null without ../shared/robots.
inline const Panda* panda() {
  static const std::unique_ptr<Panda> p = []() -> std::unique_ptr<Panda> {
    const std::string robots = ROBOSANDBOX_SOURCE_DIR "/../shared/robots";
    const std::string urdf = robots + "/example-robot-data/robots/panda_description/urdf/panda.urdf";
    if (!std::ifstream(urdf)) return nullptr;
    robot::UrdfLoadOptions load;
    load.packages.package_paths = {robots};
    auto out = std::make_unique<Panda>(Panda{robot::loadUrdfFile(urdf, load), {}});
    out->arm = tasks::gripperArm(out->model, "panda_hand_tcp", "panda_finger_joint1");
    return out;
  }();
  return p.get();
}

/// A task's defaults with `settings` ("KEY=VALUE" each) applied.
inline tasks::TaskParams paramsOf(const tasks::TaskDef& task, std::initializer_list<const char*> settings) {
  tasks::TaskParams p = task.defaults();
  for (const char* s : settings) p.set(s);
  return p;
}

/// The whole text of the file at `path` ("" if it cannot be read).
inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A folder name of its own under the system's temporary folder, removed with all it holds at the end.
struct TempFolder {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("robosandbox_tasks_" + std::to_string(::getpid()) + "_" +
                                std::to_string(reinterpret_cast<std::uintptr_t>(this)));
  ~TempFolder() { std::filesystem::remove_all(path); }
};

}  // namespace task_testing
