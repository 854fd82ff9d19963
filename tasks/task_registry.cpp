#include "tasks/task_registry.h"

namespace tasks {

TaskRobot gripperArm(const robot::Model& model, const std::string& tool_link, const std::string& finger_joint) {
  TaskRobot arm;
  arm.model = &model;
  arm.tool_link = model.findLink(tool_link);
  if (arm.tool_link < 0) throw TaskError("--tool-link: no link '" + tool_link + "' in the robot");
  arm.home = Eigen::VectorXd::Zero(model.dof());
  for (int qi = 0; qi < model.dof(); ++qi) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(model.movableJoints()[static_cast<std::size_t>(qi)])];
    if (j.name == finger_joint) arm.finger = qi;
    arm.home[qi] = j.limited() ? 0.5 * (j.lower + j.upper) : 0.0;
  }
  if (arm.finger < 0) throw TaskError("--finger-joint: no movable joint '" + finger_joint + "' in q");
  return arm;
}

const std::vector<TaskDef>& taskList() {
  static const std::vector<TaskDef> tasks = {
      {"pick_cube", "lift a randomly placed cube to a random goal position (ManiSkill's PickCube)", pickCubeParams,
       runPickCube},
      {"stack_cube", "put a cube on another, released and resting (ManiSkill's StackCube)", stackCubeParams,
       runStackCube},
      {"peg_insertion", "insert a peg into a box's hole from the side (ManiSkill's PegInsertionSide)",
       pegInsertionParams, runPegInsertion},
  };
  return tasks;
}

const TaskDef* findTask(const std::string& name) {
  for (const TaskDef& t : taskList())
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace tasks
