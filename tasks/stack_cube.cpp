// stack_cube, after ManiSkill's StackCube: two cubes on the ground at random places and yaws in front of the
// robot; success when cube A rests on cube B (centred within the half-diagonal of a face plus 5 mm, one edge above
// it within 5 mm), still (under 1 cm/s and 0.5 rad/s) and released (no robot link touching it). The scripted
// solution grasps A from above through the IK, lifts it, measures where it sits in the hand, carries it above B,
// lowers it onto B, opens the gripper and withdraws. The carry is planned (plan::planMotion) around B.
#include <cmath>
#include <random>

#include "plan/motion_planner.h"
#include "tasks/arm_script.h"
#include "tasks/task_registry.h"

namespace tasks {
namespace {

// yaw folded into [-pi/4, pi/4]: a cube looks the same every quarter turn
double cubeYaw(double yaw) { return yaw - M_PI / 2.0 * std::round(yaw / (M_PI / 2.0)); }

}  // namespace

TaskParams stackCubeParams() {
  return TaskParams(withEpisodeParams({
      {"cube_half_size", 0.02, "m", "half the edge of each cube", 0.01, 0.035},
      {"cube_mass", 0.1, "kg", "each cube's mass", 0.001, 2.0},
      {"cube_friction", 1.0, "", "Coulomb friction of the cubes", 0.0, 10.0},
      {"spawn_x", 0.5, "m", "x of the centre of the square the cubes are placed in", 0.2, 0.8},
      {"spawn_half_range", 0.1, "m", "half the side of that square", 0.0, 0.2},
      {"min_separation", 0.1, "m", "the least distance between the cubes' centres", 0.05, 0.3},
  }));
}

EpisodeOutcome runStackCube(const TaskRobot& robot, const TaskParams& params, unsigned seed, EpisodeLog* log) {
  EpisodeOutcome out;
  out.seed = seed;
  const double half = params["cube_half_size"], range = params["spawn_half_range"];
  // the placement from the seed alone: A and B at least min_separation apart (up to 100 draws, then the last)
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d centre(params["spawn_x"], 0.0, half);
  const auto draw = [&] { return Eigen::Vector3d(centre + Eigen::Vector3d(range * unit(rng), range * unit(rng), 0)); };
  const Eigen::Vector3d p_A = draw();
  Eigen::Vector3d p_B = draw();
  for (int k = 0; k < 100 && (p_B - p_A).norm() < params["min_separation"]; ++k) p_B = draw();
  const double yaw_A = M_PI / 4.0 * unit(rng), yaw_B = M_PI / 4.0 * unit(rng);
  out.object_start = p_A;
  out.goal = p_B + Eigen::Vector3d(0, 0, 2.0 * half);
  out.object_end = p_A;

  const std::unique_ptr<sim::World> world = episodeWorld(robot, params);
  const auto place = [](double yaw, const Eigen::Vector3d& p) {
    return robot::Pose::fromQuaternion(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())), p);
  };
  const Eigen::Vector3d half3 = Eigen::Vector3d::Constant(half);
  const double mass = params["cube_mass"], friction = params["cube_friction"];
  const int a = world->addRigidBody(boxBody("cube_a", half3, mass, friction, place(yaw_A, p_A)));
  world::BodyDef cube_b = boxBody("cube_b", half3, mass, friction, place(yaw_B, p_B));
  cube_b.rgba = Eigen::Vector4d(0.2, 0.7, 0.3, 1.0);  // green, as ManiSkill draws it
  const int b = world->addRigidBody(cube_b);
  const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
  bool stacked = false;
  std::vector<sim::ContactPoint> contacts;
  ArmScript arm(robot, *world, [&] {
    const std::vector<robot::Pose>& X = world->readBodyPoses();
    out.object_end = X[ia].p;
    out.goal = X[ib].p + Eigen::Vector3d(0, 0, 2.0 * half);
    const Eigen::Vector3d d = X[ia].p - X[ib].p;
    stacked = d.head<2>().norm() <= std::sqrt(2.0) * half + 0.005 && std::abs(d.z() - 2.0 * half) <= 0.005;
    if (stacked) {
      const sim::BodyVelocity v = world->bodyVelocity(a);
      stacked = v.v_WB.norm() <= 0.01 && v.w_WB.norm() <= 0.5;
    }
    if (stacked) {  // released: no link touches A
      world->readContacts(contacts);
      for (const sim::ContactPoint& c : contacts)
        if (c.a.kind == sim::ContactSide::Kind::Link && c.b.kind == sim::ContactSide::Kind::Body && c.b.index == a &&
            (c.distance <= 0.0 || c.normal_force > 0.0))  // touching, not only near
          stacked = false;
    }
    if (stacked && std::isnan(out.time_to_success)) out.time_to_success = world->time();
  }, log);

  const Eigen::Vector3d up(0, 0, 0.1);
  const double grasp_yaw = cubeYaw(yaw_A), place_yaw = cubeYaw(yaw_B);
  Eigen::VectorXd above, down, lifted, over, onto, away;
  if (!arm.reach(topDownGrasp(p_A + up, grasp_yaw), robot.home, above) ||
      !arm.reach(topDownGrasp(p_A, grasp_yaw), above, down)) {
    out.failure = "no_ik";
    return out;
  }
  const double closed = arm.grasp(above, down);
  arm.move(above, 0.6, 0.0);
  arm.hold(0.2, 0.0);
  // where A sits in the hand (tool frame T), so that A, not the tool, is put above B
  const robot::Pose X_WT = arm.toolPose();
  const Eigen::Vector3d p_TA = X_WT.R.transpose() * (world->readBodyPoses()[ia].p - X_WT.p);
  const auto toolFor = [&](const Eigen::Vector3d& p_WA) {
    const robot::Pose X = topDownGrasp(p_WA, place_yaw);
    return topDownGrasp(p_WA - X.R * p_TA, place_yaw);
  };
  const Eigen::Vector3d rest = p_B + Eigen::Vector3d(0, 0, 2.0 * half + 0.003);  // A's centre, 3 mm above B's top
  if (closed < half - 0.005 || p_TA.norm() > 2.0 * half) {
    out.failure = "dropped";
    out.duration = world->time();
    return out;
  }
  if (!arm.reach(toolFor(rest + up), above, over) || !arm.reach(toolFor(rest), over, onto) ||
      !arm.reach(topDownGrasp(X_WT.p + Eigen::Vector3d(p_B.x() - p_A.x(), p_B.y() - p_A.y(), 2.0 * half), place_yaw),
                 onto, away)) {
    out.failure = "no_ik";
    out.duration = world->time();
    return out;
  }
  // the carry over B planned around B and the ground (the held cube is left out: it hangs below the fingers,
  // which the path keeps clear of B)
  const int f = robot.finger;
  Eigen::VectorXd from = arm.target();
  from[f] = over[f] = closed;
  sim::CollisionCheckDef obstacles;
  obstacles.bodies.push_back(world->rigidBodies()[ib]);
  obstacles.bodies.back().X_WB = world->readBodyPoses()[ib];
  obstacles.bodies.push_back(groundSlab());
  sim::CollisionChecker checker(*robot.model, obstacles);
  plan::PlanDef how;
  how.seed = seed;
  how.velocity_scale = 0.5;  // a held cube is not swung at the arm's full speed
  const plan::PlanResult carry = plan::planMotion(*robot.model, checker, from, over, how);
  if (!carry.solved) {
    out.failure = "no_plan";
    out.duration = world->time();
    return out;
  }
  arm.follow(carry.timed, 0.0);
  arm.move(onto, 0.6, 0.0);
  arm.hold(0.2, 0.0);
  arm.hold(0.4, kFingerOpen);  // release
  arm.move(away, 0.6, kFingerOpen);
  arm.hold(0.4, kFingerOpen);
  out.duration = world->time();
  if (arm.diverged()) {
    out.failure = divergedFailure(*world);
  } else if (stacked) {
    out.success = true;
  } else {
    const double held = (arm.toolPose().p - out.object_end).norm();
    out.failure = out.object_end.z() < half + 0.005 && held > 2.0 * half ? "dropped" : "missed_goal";
  }
  return out;
}

}  // namespace tasks
