// The manipulation tasks the sandbox knows, each a seeded episode: its parameters, its robot, and the function
// that places the objects and the goal from the seed, runs the scripted solution and judges the outcome.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "tasks/task_params.h"

namespace tasks {

class EpisodeLog;

/// The robot a task drives: an arm with a two-finger gripper.
struct TaskRobot {
  const robot::Model* model = nullptr;  ///< fixed base at the world origin
  int tool_link = -1;                   ///< the link between the fingertips (Model::links() index), z along the fingers
  int finger = -1;                      ///< the q index of the finger joint (its mimic joint follows), m per finger
  Eigen::VectorXd home;                 ///< a configuration above the workspace the IK starts from (dof values)
};

/// The task robot of `model`: its tool link and finger joint by name, its home the middle of every limited
/// joint's range (0 for the others), which for an arm like the panda is upright, above the workspace.
/// @throws TaskError "--tool-link: ..." or "--finger-joint: ..." for a name the model does not have.
TaskRobot gripperArm(const robot::Model& model, const std::string& tool_link, const std::string& finger_joint);

/// How one episode ended.
struct EpisodeOutcome {
  unsigned seed = 0;
  bool success = false;
  /// s of simulated time until the success condition first held; NaN when it never did
  double time_to_success = std::numeric_limits<double>::quiet_NaN();
  /// empty on success, else "no_ik", "no_plan", "dropped", "missed_goal", "timeout" or a sentence
  std::string failure;
  double duration = 0;                                   ///< s simulated
  Eigen::Vector3d object_start = Eigen::Vector3d::Zero();  ///< m, world frame
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();          ///< m, world frame
  Eigen::Vector3d object_end = Eigen::Vector3d::Zero();    ///< m, world frame
};

/// One task.
struct TaskDef {
  std::string name;     ///< snake_case, the CLI's name
  std::string summary;  ///< one line
  std::function<TaskParams()> defaults;
  /// The episode of `seed`, logged into `log` if not null.
  std::function<EpisodeOutcome(const TaskRobot&, const TaskParams&, unsigned seed, EpisodeLog* log)> episode;

  /// Runs the episode of `seed`, offering its states to `log` (ended, not finished) if not null; never throws
  /// for a failed episode (the outcome says why); a log's write errors surface in EpisodeLog::finish.
  EpisodeOutcome run(const TaskRobot& robot, const TaskParams& params, unsigned seed,
                     EpisodeLog* log = nullptr) const {
    return episode(robot, params, seed, log);
  }
};

/// Every task, easiest first: pick_cube, stack_cube, peg_insertion.
const std::vector<TaskDef>& taskList();
/// The task named `name`, or null.
const TaskDef* findTask(const std::string& name);

/// pick_cube's parameters (tasks/pick_cube.cpp).
TaskParams pickCubeParams();
/// pick_cube: lift a randomly placed cube to a random goal position within goal_tolerance.
EpisodeOutcome runPickCube(const TaskRobot& robot, const TaskParams& params, unsigned seed, EpisodeLog* log);

/// stack_cube's parameters (tasks/stack_cube.cpp).
TaskParams stackCubeParams();
/// stack_cube: put cube A on cube B, released and resting.
EpisodeOutcome runStackCube(const TaskRobot& robot, const TaskParams& params, unsigned seed, EpisodeLog* log);

/// peg_insertion's parameters (tasks/peg_insertion.cpp).
TaskParams pegInsertionParams();
/// peg_insertion: push a peg into a box's hole from the side.
EpisodeOutcome runPegInsertion(const TaskRobot& robot, const TaskParams& params, unsigned seed, EpisodeLog* log);

}  // namespace tasks
