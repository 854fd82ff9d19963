// The joints' spring-damper drives and set joint forces: a single joint of known inertia follows the closed-form
// response of its second-order law, to first order in the timestep.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

namespace {

// one revolute joint about z, whose link has 0.1 kg m^2 about the axis (gravity along -z gives it no torque),
// or about y with its centre of mass 0.5 m out along x (a horizontal pendulum)
robot::Model oneJoint(bool pendulum = false) {
  const std::string axis = pendulum ? "0 1 0" : "0 0 1";
  const std::string com = pendulum ? "0.5 0 0" : "0 0 0";
  return robot::loadUrdfString(
      "<robot name='one'><link name='base'/>"
      "<link name='arm'><inertial><origin xyz='" + com + "'/><mass value='1'/>"
      "<inertia ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<joint name='j' type='continuous'><parent link='base'/><child link='arm'/><axis xyz='" + axis +
      "'/><limit effort='100' velocity='100'/></joint></robot>");
}

double inertiaAbout(bool pendulum) { return pendulum ? 0.1 + 0.25 : 0.1; }

sim::WorldConfig withTimestep(double h) {
  sim::WorldConfig c;
  c.timestep = h;
  return c;
}

// the largest deviation, rad, over `seconds` of a PD step from 0 to 1 rad against the underdamped closed form
double stepResponseError(double h, double K, double D, double seconds) {
  const robot::Model model = oneJoint();
  sim::World world(model, withTimestep(h));
  sim::DriveProperty drive;
  drive.stiffness = K;
  drive.damping = D;
  world.setDriveProperty(0, drive);
  world.setMotorTargets(Eigen::VectorXd::Constant(1, 1.0));
  const double I = inertiaAbout(false), w0 = std::sqrt(K / I), zeta = D / (2.0 * std::sqrt(K * I));
  const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(seconds / h));
  for (int k = 1; k <= steps; ++k) {
    REQUIRE(world.step() == sim::StepStatus::Ok);
    const double t = k * h;
    const double expected =
        1.0 - std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
    worst = std::max(worst, std::abs(world.jointPositions()[0] - expected));
  }
  return worst;
}

}  // namespace

TEST_CASE("a joint's spring-damper drive follows the closed-form step response, converging with the timestep",
          "[sim][drive]") {
  // K = 10 N m/rad, D = 1 N m s/rad on 0.1 kg m^2: w0 = 10 rad/s, damping ratio 0.5, a 16% overshoot
  const double coarse = stepResponseError(1e-3, 10.0, 1.0, 2.0);
  const double fine = stepResponseError(2.5e-4, 10.0, 1.0, 2.0);
  INFO("coarse " << coarse << ", fine " << fine);
  CHECK(coarse < 5e-3);
  CHECK(fine < 0.3 * coarse);  // first order: a quarter of the timestep, about a quarter of the error
}

TEST_CASE("a stiff drive stays stable at a long timestep and settles on its target", "[sim][drive]") {
  const robot::Model model = oneJoint();
  sim::World world(model, withTimestep(1.0 / 60.0));
  sim::DriveProperty drive;
  drive.stiffness = 1e6;  // w0 = 3162 rad/s, 53 times the step rate: explicitly integrated it would diverge
  drive.damping = 1e3;
  world.setDriveProperty(0, drive);
  world.setMotorTargets(Eigen::VectorXd::Constant(1, 0.5));
  for (int k = 0; k < 120; ++k) REQUIRE(world.step() == sim::StepStatus::Ok);
  CHECK(world.jointPositions()[0] == Approx(0.5).margin(1e-6));
  CHECK(std::abs(world.jointVelocities()[0]) < 1e-6);
}

TEST_CASE("a drive at its force limit accelerates the joint at that torque over its inertia", "[sim][drive]") {
  const robot::Model model = oneJoint();
  const double h = 1e-3;
  sim::World world(model, withTimestep(h));
  sim::DriveProperty drive;
  drive.stiffness = 1e4;
  drive.damping = 10.0;
  drive.force_limit = 2.0;  // N m: 20 rad/s^2 on 0.1 kg m^2
  world.setDriveProperty(0, drive);
  world.setMotorTargets(Eigen::VectorXd::Constant(1, 3.0));
  for (int k = 0; k < 200; ++k) REQUIRE(world.step() == sim::StepStatus::Ok);
  const double t = 200 * h;
  CHECK(world.jointVelocities()[0] == Approx(20.0 * t).epsilon(1e-9));
  CHECK(world.jointPositions()[0] == Approx(0.5 * 20.0 * t * t).epsilon(0.01));
  CHECK(world.jointEffort(0) == Approx(2.0));
}

TEST_CASE("a damper alone drives a joint to its velocity target with the time constant I / D", "[sim][drive]") {
  const robot::Model model = oneJoint();
  const double h = 1e-4;
  sim::World world(model, withTimestep(h));
  sim::DriveProperty drive;
  drive.damping = 0.5;  // tau = I / D = 0.2 s
  world.setDriveProperty(0, drive);
  world.setMotorVelocity(0, 2.0);
  CHECK(world.motorMode(0) == sim::MotorMode::Pd);
  for (int k = 0; k < 2000; ++k) REQUIRE(world.step() == sim::StepStatus::Ok);  // 0.2 s: one time constant
  CHECK(world.jointVelocities()[0] == Approx(2.0 * (1.0 - std::exp(-1.0))).epsilon(1e-3));
}

TEST_CASE("set joint forces accelerate a free joint at qf / I and gravity compensation holds a pendulum",
          "[sim][drive]") {
  const double h = 1e-3;
  {
    const robot::Model model = oneJoint();
    sim::World world(model, withTimestep(h));
    world.releaseMotor(0);
    world.setJointForces(Eigen::VectorXd::Constant(1, 0.3));  // 3 rad/s^2
    for (int k = 0; k < 500; ++k) REQUIRE(world.step() == sim::StepStatus::Ok);
    CHECK(world.jointVelocities()[0] == Approx(3.0 * 0.5).epsilon(1e-9));
    CHECK(world.jointForces()[0] == 0.3);
    CHECK_THROWS_WITH(world.setJointForces(Eigen::VectorXd::Zero(2)), "expected 1 joint forces, got 2");
  }
  const robot::Model pendulum = oneJoint(true);
  for (const bool compensated : {false, true}) {
    sim::World world(pendulum, withTimestep(h));
    sim::DriveProperty drive;
    drive.damping = 1e-3;
    drive.gravity_compensation = compensated;
    world.setDriveProperty(0, drive);
    for (int k = 0; k < 500; ++k) REQUIRE(world.step() == sim::StepStatus::Ok);
    if (compensated)
      CHECK(std::abs(world.jointPositions()[0]) < 1e-9);
    else
      CHECK(std::abs(world.jointPositions()[0]) > 0.1);  // it falls
  }
}

TEST_CASE("a drive property that is negative, not finite or has no force is refused naming the joint",
          "[sim][drive]") {
  const robot::Model model = oneJoint();
  sim::World world(model);
  sim::DriveProperty bad;
  bad.stiffness = -1.0;
  CHECK_THROWS_WITH(world.setDriveProperty(0, bad), "joint 'j': drive stiffness must be >= 0, got -1");
  bad = {};
  bad.damping = std::nan("");
  CHECK_THROWS_WITH(world.setDriveProperty(0, bad), Catch::StartsWith("joint 'j': drive damping must be >= 0"));
  bad = {};
  bad.force_limit = 0.0;
  CHECK_THROWS_WITH(world.setDriveProperty(0, bad), "joint 'j': drive force limit must be > 0, got 0");
  CHECK_THROWS(world.setDriveProperty(1, sim::DriveProperty{}));
  CHECK(world.motorMode(0) == sim::MotorMode::Position);  // nothing was changed
}

TEST_CASE("a stiff drive on a mimic joint's leader drives both fingers of a gripper, stable and symmetric",
          "[sim][drive]") {
  // two 15 g fingers on prismatic joints, the second mimicking the first along the opposite axis
  const robot::Model model = robot::loadUrdfString(
      "<robot name='gripper'><link name='palm'/>"
      "<link name='left'><inertial><mass value='0.015'/><inertia ixx='1e-6' iyy='1e-6' izz='1e-6' ixy='0' ixz='0' "
      "iyz='0'/></inertial></link>"
      "<link name='right'><inertial><mass value='0.015'/><inertia ixx='1e-6' iyy='1e-6' izz='1e-6' ixy='0' "
      "ixz='0' iyz='0'/></inertial></link>"
      "<joint name='f1' type='prismatic'><parent link='palm'/><child link='left'/><axis xyz='0 1 0'/>"
      "<limit lower='0' upper='0.04' effort='20' velocity='0.2'/></joint>"
      "<joint name='f2' type='prismatic'><parent link='palm'/><child link='right'/><axis xyz='0 -1 0'/>"
      "<limit lower='0' upper='0.04' effort='20' velocity='0.2'/><mimic joint='f1'/></joint></robot>");
  sim::World world(model);  // 1/240 s
  sim::DriveProperty drive;
  drive.stiffness = 1e4;  // w0 = 577 rad/s on one finger: 2.4 times the step rate
  drive.damping = 50.0;
  drive.force_limit = 20.0;
  world.setDriveProperty(0, drive);
  world.setMotorTargets(Eigen::VectorXd::Constant(1, 0.03));
  const int left = model.findLink("left"), right = model.findLink("right");
  for (int k = 0; k < 240; ++k) REQUIRE(world.step() == sim::StepStatus::Ok);
  const std::vector<robot::Pose>& X = world.readLinkPoses();
  CHECK(X[left].p.y() == Approx(0.03).margin(1e-6));
  CHECK(X[right].p.y() == Approx(-0.03).margin(1e-6));
}

TEST_CASE("driven joints that move each other settle together: two coaxial joints, a light link between them",
          "[sim][drive]") {
  // j1 turns a light hub carrying j2 about the same axis, and j2 a heavy disc: each joint alone moves the disc
  // (0.5 kg m^2), but turning them against each other moves only the hub (1e-4 kg m^2)
  const robot::Model model = robot::loadUrdfString(R"(<robot name="coaxial"><link name="base"/>
    <link name="hub"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="disc"><inertial><mass value="5"/><inertia ixx="0.5" iyy="0.5" izz="0.5" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="j1" type="continuous"><parent link="base"/><child link="hub"/><axis xyz="0 0 1"/></joint>
    <joint name="j2" type="continuous"><parent link="hub"/><child link="disc"/><axis xyz="0 0 1"/></joint></robot>)");
  sim::WorldConfig c;
  c.gravity = Eigen::Vector3d::Zero();
  sim::World world(model, c);
  sim::DriveProperty d;
  d.stiffness = 1e3, d.damping = 1e2;
  world.setDriveProperty(0, d);
  world.setDriveProperty(1, d);
  world.setMotorTargets(Eigen::Vector2d(0.3, -0.2));
  double peak = 0;
  for (int k = 0; k < 480; ++k) {  // 2 s
    REQUIRE(world.step() == sim::StepStatus::Ok);
    peak = std::max(peak, world.jointVelocities().cwiseAbs().maxCoeff());
  }
  CHECK(peak < 10.0);  // rad/s: no blow-up of the hub's mode
  CHECK((world.jointPositions() - Eigen::Vector2d(0.3, -0.2)).cwiseAbs().maxCoeff() < 1e-6);
}
