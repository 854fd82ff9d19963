// Robot links' contact materials: friction and restitution set per link change how a free body slides on and
// bounces off the link, and bad values are refused naming the link.
#include <catch2/catch.hpp>

#include <algorithm>

#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

namespace {

// a fixed-base slab, its top face at z = 0.55, 2 m square
const char* kSlab = R"(<robot name="slab">
  <link name="slab">
    <inertial><mass value="10"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.5"/><geometry><box size="2 2 0.1"/></geometry></collision>
  </link>
</robot>)";

// a world of the slab with one free body: a box sliding along x at 1 m/s, or a ball dropped from 0.3 m
struct Slab {
  robot::Model model = robot::loadUrdfString(kSlab);
  std::unique_ptr<sim::World> world;
  explicit Slab(bool sliding) {
    sim::WorldConfig c;
    c.joint_motors = false;
    world = std::make_unique<sim::World>(model, c);
    world::BodyDef b;
    b.name = sliding ? "crate" : "ball";
    b.mass = 0.5;
    b.friction = 1.0;
    b.restitution = sliding ? 0.0 : 0.9;
    b.geometry = sliding ? robot::Geometry::box(Eigen::Vector3d::Constant(0.1)) : robot::Geometry::sphere(0.05);
    b.X_WB.p = sliding ? Eigen::Vector3d(-0.5, 0, 0.6) : Eigen::Vector3d(0, 0, 0.9);
    if (sliding) b.v_WB = Eigen::Vector3d(1.0, 0, 0);
    world->addRigidBody(b);
  }
  // the box's x after 1 s, or the ball's highest centre after its first bounce
  double run(bool sliding) {
    double highest = 0, x = 0;
    bool bounced = false;
    for (int k = 0; k < 240; ++k) {
      world->step();
      const Eigen::Vector3d p = world->readBodyPoses()[0].p;
      const double vz = world->bodyVelocity(0).v_WB.z();
      bounced = bounced || (vz > 0 && p.z() < 0.62);
      if (bounced) highest = std::max(highest, p.z());
      x = p.x();
    }
    return sliding ? x : highest;
  }
};

}  // namespace

TEST_CASE("a link's friction decides how far a box slides on it", "[sim][material]") {
  Slab slippery(true), grippy(true);
  world::LinkMaterial ice;
  ice.friction = 0.0;
  slippery.world->setLinkMaterial(0, ice);
  CHECK(slippery.world->linkMaterial(0).friction == 0.0);
  world::LinkMaterial rubber;
  rubber.friction = 1.0;
  grippy.world->setLinkMaterial(0, rubber);
  // frictionless: about 1 m/s for 1 s; mu = 1: stopped within v^2 / (2 g) = 5 cm
  CHECK(slippery.run(true) > 0.4);
  CHECK(grippy.run(true) < -0.4);
}

TEST_CASE("a link's restitution decides whether a ball bounces off it", "[sim][material]") {
  Slab dead(false), lively(false);
  CHECK(dead.world->linkMaterial(0).restitution == 0.0);
  world::LinkMaterial spring;
  spring.restitution = 0.9;
  lively.world->setLinkMaterial(0, spring);
  // dropped 0.3 m onto the top (centre at 0.6 when touching): restitution 0.81 combined rises ~0.2 m
  CHECK(dead.run(false) < 0.62);
  CHECK(lively.run(false) > 0.7);
}

TEST_CASE("a link material out of range is refused naming the link", "[sim][material]") {
  Slab s(true);
  world::LinkMaterial bad;
  bad.friction = -1;
  CHECK_THROWS_WITH(s.world->setLinkMaterial(0, bad), Catch::Contains("link 'slab': friction must be >= 0"));
  bad = {};
  bad.restitution = 2;
  CHECK_THROWS_WITH(s.world->setLinkMaterial(0, bad), Catch::Contains("restitution must be in [0, 1]"));
  CHECK_THROWS_WITH(s.world->setLinkMaterial(3, {}), Catch::Contains("link index: expected 0 to 0, got 3"));
}
