#include "tasks/task_registry.h"

namespace tasks {

const std::vector<TaskDef>& taskList() {
  static const std::vector<TaskDef> tasks = {
      {"pick_cube", "lift a randomly placed cube to a random goal position (ManiSkill's PickCube)", pickCubeParams,
       runPickCube},
  };
  return tasks;
}

const TaskDef* findTask(const std::string& name) {
  for (const TaskDef& t : taskList())
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace tasks
