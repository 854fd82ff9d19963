// The computed-torque drive: the model's inverse dynamics on a PD law, applied as joint torques without motor
// constraints, holds and drives the 7-DoF arm as exactly as the motors with feed-forward.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

namespace {

const robot::Model& sevenDof() {
  static const robot::Model m = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  return m;
}

Eigen::VectorXd randomTarget(const robot::Model& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(model.movableJoints()[i])];
    q[i] = j.lower + (j.upper - j.lower) * std::uniform_real_distribution<double>(0.1, 0.9)(rng);
  }
  return q;
}

sim::WorldConfig computedTorque() {
  sim::WorldConfig c;
  c.drive = sim::WorldConfig::Drive::ComputedTorque;
  return c;
}

}  // namespace

TEST_CASE("the computed-torque drive holds the 7-DoF arm at random targets under gravity to 1e-9",
          "[sim][computed_torque]") {
  std::mt19937 rng(31);
  sim::World world(sevenDof(), computedTorque());
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = randomTarget(sevenDof(), rng);
    world.setConfiguration(q);
    for (int i = 0; i < 240; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
    CHECK((world.jointPositions() - q).cwiseAbs().maxCoeff() <= 1e-9);
    // the torques applied hold the arm's weight
    double largest = 0;
    for (int qi = 0; qi < sevenDof().dof(); ++qi) largest = std::max(largest, std::abs(world.jointEffort(qi)));
    CHECK(largest > 1.0);
  }
}

TEST_CASE("the computed-torque drive settles the 7-DoF arm on random targets to 1e-9 within its speed limits",
          "[sim][computed_torque]") {
  std::mt19937 rng(32);
  sim::World world(sevenDof(), computedTorque());
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = randomTarget(sevenDof(), rng);
    const sim::DriveResult r = world.driveTo(q, 6.0, 1e-9);
    INFO("target " << k << ": error " << r.max_error << " after " << r.settle_time << " s");
    CHECK(r.settled);
  }
}

TEST_CASE("the computed-torque drive is refused for a floating base and has no velocity mode", "[sim][computed_torque]") {
  sim::WorldConfig c = computedTorque();
  c.fixed_base = false;
  CHECK_THROWS_WITH(sim::World(sevenDof(), c), "the computed-torque drive takes a fixed base without mimic joints");
  sim::World world(sevenDof(), computedTorque());
  CHECK_THROWS_WITH(world.setMotorVelocity(0, 1.0),
                    Catch::Contains("the computed-torque drive has no velocity mode"));
  c = computedTorque();
  c.drive_bandwidth = 200;  // 200 rad/s x 1/240 s > 0.5
  CHECK_THROWS_WITH(sim::World(sevenDof(), c), "drive bandwidth must be in (0, 0.5 / timestep] rad/s, got 200");
}
