// Floating bases on the ground, and the joint motors' velocity and free modes: the toy car rolls and turns.
#include <catch2/catch.hpp>

#include <cmath>

#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

namespace {

const char* kCrate = R"(<robot name="crate">
  <link name="crate">
    <inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.4 0.6 0.3"/></geometry></collision>
  </link>
</robot>)";

const robot::Model& toyCar() {
  static const robot::Model car = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/toy_car.urdf");
  return car;
}

int qIndex(const robot::Model& m, const std::string& joint) { return m.joints()[m.findJoint(joint)].q_index; }

// the car's yaw angle about world z, rad
double yawOf(const robot::Pose& X_WB) { return std::atan2(X_WB.R(1, 0), X_WB.R(0, 0)); }

sim::WorldConfig carOnGround() {
  sim::WorldConfig c;
  c.fixed_base = false;
  c.ground.enabled = true;
  c.ground.friction = 1.0;
  c.link_friction = 1.0;
  c.X_WR.p = Eigen::Vector3d(0, 0, 0.41);  // wheels (radius 0.15, axles 0.25 below the body) 1 cm above ground
  return c;
}

}  // namespace

TEST_CASE("a floating-base box dropped onto the ground comes to rest on it at half its height", "[sim][floating]") {
  const robot::Model crate = robot::loadUrdfString(kCrate);
  sim::WorldConfig c;
  c.fixed_base = false;
  c.ground.enabled = true;
  c.ground.height = 0.1;
  c.X_WR.p = Eigen::Vector3d(1, 2, 1.0);
  sim::World world(crate, c);
  for (int i = 0; i < 480; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  const robot::Pose X_WB = world.basePose();
  CHECK(X_WB.p.z() == Approx(0.1 + 0.15).margin(2e-3));
  // flat on the ground; the sequential contact impulses of the landing let it skid by a few millimetres
  CHECK((X_WB.p.head<2>() - Eigen::Vector2d(1, 2)).norm() < 0.01);
  CHECK(std::abs(X_WB.R(2, 2) - 1.0) < 1e-4);
  CHECK(world.readLinkPoses()[0].p.isApprox(X_WB.p, 1e-12));
}

TEST_CASE("a fixed-base robot keeps its base where the config puts it", "[sim][floating]") {
  const robot::Model crate = robot::loadUrdfString(kCrate);
  sim::WorldConfig c;
  c.ground.enabled = true;
  c.X_WR.p = Eigen::Vector3d(0, 0, 1.0);
  sim::World world(crate, c);
  for (int i = 0; i < 240; ++i) world.step();
  CHECK((world.basePose().p - c.X_WR.p).norm() < 1e-12);
}

TEST_CASE("a floating base without mass is refused by name", "[sim][floating]") {
  const robot::Model ghost = robot::loadUrdfString(R"(<robot name="g"><link name="ghost"/></robot>)");
  sim::WorldConfig c;
  c.fixed_base = false;
  CHECK_THROWS_WITH(sim::World(ghost, c), Catch::Contains("floating base needs mass") && Catch::Contains("'ghost'"));
}

TEST_CASE("a floating joint inside the tree is refused by name, with what is supported", "[sim][floating]") {
  const robot::Model m = robot::loadUrdfString(
      R"(<robot name="held"><link name="hand"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
    <link name="ball">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="loose" type="floating"><parent link="hand"/><child link="ball"/></joint></robot>)",
      "held.urdf");
  REQUIRE(m.nq() == 7);
  REQUIRE_THROWS_AS(sim::World(m, sim::WorldConfig{}), sim::SimError);
  REQUIRE_THROWS_WITH(sim::World(m, sim::WorldConfig{}),
                      "the simulation does not support joint 'loose', which is floating inside the tree (7 values of "
                      "q, 6 velocities); only a floating joint from an empty root link (a free base) is");
}

TEST_CASE("a velocity motor spins a lifted wheel at its target speed, clamped to the URDF limit", "[sim][motors]") {
  const robot::Model& car = toyCar();
  sim::WorldConfig c;  // fixed base in the air: the wheels spin freely
  c.gravity.setZero();
  sim::World world(car, c);
  const int rl = qIndex(car, "rear_left_wheel_joint"), rr = qIndex(car, "rear_right_wheel_joint");
  world.setMotorVelocity(rl, 12.0);
  world.setMotorVelocity(rr, -100.0);  // beyond the 30 rad/s limit
  CHECK(world.motorMode(rl) == sim::MotorMode::Velocity);
  for (int i = 0; i < 240; ++i) world.step();
  const Eigen::VectorXd qdot = world.jointVelocities();
  CHECK(qdot[rl] == Approx(12.0).margin(1e-6));
  CHECK(qdot[rr] == Approx(-30.0).margin(1e-6));
  CHECK(world.jointPositions()[qIndex(car, "front_left_wheel_joint")] == Approx(0.0).margin(1e-9));
  // back to position mode: the motor stops the wheel and holds it
  Eigen::VectorXd q = world.jointPositions();
  q[rl] = q[rr] = 0.0;
  world.setMotorTargets(q);
  CHECK(world.motorMode(rl) == sim::MotorMode::Position);
  for (int i = 0; i < 480; ++i) world.step();
  CHECK(world.jointVelocities()[rl] == Approx(0.0).margin(1e-6));
}

TEST_CASE("motor mode setters name the bad joint index or value", "[sim][motors]") {
  sim::World world(toyCar());
  CHECK_THROWS_WITH(world.setMotorVelocity(5, 1.0), "joint index: expected 0 to 4, got 5");
  CHECK_THROWS_WITH(world.releaseMotor(-1), "joint index: expected 0 to 4, got -1");
  CHECK_THROWS_WITH(world.setMotorVelocity(1, NAN), Catch::Contains("must be a finite number"));
  sim::WorldConfig passive;
  passive.joint_motors = false;
  sim::World no_motors(toyCar(), passive);
  CHECK_THROWS_WITH(no_motors.setMotorVelocity(1, 1.0), Catch::Contains("no joint motors"));
}

TEST_CASE("the toy car on four driven wheels rolls straight ahead at wheel speed times radius", "[sim][floating]") {
  const robot::Model& car = toyCar();
  sim::World world(car, carOnGround());
  for (const char* w : {"front_left_wheel_joint", "front_right_wheel_joint", "rear_left_wheel_joint",
                        "rear_right_wheel_joint"})
    world.setMotorVelocity(qIndex(car, w), 10.0);
  for (int i = 0; i < 240 * 2; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  const robot::Pose X_a = world.basePose();
  for (int i = 0; i < 240; ++i) world.step();
  const robot::Pose X_b = world.basePose();
  // one second at 10 rad/s on wheels of radius 0.15 m: 1.5 m along the body's x axis
  CHECK(X_b.p.x() - X_a.p.x() == Approx(1.5).epsilon(0.02));
  CHECK(std::abs(X_b.p.y() - X_a.p.y()) < 0.01);
  CHECK(std::abs(yawOf(X_b)) < 0.01);
  CHECK(X_b.p.z() == Approx(0.4).margin(0.01));  // resting on its wheels
  CHECK(world.jointPositions()[qIndex(car, "front_steering_joint")] == Approx(0.0).margin(1e-6));
}

TEST_CASE("the toy car with its front wheels steered drives along the bicycle model's circle", "[sim][floating]") {
  const robot::Model& car = toyCar();
  sim::World world(car, carOnGround());
  const int steer = qIndex(car, "front_steering_joint");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(car.dof());
  q[steer] = 0.3;
  world.setMotorTargets(q);
  world.releaseMotor(qIndex(car, "front_left_wheel_joint"));
  world.releaseMotor(qIndex(car, "front_right_wheel_joint"));
  // rear wheels at the speeds of a differential on the circle of radius R about the rear axle's centre:
  // R = L / tan(delta) with wheelbase L = 1.6 m; track 1.2 m, wheel radius 0.15 m, 1.5 m/s at the axle
  const double L = 1.6, half_track = 0.6, r = 0.15, v = 1.5;
  // the kingpin leans 10 degrees back: steering by 0.3 rad about it turns the wheel plane by a little less
  const double lean = 10.0 * M_PI / 180.0, delta = std::atan(std::tan(0.3) * std::cos(lean));
  const double R = L / std::tan(delta);
  world.setMotorVelocity(qIndex(car, "rear_left_wheel_joint"), v * (R - half_track) / R / r);
  world.setMotorVelocity(qIndex(car, "rear_right_wheel_joint"), v * (R + half_track) / R / r);
  for (int i = 0; i < 240; ++i) world.step();
  const double yaw_a = yawOf(world.basePose());
  for (int i = 0; i < 240 * 2; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  const double yaw_b = yawOf(world.basePose());
  // turning left at v / R rad/s
  CHECK(yaw_b - yaw_a == Approx(2.0 * v / R).epsilon(0.05));
  CHECK(world.jointPositions()[steer] == Approx(0.3).margin(1e-4));
}

TEST_CASE("link poses of a floating-base robot match forward kinematics from its simulated base pose",
          "[sim][floating]") {
  const robot::Model& car = toyCar();
  sim::World world(car, carOnGround());
  world.setMotorVelocity(qIndex(car, "rear_left_wheel_joint"), 8.0);
  world.setMotorVelocity(qIndex(car, "rear_right_wheel_joint"), 6.0);
  for (int i = 0; i < 360; ++i) world.step();
  robot::KinematicsData fk(car);
  fk.X_WR = world.basePose();
  robot::forwardKinematics(car, world.jointPositions(), fk);
  const std::vector<robot::Pose>& X_sim = world.readLinkPoses();
  for (size_t li = 0; li < X_sim.size(); ++li) {
    INFO(car.links()[li].name);
    CHECK(robot::translationDistance(X_sim[li], fk.X_WL[li]) < 1e-9);
    CHECK(robot::rotationDistance(X_sim[li], fk.X_WL[li]) < 1e-9);
  }
}
