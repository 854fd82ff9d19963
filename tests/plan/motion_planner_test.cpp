// Motion planning: a path around a wall that the straight line would cross, every segment collision-free at the
// resolution, timed within the limits, the same bytes for the same seed, a goal pose through the IK, failures
// that say why, and the plan written as a scene that loads back.
#include <catch2/catch.hpp>

#include "plan/motion_planner.h"
#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_writer.h"

using Catch::Matchers::Contains;

namespace {

// a planar two-link arm (links of 1 m along x, hinges about z) with a wall it must swing around
robot::Model arm() {
  const std::string box = R"(<collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.1 0.1"/></geometry></collision>)";
  return robot::loadUrdfString(R"(<robot name="planar"><link name="base"/>
  <link name="l1">)" + box + R"(</link><link name="l2">)" + box + R"(</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2"/></joint>
</robot>)");
}

// a post at (1.4, 0.9): the straight swing of the arm from +x-ish to +y-ish passes through it
sim::CollisionCheckDef wall() {
  sim::CollisionCheckDef def;
  world::BodyDef post;
  post.name = "post";
  post.is_static = true;
  post.geometry = robot::Geometry::box(Eigen::Vector3d(0.3, 0.3, 1));
  post.X_WB.p = Eigen::Vector3d(1.3, 1.0, 0);
  def.bodies = {post};
  return def;
}

}  // namespace

TEST_CASE("the planner finds a path around a post that the straight line would hit", "[plan]") {
  const robot::Model model = arm();
  sim::CollisionChecker checker(model, wall());
  const Eigen::Vector2d start(-0.2, 0.3), goal(1.9, -0.3);
  // the straight line collides somewhere
  bool straight_hits = false;
  for (int k = 0; k <= 100; ++k) straight_hits |= checker.inCollision(start + (goal - start) * (k / 100.0));
  REQUIRE(straight_hits);
  const plan::PlanResult r = plan::planMotion(model, checker, start, goal);
  INFO(r.message);
  REQUIRE(r.solved);
  CHECK(r.path.front() == Eigen::VectorXd(start));
  CHECK(r.path.back() == Eigen::VectorXd(goal));
  CHECK(r.path.size() >= 3);
  // every timed sample and the states between them at the resolution are free
  for (std::size_t k = 1; k < r.timed.q.size(); ++k) {
    const Eigen::VectorXd a = r.timed.q[k - 1], b = r.timed.q[k];
    const int steps = static_cast<int>(std::ceil((b - a).norm() / 0.01)) + 1;
    for (int s = 0; s <= steps; ++s) REQUIRE_FALSE(checker.inCollision(a + (b - a) * (double(s) / steps)));
  }
  // within the limits: 2 rad/s, 4 rad/s^2, by finite differences of the samples
  CHECK(r.timed.peak_velocity_ratio <= 1.0);
  CHECK(r.timed.peak_acceleration_ratio <= 1.0);
  for (std::size_t k = 1; k < r.timed.q.size(); ++k) {
    const double dt = r.timed.times[k] - r.timed.times[k - 1];
    REQUIRE(dt > 0);
    CHECK(((r.timed.q[k] - r.timed.q[k - 1]) / dt).cwiseAbs().maxCoeff() <= 2.0 * 1.02);
  }
  CHECK(r.timed.times.back() == Approx(r.timed.duration));
  CHECK(r.timed.q.back() == Eigen::VectorXd(goal));
}

TEST_CASE("the same seed gives the same path, another seed may not", "[plan]") {
  const robot::Model model = arm();
  sim::CollisionChecker c1(model, wall()), c2(model, wall());
  const Eigen::Vector2d start(-0.2, 0.3), goal(1.9, -0.3);
  plan::PlanDef def;
  def.seed = 7;
  const plan::PlanResult a = plan::planMotion(model, c1, start, goal, def);
  const plan::PlanResult b = plan::planMotion(model, c2, start, goal, def);
  REQUIRE(a.solved);
  REQUIRE(b.solved);
  REQUIRE(a.timed.q.size() == b.timed.q.size());
  for (std::size_t k = 0; k < a.timed.q.size(); ++k) CHECK(a.timed.q[k] == b.timed.q[k]);
}

TEST_CASE("the planner reaches a goal pose through the inverse kinematics", "[plan]") {
  const robot::Model model = arm();
  sim::CollisionChecker checker(model, wall());
  const Eigen::Vector2d q_goal(1.9, -0.3);
  const robot::Pose X = robot::computeLinkPoses(model, q_goal)[static_cast<std::size_t>(model.findLink("l2"))];
  plan::PlanDef def;
  def.ik.position_only = true;
  const plan::PlanResult r = plan::planToPose(model, checker, Eigen::Vector2d(-0.2, 0.3), model.findLink("l2"), X, def);
  INFO(r.message);
  REQUIRE(r.solved);
  const robot::Pose reached = robot::computeLinkPoses(model, r.goal)[static_cast<std::size_t>(model.findLink("l2"))];
  CHECK((reached.p - X.p).norm() < 1e-6);
  CHECK_FALSE(checker.inCollision(r.goal));
}

TEST_CASE("planning says why it failed, and refuses bad settings", "[plan]") {
  const robot::Model model = arm();
  sim::CollisionChecker checker(model, wall());
  // the second link inside the post
  const plan::PlanResult in = plan::planMotion(model, checker, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1.2));
  CHECK_FALSE(in.solved);
  CHECK_THAT(in.message, Contains("the goal collides"));
  const plan::PlanResult out = plan::planMotion(model, checker, Eigen::Vector2d(0, 2.9), Eigen::Vector2d(0, 0));
  CHECK_THAT(out.message, Contains("the start is outside the joint limits at j2"));
  plan::PlanDef def;
  def.planner = "Teleport";
  CHECK_THROWS_WITH(plan::planMotion(model, checker, Eigen::Vector2d(0, 0), Eigen::Vector2d(0.1, 0), def),
                    Contains("unknown planner 'Teleport' (planners: RRTConnect, RRT,"));
}

TEST_CASE("a plan written as a scene loads back with its trajectory", "[plan][scenes]") {
  scenes::SceneDef scene;
  scene.name = "plan";
  scene.robot = "toy_arm";
  world::BodyDef post;
  post.name = "post_1";
  post.is_static = true;
  post.X_WB.p = Eigen::Vector3d(1, 2, 0.5);
  scene.bodies = {post};
  scenes::CaseDef c;
  c.name = "plan";
  c.mode = scenes::CaseMode::Trajectory;
  c.interpolation = scenes::Interpolation::Linear;
  for (int k = 0; k < 3; ++k) {
    scenes::Waypoint w;
    w.time = 0.1 * k;
    w.q = Eigen::Vector3d(0.1 * k, 0.2, 1.0 / 3.0);
    c.waypoints.push_back(w);
  }
  c.steps = 100;
  scene.cases = {c};
  const scenes::SceneDef back = scenes::loadSceneString(scenes::sceneYaml(scene), "plan.yaml", ".");
  REQUIRE(back.bodies.size() == 1);
  CHECK(back.bodies[0].name == "post_1");
  CHECK(back.bodies[0].is_static);
  CHECK(back.bodies[0].X_WB.p == post.X_WB.p);
  REQUIRE(back.cases.size() == 1);
  CHECK(back.cases[0].interpolation == scenes::Interpolation::Linear);
  REQUIRE(back.cases[0].waypoints.size() == 3);
  CHECK(back.cases[0].waypoints[2].time == 0.2);
  CHECK(back.cases[0].waypoints[1].q == c.waypoints[1].q);  // shortest exact numbers: the same doubles
  CHECK(back.cases[0].steps == 100);
}
