// Collision checking without a simulation: depths against obstacles, self-collisions of a folded arm, the pairs
// left out (adjacent, rigid, listed, sampled), and static bodies in a simulated world.
#include <catch2/catch.hpp>

#include "robot/urdf/urdf_loader.h"
#include "sim/collision_checker.h"
#include "sim/world.h"

using Catch::Matchers::Contains;

namespace {

// a ball of radius 0.1 on a slider along x
robot::Model slider() {
  return robot::loadUrdfString(R"(<robot name="slider">
  <link name="base"/>
  <link name="ball"><inertial><mass value="1"/><inertia ixx="0.004" iyy="0.004" izz="0.004" ixy="0" ixz="0" iyz="0"/>
    </inertial><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="x" type="prismatic"><parent link="base"/><child link="ball"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>)");
}

// three boxes of 1 m on two hinges about z: at q = (pi, pi) the last box lies back over the first
robot::Model folder() {
  const std::string box = R"(<collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.2 0.2"/></geometry></collision>)";
  return robot::loadUrdfString(R"(<robot name="folder">
  <link name="l1">)" + box + R"(</link><link name="l2">)" + box + R"(</link><link name="l3">)" + box + R"(</link>
  <joint name="j1" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
</robot>)");
}

world::BodyDef wall() {
  world::BodyDef b;
  b.name = "wall";
  b.geometry = robot::Geometry::box(Eigen::Vector3d(1, 1, 1));
  b.X_WB.p = Eigen::Vector3d(1, 0, 0);  // its face at x = 0.5
  b.is_static = true;
  return b;
}

}  // namespace

TEST_CASE("a link pushed into an obstacle is reported with its penetration depth", "[sim][collision]") {
  const robot::Model model = slider();
  sim::CollisionCheckDef def;
  def.bodies = {wall()};
  sim::CollisionChecker checker(model, def);
  CHECK_FALSE(checker.inCollision(Eigen::VectorXd::Constant(1, 0.3)));  // 0.1 m short of the face
  const std::vector<sim::CollisionPair>& pairs = checker.check(Eigen::VectorXd::Constant(1, 0.45));
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].a.kind == sim::CollisionSide::Kind::Link);
  CHECK(pairs[0].a.index == model.findLink("ball"));
  CHECK(pairs[0].b.kind == sim::CollisionSide::Kind::Body);
  CHECK(pairs[0].b.index == 0);
  CHECK(pairs[0].distance == Approx(-0.05).margin(1e-9));
  CHECK(pairs[0].p_W.x() == Approx(0.5).margin(1e-9));     // on the wall's face
  CHECK(pairs[0].n_W.x() == Approx(-1.0).margin(1e-9));    // from the wall towards the ball
  // a margin counts a near miss: 0.005 m short
  def.margin = 0.01;
  sim::CollisionChecker near(model, def);
  CHECK(near.inCollision(Eigen::VectorXd::Constant(1, 0.395)));
  CHECK_FALSE(near.inCollision(Eigen::VectorXd::Constant(1, 0.3)));
  // the same configuration checked again, after another, gives the same answer (no points kept between checks)
  CHECK(checker.check(Eigen::VectorXd::Constant(1, 0.45)).size() == 1);
  CHECK(checker.check(Eigen::VectorXd::Constant(1, -1.0)).empty());
}

TEST_CASE("an arm folded back onto itself collides with itself, its adjacent links left out", "[sim][collision]") {
  const robot::Model model = folder();
  sim::CollisionChecker checker(model, {});
  CHECK_FALSE(checker.inCollision(Eigen::Vector2d(0, 0)));
  const std::vector<sim::CollisionPair>& pairs = checker.check(Eigen::Vector2d(3.1, 3.1));
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].a.index == model.findLink("l1"));
  CHECK(pairs[0].b.index == model.findLink("l3"));
  CHECK(pairs[0].distance < 0);
  const std::vector<robot::DisabledCollision>& off = checker.disabledPairs();
  REQUIRE(off.size() == 2);
  CHECK(off[0].reason == "Adjacent");
  CHECK(off[1].reason == "Adjacent");
  // an SRDF's pair is left out too; without self-collision nothing of the robot is checked
  sim::CollisionCheckDef def;
  def.disabled = {robot::DisabledCollision{"l3", "l1", "User"}};
  CHECK_FALSE(sim::CollisionChecker(model, def).inCollision(Eigen::Vector2d(3.1, 3.1)));
  def.disabled = {};
  def.self = false;
  CHECK_FALSE(sim::CollisionChecker(model, def).inCollision(Eigen::Vector2d(3.1, 3.1)));
  def.disabled = {robot::DisabledCollision{"l3", "nose", ""}};
  CHECK_THROWS_WITH(sim::CollisionChecker(model, def), Contains("no link 'nose' in folder"));
}

TEST_CASE("sampling leaves out the link pairs that never collide", "[sim][collision]") {
  sim::CollisionCheckDef def;
  def.sample_pairs = 2000;
  // with hinges limited to +-1 rad the third box never reaches the first
  const std::string box = R"(<collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.2 0.2"/></geometry></collision>)";
  const robot::Model stiff = robot::loadUrdfString(R"(<robot name="stiff">
  <link name="l1">)" + box + R"(</link><link name="l2">)" + box + R"(</link><link name="l3">)" + box + R"(</link>
  <joint name="j1" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)");
  sim::CollisionChecker sampled(stiff, def);
  REQUIRE(sampled.disabledPairs().size() == 3);
  CHECK(sampled.disabledPairs()[2].link1 == "l1");
  CHECK(sampled.disabledPairs()[2].link2 == "l3");
  CHECK(sampled.disabledPairs()[2].reason == "Never");
  // the folding arm reaches: its pair stays checked
  CHECK(sim::CollisionChecker(folder(), def).disabledPairs().size() == 2);
}

TEST_CASE("a static body holds a free body up and does not move", "[sim][collision]") {
  const robot::Model model = slider();
  sim::World world(model, sim::WorldConfig{});
  world::BodyDef table = wall();
  table.X_WB.p = Eigen::Vector3d(3, 0, 0);
  world.addRigidBody(table);
  world::BodyDef cube;
  cube.name = "cube";
  cube.geometry = robot::Geometry::box(Eigen::Vector3d(0.1, 0.1, 0.1));
  cube.X_WB.p = Eigen::Vector3d(3, 0, 0.56);  // 1 cm over the table
  world.addRigidBody(cube);
  for (int i = 0; i < 480; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  const std::vector<robot::Pose>& X = world.readBodyPoses();
  CHECK(X[0].p == Eigen::Vector3d(3, 0, 0));
  CHECK(X[1].p.z() == Approx(0.55).margin(2e-3));
  table.name = "moving";
  table.v_WB = Eigen::Vector3d(1, 0, 0);
  CHECK_THROWS_WITH(world.addRigidBody(table), Contains("a static body cannot move"));
}
