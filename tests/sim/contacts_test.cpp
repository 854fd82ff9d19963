// Contacts read back from the world: who touches whom, where, and with what force.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

namespace {

// a fixed-base post far from the boxes, so that only the boxes and the ground touch
const char* kPost = R"(<robot name="post">
  <link name="post">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 2"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
</robot>)";

// a floating crate whose collision sits on a child link welded under it
const char* kCrate = R"(<robot name="crate">
  <link name="lid">
    <inertial><mass value="1"/><inertia ixx="0.05" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="weld" type="fixed"><parent link="lid"/><child link="bottom"/><origin xyz="0 0 -0.2"/></joint>
  <link name="bottom">
    <inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.4 0.6 0.2"/></geometry></collision>
  </link>
</robot>)";

world::BodyDef box(const std::string& name, double mass, const Eigen::Vector3d& p) {
  world::BodyDef b;
  b.name = name;
  b.mass = mass;
  b.geometry = robot::Geometry::box(Eigen::Vector3d(0.3, 0.3, 0.3));
  b.X_WB.p = p;
  return b;
}

}  // namespace

TEST_CASE("boxes resting on the ground show normal forces that sum to their weight within 1%", "[sim][contacts]") {
  const robot::Model post = robot::loadUrdfString(kPost);
  sim::WorldConfig c;
  c.joint_motors = false;
  c.ground.enabled = true;
  sim::World world(post, c);
  world.addRigidBody(box("light", 1.5, Eigen::Vector3d(0, 0, 0.15)));
  world.addRigidBody(box("heavy", 40.0, Eigen::Vector3d(1, 0, 0.15)));
  world.addRigidBody(box("on_top", 3.0, Eigen::Vector3d(1, 0, 0.45)));
  for (int i = 0; i < 480; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  std::vector<sim::ContactPoint> contacts;
  world.readContacts(contacts);
  REQUIRE(contacts.size() == static_cast<size_t>(world.contactPointCount()));
  double on_ground[3] = {0, 0, 0}, stack = 0;
  for (const sim::ContactPoint& k : contacts) {
    REQUIRE(k.a.kind == sim::ContactSide::Kind::Body);  // bodies come before the ground
    CHECK(k.normal_force >= 0.0);
    CHECK(std::abs(k.n_W.norm() - 1.0) < 1e-9);
    if (k.b.kind == sim::ContactSide::Kind::Ground) {
      on_ground[k.a.index] += k.normal_force;
      CHECK(k.n_W.isApprox(Eigen::Vector3d::UnitZ(), 1e-9));  // from the ground up into the box
      CHECK(std::abs(k.p_W.z()) < 1e-2);
    } else {
      REQUIRE(k.b.kind == sim::ContactSide::Kind::Body);
      CHECK(k.a.index == 1);  // heavy (index 1) before on_top (index 2)
      CHECK(k.b.index == 2);
      CHECK(k.n_W.z() < -0.99);  // pushes the lower box down
      stack += k.normal_force;
    }
  }
  const double g = 9.81;
  CHECK(on_ground[0] == Approx(1.5 * g).epsilon(0.01));
  CHECK(on_ground[1] == Approx(43.0 * g).epsilon(0.01));
  CHECK(on_ground[2] == 0.0);
  CHECK(stack == Approx(3.0 * g).epsilon(0.01));
}

TEST_CASE("a contact on a link welded into its parent's body is named after that link", "[sim][contacts]") {
  const robot::Model crate = robot::loadUrdfString(kCrate);
  sim::WorldConfig c;
  c.fixed_base = false;
  c.ground.enabled = true;
  c.X_WR.p = Eigen::Vector3d(0, 0, 0.31);
  sim::World world(crate, c);
  for (int i = 0; i < 480; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  std::vector<sim::ContactPoint> contacts;
  world.readContacts(contacts);
  REQUIRE(!contacts.empty());
  double total = 0;
  for (const sim::ContactPoint& k : contacts) {
    CHECK(k.a.kind == sim::ContactSide::Kind::Link);
    CHECK(crate.links()[k.a.index].name == "bottom");
    CHECK(k.b.kind == sim::ContactSide::Kind::Ground);
    total += k.normal_force;
  }
  CHECK(total == Approx(3.0 * 9.81).epsilon(0.01));
}

TEST_CASE("a box sliding on the ground reports the friction Bullet's pyramid applies, at least mu N",
          "[sim][contacts]") {
  const robot::Model post = robot::loadUrdfString(kPost);
  sim::WorldConfig c;
  c.joint_motors = false;
  c.ground.enabled = true;
  c.ground.friction = 0.5;
  sim::World world(post, c);
  world::BodyDef b = box("slider", 2.0, Eigen::Vector3d(0, 0, 0.15));
  b.friction = 0.6;  // Bullet multiplies the two: mu = 0.3
  b.v_WB = Eigen::Vector3d(3, 0, 0);
  world.addRigidBody(b);
  const double mu = 0.3, dt = c.timestep;
  std::vector<sim::ContactPoint> contacts;
  double x_prev = 0, v_start = 0, v_end = 0;
  for (int i = 0; i < 60; ++i) {
    REQUIRE(world.step() == sim::StepStatus::Ok);
    const double x = world.readBodyPoses()[0].p.x();
    if (i == 20) v_start = (x - x_prev) / dt;
    v_end = (x - x_prev) / dt;
    x_prev = x;
    if (i < 20) continue;
    world.readContacts(contacts);
    for (const sim::ContactPoint& k : contacts) {
      // Bullet clamps each of two friction directions to mu N on its own: the force lies between mu N (one
      // direction saturated) and sqrt(2) mu N (both)
      CHECK(k.friction_force >= mu * k.normal_force * (1 - 1e-6));
      CHECK(k.friction_force <= std::sqrt(2.0) * mu * k.normal_force * (1 + 1e-6));
    }
  }
  REQUIRE(v_end > 2.0);  // still sliding
  // the deceleration along the motion is mu g: the sideways share cancels over the steps
  CHECK((v_start - v_end) / (39 * dt) == Approx(mu * 9.81).epsilon(0.03));
}

TEST_CASE("a free body whose state leaves the finite numbers makes the step report it, naming the body",
          "[sim][divergence]") {
  const robot::Model post = robot::loadUrdfString(kPost);
  sim::WorldConfig c;
  c.ground.enabled = true;
  sim::World world(post, c);
  world.addRigidBody(box("calm", 1.0, Eigen::Vector3d(0, 0, 0.15)));
  world::BodyDef wild = box("wild", 1.0, Eigen::Vector3d(1, 0, 0.15));
  wild.v_WB = Eigen::Vector3d(1e300, 0, -1e300);
  world.addRigidBody(wild);
  sim::StepStatus status = sim::StepStatus::Ok;
  for (int i = 0; i < 10 && status == sim::StepStatus::Ok; ++i) status = world.step();
  CHECK(status == sim::StepStatus::NonFinite);
  CHECK_THAT(world.divergence(), Catch::StartsWith("body 'wild' at "));
}
