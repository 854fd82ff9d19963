// The panda of ../shared/robots for the task tests (null where the folder is absent: those tests are skipped).
#pragma once

#include <fstream>
#include <memory>
#include <string>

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

}  // namespace task_testing
