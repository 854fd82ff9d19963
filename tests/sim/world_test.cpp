// Bullet against the analytic model: kinematic set, motor drive under gravity, inertia conversions.
#include <LinearMath/btAlignedAllocator.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <new>
#include <random>

#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"
#include "sim/world.h"

namespace {

// the toy arm as the simulator gets it: its generated URDF read back through the loader
robot::Model loadedToyArm() { return robot::loadUrdfString(robot::writeUrdf(robot::toyArmModel()), "toy_arm.urdf"); }

Eigen::Vector3d randomToyArmQ(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> q1(0, 2 * M_PI), q2(-M_PI / 2, M_PI / 2), q3(-1, 1);
  return {q1(rng), q2(rng), q3(rng)};
}

// largest position (m) and rotation (rad) difference over all links
std::pair<double, double> deviation(const std::vector<robot::Pose>& a, const std::vector<robot::Pose>& b) {
  double dp = 0, dr = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    dp = std::max(dp, robot::translationDistance(a[i], b[i]));
    dr = std::max(dr, robot::rotationDistance(a[i], b[i]));
  }
  return {dp, dr};
}

}  // namespace

TEST_CASE("kinematic set matches generic FK and the closed form over 1000 random configurations", "[sim][world]") {
  const robot::Model m = loadedToyArm();
  sim::World world(m);
  robot::KinematicsData fk(m);
  std::mt19937_64 rng(11);
  double dp = 0, dr = 0, dcf = 0;
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d q = randomToyArmQ(rng);
    world.setConfiguration(q);
    const auto& X_sim = world.readLinkPoses();
    robot::forwardKinematics(m, q, fk);
    const auto [p, r] = deviation(X_sim, fk.X_WL);
    dp = std::max(dp, p);
    dr = std::max(dr, r);
    const auto cf = robot::toyArmClosedFormPoses(q);
    for (size_t k = 0; k < cf.size(); ++k) {
      const robot::Pose& X = X_sim[m.findLink(robot::kToyArmFigureLinks[k])];
      dcf = std::max({dcf, robot::translationDistance(X, cf[k]), robot::rotationDistance(X, cf[k])});
    }
  }
  REQUIRE(dp <= 1e-9);
  REQUIRE(dr <= 1e-9);
  REQUIRE(dcf <= 1e-9);
}

TEST_CASE("kinematic set then a step under gravity keeps the arm where it was set", "[sim][world]") {
  const robot::Model m = loadedToyArm();
  sim::World world(m);
  const Eigen::Vector3d q(2.0, -0.7, 0.4);
  world.setConfiguration(q);
  for (int i = 0; i < 10; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  const auto [dp, dr] = deviation(world.readLinkPoses(), robot::computeLinkPoses(m, q));
  REQUIRE(dp <= 1e-6);
  REQUIRE(dr <= 1e-6);
}

TEST_CASE("motors drive the arm under gravity to 1000 random configurations within 2 s", "[sim][world]") {
  const robot::Model m = loadedToyArm();
  sim::World world(m);
  robot::KinematicsData fk(m);
  std::mt19937_64 rng(23);
  double dp = 0, dr = 0, slowest = 0;
  int unsettled = 0;
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d q = randomToyArmQ(rng);
    const sim::DriveResult d = world.driveTo(q, 2.0, 1e-9);
    if (!d.settled) ++unsettled;
    slowest = std::max(slowest, d.settle_time);
    robot::forwardKinematics(m, q, fk);
    const auto [p, r] = deviation(world.readLinkPoses(), fk.X_WL);
    dp = std::max(dp, p);
    dr = std::max(dr, r);
  }
  CAPTURE(slowest);
  REQUIRE(unsettled == 0);
  REQUIRE(slowest <= 2.0);
  REQUIRE(dp <= 1e-6);
  REQUIRE(dr <= 1e-6);
}

TEST_CASE("world rejects a timestep outside [1e-6, 1] s and a configuration of the wrong size", "[sim][world]") {
  const robot::Model m = loadedToyArm();
  sim::WorldConfig bad;
  for (const double dt : {0.0, -1.0, 1e-16, 9.9e-7, 1.5, std::numeric_limits<double>::infinity()}) {
    bad.timestep = dt;
    REQUIRE_THROWS_WITH(sim::World(m, bad), Catch::StartsWith("timestep must be in [1e-06, 1] s, got "));
  }
  bad.timestep = sim::kMinTimestep;  // the shortest one steps and reads its efforts
  sim::World shortest(m, bad);
  CHECK(shortest.step() == sim::StepStatus::Ok);
  CHECK(std::isfinite(shortest.jointEffort(0)));
  sim::World world(m);
  REQUIRE_THROWS_WITH(world.setConfiguration(Eigen::Vector2d(0, 0)), "expected 3 joint values, got 2");
  REQUIRE_THROWS_WITH(world.setConfiguration(Eigen::Vector3d(0, 0, 1.5)), Catch::Contains("joint 'joint3'"));
}

// a link with a rotated inertial frame and a full inertia tensor, hanging from a revolute joint
static const char* kTiltedPendulum = R"(<?xml version="1.0"?>
<robot name="tilted">
  <link name="root"/>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 -0.2 -0.6" rpy="0.4 -0.3 1.1"/>
      <mass value="1.5"/>
      <inertia ixx="0.07" ixy="0.012" ixz="-0.007" iyy="0.08" iyz="0.015" izz="0.06"/>
    </inertial>
    <collision><origin xyz="0 0 -0.6"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="tip"/>
  <joint name="hinge" type="revolute">
    <parent link="root"/><child link="arm"/>
    <origin xyz="0 0 2" rpy="0.2 0 0.5"/>
    <axis xyz="0.3 1 0.1"/>
    <limit lower="-3" upper="3" effort="500" velocity="10"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="arm"/><child link="tip"/>
    <origin xyz="0 0 -1" rpy="0.1 0.2 0.3"/>
  </joint>
</robot>
)";

TEST_CASE("a rotated inertial frame with off-diagonal inertia is simulated with the right poses", "[sim][world]") {
  const robot::Model m = robot::loadUrdfString(kTiltedPendulum, "tilted.urdf");
  sim::World world(m);
  for (double q : {-2.0, -0.3, 0.0, 1.7}) {
    const Eigen::VectorXd qv = Eigen::VectorXd::Constant(1, q);
    world.setConfiguration(qv);
    auto [dp, dr] = deviation(world.readLinkPoses(), robot::computeLinkPoses(m, qv));
    REQUIRE(dp <= 1e-12);
    REQUIRE(dr <= 1e-12);
    const sim::DriveResult d = world.driveTo(Eigen::VectorXd::Constant(1, -q / 2), 2.0, 1e-9);
    REQUIRE(d.settled);
    std::tie(dp, dr) = deviation(world.readLinkPoses(), robot::computeLinkPoses(m, Eigen::VectorXd::Constant(1, -q / 2)));
    REQUIRE(dp <= 1e-6);
    REQUIRE(dr <= 1e-6);
  }
}

TEST_CASE("a passive pendulum with a full inertia tensor swings as its equation of motion says", "[sim][world]") {
  const robot::Model m = robot::loadUrdfString(kTiltedPendulum, "tilted.urdf");
  sim::WorldConfig cfg;
  cfg.joint_motors = false;
  cfg.timestep = 1.0 / 1000;
  sim::World world(m, cfg);
  world.setConfiguration(Eigen::VectorXd::Constant(1, 0.8));

  // analytic: I_n theta'' = n . (c(theta) x m g), with I_n the inertia about the hinge axis through the pivot
  const robot::Link& arm = m.links()[m.findLink("arm")];
  const robot::Joint& hinge = m.joints()[m.findJoint("hinge")];
  const robot::Inertial& in = *arm.inertial;
  const Eigen::Vector3d n = hinge.axis;  // in the joint frame = arm frame
  const Eigen::Vector3d c = in.X_LI.p;   // COM in the arm frame
  const Eigen::Matrix3d I_com = in.X_LI.R * in.I_I * in.X_LI.R.transpose();
  const Eigen::Matrix3d I_pivot = I_com + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  const double I_n = n.dot(I_pivot * n);
  const Eigen::Matrix3d R_WJ = hinge.X_PJ.R;
  const Eigen::Vector3d g_J = R_WJ.transpose() * Eigen::Vector3d(0, 0, -9.81);
  auto accel = [&](double th) {
    const Eigen::Vector3d c_J = robot::rotationAboutAxis(n, th) * c;
    return n.dot(c_J.cross(in.mass * g_J)) / I_n;
  };
  // RK4 of the same motion at a fine step
  double th = 0.8, w = 0.0;
  const double h = 1e-4;
  for (int i = 0; i < 10000; ++i) {
    const double k1t = w, k1w = accel(th);
    const double k2t = w + 0.5 * h * k1w, k2w = accel(th + 0.5 * h * k1t);
    const double k3t = w + 0.5 * h * k2w, k3w = accel(th + 0.5 * h * k2t);
    const double k4t = w + h * k3w, k4w = accel(th + h * k3t);
    th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
  }
  for (int i = 0; i < 1000; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  // semi-implicit Euler at 1 ms against RK4 over 1 s: a few milliradians at most
  CAPTURE(th, world.jointPositions()[0]);
  REQUIRE(world.jointPositions()[0] == Approx(th).margin(5e-3));
  REQUIRE(std::abs(world.jointPositions()[0] - 0.8) > 0.05);  // it did swing
}

TEST_CASE("world refuses a free body past its limit, naming it", "[sim][world]") {
  sim::World world(loadedToyArm());
  world::BodyDef d;
  d.geometry = robot::Geometry::sphere(0.05);
  for (int i = 0; i < sim::kMaxRigidBodies; ++i) {
    d.name = "b" + std::to_string(i);
    d.X_WB.p = Eigen::Vector3d(0.2 * (i % 30), 0.2 * (i / 30), 5.0);
    world.addRigidBody(d);
  }
  d.name = "one_more";
  CHECK_THROWS_WITH(world.addRigidBody(d), "body 'one_more': a world holds at most 1000 free bodies");
}

TEST_CASE("world refuses the free body that makes too many overlapping pairs, and takes a packed grid of boxes",
          "[sim][world]") {
  sim::World world(loadedToyArm());
  world::BodyDef d;
  d.geometry = robot::Geometry::sphere(0.1);
  d.X_WB.p = Eigen::Vector3d(0, 2, 1);
  // n spheres at one point overlap in n (n - 1) / 2 pairs: 200 spheres make 19,900, the 201st 20,100
  for (int i = 0; i < 200; ++i) {
    d.name = "b" + std::to_string(i);
    world.addRigidBody(d);
  }
  d.name = "one_more";
  CHECK_THROWS_WITH(world.addRigidBody(d),
                    "body 'one_more': more than 20000 pairs of free bodies overlap where they start (each costs the "
                    "first step a contact manifold)");
  CHECK(world.rigidBodies().size() == 200);
  d.X_WB.p = Eigen::Vector3d(5, 5, 1);
  world.addRigidBody(d);  // one apart from the rest still fits

  // 10 x 10 x 10 touching boxes: the bounds of neighbours across a face, an edge or a corner overlap (about
  // 10,500 pairs)
  sim::World grid(loadedToyArm());
  world::BodyDef box;
  box.geometry = robot::Geometry::box(Eigen::Vector3d(0.2, 0.2, 0.2));
  for (int i = 0; i < 1000; ++i) {
    box.name = "c" + std::to_string(i);
    box.X_WB.p = Eigen::Vector3d(2.0 + 0.2 * (i % 10), 0.2 * (i / 10 % 10), 0.1 + 0.2 * (i / 100));
    grid.addRigidBody(box);
  }
  CHECK(grid.rigidBodies().size() == 1000);
}

TEST_CASE("world's Bullet allocations that cannot be met throw bad_alloc instead of returning null", "[sim][world]") {
  const sim::World world(loadedToyArm());  // the allocator is Bullet's from the first world on
  const std::size_t too_many = std::numeric_limits<std::size_t>::max() / 4;
  CHECK_THROWS_AS(sim::allocateForBullet(too_many), std::bad_alloc);
  CHECK_THROWS_AS(btAlignedAlloc(too_many, 16), std::bad_alloc);
  void* small = btAlignedAlloc(64, 16);
  CHECK(small != nullptr);
  btAlignedFree(small);
}
