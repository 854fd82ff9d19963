// pick_cube, after ManiSkill's PickCube: a cube on the ground at a random place and yaw in front of the robot, a
// random goal point above the ground; success when the cube's centre is within goal_tolerance of the goal. The
// scripted solution reaches above the cube through the IK, descends, closes the gripper's spring-damper drive,
// carries the cube to the goal and holds it there.
#include <cmath>
#include <random>

#include "tasks/arm_script.h"
#include "tasks/task_registry.h"

namespace tasks {

TaskParams pickCubeParams() {
  return TaskParams(withEpisodeParams({
      {"cube_half_size", 0.02, "m", "half the cube's edge", 0.005, 0.035},
      {"cube_mass", 0.1, "kg", "the cube's mass", 0.001, 2.0},
      {"cube_friction", 1.0, "", "Coulomb friction of the cube (Bullet multiplies it with the fingers' 0.5)", 0.0, 10.0},
      {"spawn_x", 0.5, "m", "x of the centre of the square the cube is placed in", 0.2, 0.8},
      {"spawn_half_range", 0.1, "m", "half the side of that square, also of the goal's", 0.0, 0.2},
      {"goal_max_height", 0.3, "m", "the goal's highest point above the cube's resting height", 0.0, 0.4},
      {"goal_tolerance", 0.025, "m", "how near the goal the cube's centre must be", 0.001, 0.2},
  }));
}

EpisodeOutcome runPickCube(const TaskRobot& robot, const TaskParams& params, unsigned seed, EpisodeLog* log) {
  EpisodeOutcome out;
  out.seed = seed;
  const double half = params["cube_half_size"], range = params["spawn_half_range"];
  // the placement from the seed alone: x, y, yaw of the cube, then the goal
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d centre(params["spawn_x"], 0.0, half);
  out.object_start = centre + Eigen::Vector3d(range * unit(rng), range * unit(rng), 0.0);
  const double yaw = M_PI / 4.0 * unit(rng);
  out.goal = centre + Eigen::Vector3d(range * unit(rng), range * unit(rng),
                                      params["goal_max_height"] * 0.5 * (1.0 + unit(rng)));
  out.object_end = out.object_start;

  const std::unique_ptr<sim::World> world = episodeWorld(robot, params);
  const int body = world->addRigidBody(
      boxBody("cube", Eigen::Vector3d::Constant(half), params["cube_mass"], params["cube_friction"],
              robot::Pose::fromQuaternion(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                                          out.object_start)));
  const double tolerance = params["goal_tolerance"];
  bool at_goal = false;
  ArmScript arm(robot, *world, [&] {
    out.object_end = world->readBodyPoses()[static_cast<std::size_t>(body)].p;
    at_goal = (out.object_end - out.goal).norm() <= tolerance;
    if (at_goal && std::isnan(out.time_to_success)) out.time_to_success = world->time();
  }, log);

  // the scripted solution's waypoints through the IK: above the cube, at it, at the goal
  Eigen::VectorXd above, down, carry;
  if (!arm.reach(topDownGrasp(out.object_start + Eigen::Vector3d(0, 0, 0.1), yaw), robot.home, above) ||
      !arm.reach(topDownGrasp(out.object_start, yaw), above, down) ||
      !arm.reach(topDownGrasp(out.goal, yaw), down, carry)) {
    out.failure = "no_ik";
    return out;
  }
  const double closed = arm.grasp(above, down);
  arm.move(carry, 1.5, 0.0);
  arm.hold(0.5, 0.0);  // settle at the goal
  out.duration = world->time();
  if (arm.diverged()) {
    out.failure = divergedFailure(*world);
  } else if (at_goal) {
    out.success = true;
  } else if (closed < half - 0.005) {
    out.failure = "dropped";  // the fingers closed past the cube's faces: it was never held
  } else {
    const double held = (arm.toolPose().p - out.object_end).norm();
    out.failure = held > 2.0 * half ? "dropped" : "missed_goal";
  }
  return out;
}

}  // namespace tasks
