// peg_insertion, after ManiSkill's PegInsertionSide: a square peg lies on the ground at a random place and yaw;
// a box standing at a random place and yaw has a square hole through it, horizontal, a clearance wider than the
// peg on every side. Success when the peg's head (the centre of its +x end) is insert_depth past the hole's
// entrance and within its cross-section. The scripted solution grasps the peg from above at its centre,
// lifts it, measures where it sits in the hand, aligns it with the hole in front of the entrance through the
// IK, and pushes it in along the hole's axis in short straight steps.
#include <cmath>
#include <random>

#include "tasks/arm_script.h"
#include "tasks/task_registry.h"

namespace tasks {
namespace {

robot::Pose yawed(double yaw, const Eigen::Vector3d& p) {
  return robot::Pose::fromQuaternion(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())), p);
}

}  // namespace

TaskParams pegInsertionParams() {
  return TaskParams(withEpisodeParams({
      {"peg_half_length", 0.1, "m", "half the peg's length (along its x)", 0.05, 0.15},
      {"peg_half_width", 0.02, "m", "half the side of the peg's square cross-section", 0.01, 0.03},
      {"peg_mass", 0.1, "kg", "the peg's mass", 0.001, 1.0},
      {"peg_friction", 1.0, "", "Coulomb friction of the peg", 0.0, 10.0},
      {"peg_spinning_friction", 0.002, "m", "the peg's torsional friction, which keeps it from pivoting in the fingers",
       0.0, 0.05},
      {"clearance", 0.003, "m", "the hole's half-width less the peg's", 0.0005, 0.02},
      {"hole_height", 0.1, "m", "the hole's axis above the ground", 0.06, 0.3},
      {"box_depth", 0.1, "m", "the box's length along the hole", 0.02, 0.2},
      {"wall", 0.03, "m", "the box's wall thickness around the hole", 0.005, 0.1},
      {"insert_depth", 0.03, "m", "how far past the entrance the peg's head must be", 0.0, 0.15},
      {"peg_x", 0.45, "m", "x of the centre of the square the peg is placed in", 0.2, 0.7},
      {"peg_y", -0.2, "m", "y of that centre", -0.4, 0.4},
      {"box_x", 0.5, "m", "x of the centre of the square the box is placed in", 0.2, 0.7},
      {"box_y", 0.25, "m", "y of that centre", -0.4, 0.4},
      {"spawn_half_range", 0.05, "m", "half the side of both squares", 0.0, 0.1},
      {"yaw_range", M_PI / 8.0, "rad", "how far the peg's and the hole's yaws are from +y", 0.0, M_PI / 4.0},
  }));
}

EpisodeOutcome runPegInsertion(const TaskRobot& robot, const TaskParams& params, unsigned seed, EpisodeLog* log) {
  EpisodeOutcome out;
  out.seed = seed;
  const double L = params["peg_half_length"], r = params["peg_half_width"], r_hole = r + params["clearance"];
  const double height = params["hole_height"], depth = params["box_depth"], wall = params["wall"];
  const double range = params["spawn_half_range"], yaw_range = params["yaw_range"];
  // the placement from the seed alone: the peg's x, y, yaw, then the box's
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d p_peg(params["peg_x"] + range * unit(rng), params["peg_y"] + range * unit(rng), r);
  const double yaw_peg = M_PI / 2.0 + yaw_range * unit(rng);
  const Eigen::Vector3d p_box(params["box_x"] + range * unit(rng), params["box_y"] + range * unit(rng), 0.0);
  const double yaw_hole = M_PI / 2.0 + yaw_range * unit(rng);
  // the hole's frame H: at the entrance's centre, x along the hole into the box, z up
  const Eigen::Vector3d u_W(std::cos(yaw_hole), std::sin(yaw_hole), 0);  // the hole's axis, world frame
  const robot::Pose X_WH = yawed(yaw_hole, p_box + Eigen::Vector3d(0, 0, height) - 0.5 * depth * u_W);
  out.object_start = p_peg + L * Eigen::Vector3d(std::cos(yaw_peg), std::sin(yaw_peg), 0);
  out.goal = X_WH.p + params["insert_depth"] * u_W;
  out.object_end = out.object_start;

  const std::unique_ptr<sim::World> world = episodeWorld(robot, params);
  world::BodyDef peg_def =
      boxBody("peg", Eigen::Vector3d(L, r, r), params["peg_mass"], params["peg_friction"], yawed(yaw_peg, p_peg));
  peg_def.spinning_friction = params["peg_spinning_friction"];
  const int peg = world->addRigidBody(peg_def);
  // the box: four static walls around the hole, in H from the entrance (x = 0) to the back (x = depth)
  const auto addWall = [&](const std::string& name, double y0, double y1, double z0, double z1) {
    world::BodyDef w = boxBody(name, 0.5 * Eigen::Vector3d(depth, y1 - y0, z1 - z0), 1.0, 0.5,
                               X_WH * robot::Pose::fromQuaternion(Eigen::Quaterniond::Identity(),
                                                                  0.5 * Eigen::Vector3d(depth, y0 + y1, z0 + z1)));
    w.is_static = true;
    w.rgba = Eigen::Vector4d(0.6, 0.45, 0.3, 1.0);
    world->addRigidBody(w);
  };
  addWall("box_bottom", -r_hole - wall, r_hole + wall, -height, -r_hole);
  addWall("box_top", -r_hole - wall, r_hole + wall, r_hole, r_hole + wall);
  addWall("box_left", r_hole, r_hole + wall, -r_hole, r_hole);
  addWall("box_right", -r_hole - wall, -r_hole, -r_hole, r_hole);

  const auto ip = static_cast<std::size_t>(peg);
  const double insert = params["insert_depth"];
  bool inserted = false;
  ArmScript arm(robot, *world, [&] {
    const robot::Pose& X_WP = world->readBodyPoses()[ip];
    out.object_end = X_WP.p + L * X_WP.R.col(0);  // the head
    const Eigen::Vector3d head_H = X_WH.R.transpose() * (out.object_end - X_WH.p);
    inserted = head_H.x() >= insert && std::abs(head_H.y()) <= r_hole && std::abs(head_H.z()) <= r_hole;
    if (inserted && std::isnan(out.time_to_success)) out.time_to_success = world->time();
  }, log);

  // grasped at its centre of mass, where its weight does not pivot it in the fingers; a peg too short to keep
  // the hand 6 cm clear of the box at the end of the push is grasped that much behind it
  const double pre = 0.05, end = insert + 0.01;  // m before the entrance to align; m past it to stop
  const double back = std::max(0.0, end + 0.06 - L);
  const Eigen::Vector3d grasp = p_peg - back * Eigen::Vector3d(std::cos(yaw_peg), std::sin(yaw_peg), 0);
  const Eigen::Vector3d up(0, 0, 0.1);
  Eigen::VectorXd above, down, lifted;
  if (!arm.reach(topDownGrasp(grasp + up, yaw_peg), robot.home, above) ||
      !arm.reach(topDownGrasp(grasp, yaw_peg), above, down) ||
      !arm.reach(topDownGrasp(grasp + Eigen::Vector3d(0, 0, height + 0.05), yaw_peg), above, lifted)) {
    out.failure = "no_ik";
    return out;
  }
  const double closed = arm.grasp(above, down);
  arm.move(lifted, 0.8, 0.0);
  arm.hold(0.2, 0.0);
  // where the peg sits in the hand (tool frame T), so that the peg, not the tool, is aligned with the hole
  robot::Pose X_TP = arm.toolPose().inverse() * world->readBodyPoses()[ip];
  if (closed < r - 0.005 || X_TP.p.norm() > L) {
    out.failure = "dropped";
    out.duration = world->time();
    return out;
  }
  // the tool's pose that puts the peg along the hole's axis with its head at `x` along it from the entrance
  const auto toolAt = [&](double x) {
    return X_WH * robot::Pose::fromQuaternion(Eigen::Quaterniond::Identity(), Eigen::Vector3d(x - L, 0, 0)) *
           X_TP.inverse();
  };
  constexpr int kPushes = 6;
  std::vector<Eigen::VectorXd> path(kPushes + 1);
  // aligned in front of the entrance, then again (up to three times) with the peg's place in the hand measured
  // anew, until its head is within 0.3 mm of the axis and the peg within 0.26 degrees of parallel
  bool ok = arm.reach(toolAt(-pre), lifted, path[0]);
  if (ok) {
    arm.move(path[0], 1.5, 0.0);
    arm.hold(0.3, 0.0);
  }
  for (int k = 0; k < 3 && ok; ++k) {
    const robot::Pose X_WP = world->readBodyPoses()[ip];
    X_TP = arm.toolPose().inverse() * X_WP;
    const Eigen::Vector3d head_H = X_WH.R.transpose() * (X_WP.p + L * X_WP.R.col(0) - X_WH.p);
    if (head_H.tail<2>().norm() < 3e-4 && X_WP.R.col(0).dot(u_W) > 1.0 - 1e-5) break;
    ok = arm.reach(toolAt(-pre), path[0], path[0]);
    if (!ok) break;
    arm.move(path[0], 0.3, 0.0);
    arm.hold(0.2, 0.0);
  }
  for (int k = 1; k <= kPushes && ok; ++k)
    ok = arm.reach(toolAt(-pre + (end + pre) * k / kPushes), path[static_cast<std::size_t>(k - 1)],
                   path[static_cast<std::size_t>(k)]);
  if (!ok) {
    out.failure = "no_ik";
    out.duration = world->time();
    return out;
  }
  for (int k = 1; k <= kPushes; ++k) arm.move(path[static_cast<std::size_t>(k)], 0.25, 0.0);  // push in
  arm.hold(0.5, 0.0);
  out.duration = world->time();
  if (arm.diverged()) {
    out.failure = divergedFailure(*world);
  } else if (inserted) {
    out.success = true;
  } else {
    const robot::Pose X_WP = world->readBodyPoses()[ip];
    const robot::Pose X_TP_end = arm.toolPose().inverse() * X_WP;
    out.failure = (X_TP_end.p - X_TP.p).norm() > 0.5 * L ? "dropped" : "missed_goal";
  }
  return out;
}

}  // namespace tasks
