// Bullet against the model's dynamics: with the motors off and nothing to touch, the joint accelerations Bullet
// applies in a step equal the forward dynamics of the URDF's inertials at the step's start.
#include <catch2/catch.hpp>

#include <random>

#include "robot/dynamics/dynamics.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "sim/dynamics_check.h"
#include "sim/world.h"

namespace {

// the largest relative mismatch over `steps` steps of a passive motion from q0 with velocities qd0
double worstMismatch(const robot::Model& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, int steps) {
  sim::WorldConfig config;
  config.joint_motors = false;
  sim::World world(model, config);
  world.setConfiguration(q0);
  world.setJointVelocities(qd0);
  robot::DynamicsData data(model);
  data.gravity_W = config.gravity;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.dof());
  Eigen::VectorXd q(model.dof()), qd(model.dof()), q1(model.dof()), qd1(model.dof());
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    world.readJointState(q, qd);
    const Eigen::VectorXd qdd = robot::forwardDynamics(model, data, q, qd, zero);
    world.step();
    world.readJointState(q1, qd1);
    const Eigen::VectorXd applied = (qd1 - qd) / config.timestep;
    worst = std::max(worst, (applied - qdd).cwiseAbs().maxCoeff() / std::max(1.0, qdd.cwiseAbs().maxCoeff()));
  }
  return worst;
}

}  // namespace

TEST_CASE("with the motors off, Bullet's joint accelerations equal the model's forward dynamics at every step",
          "[sim][dynamics]") {
  std::mt19937 rng(21);
  for (const robot::Model& model :
       {robot::toyArmModel(), robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf")}) {
    INFO(model.name());
    Eigen::VectorXd q(model.dof()), qd(model.dof());
    for (int i = 0; i < model.dof(); ++i) {
      const int ji = model.movableJoints()[static_cast<std::size_t>(i)];
      const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
      const double lo = j.limited() ? j.lower : -3.0, hi = j.limited() ? j.upper : 3.0;
      q[i] = lo + (hi - lo) * std::uniform_real_distribution<double>(0.3, 0.7)(rng);
      qd[i] = std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
    }
    const double worst = worstMismatch(model, q, qd, 50);
    INFO("largest relative mismatch " << worst);
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("with feed-forward torques the 7-DoF arm holds random targets under gravity to 1e-9 with 50 solver "
          "iterations, and without them it does not",
          "[sim][dynamics][motors]") {
  const robot::Model model = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  std::mt19937 rng(5);
  double worst_with = 0, worst_without = 0;
  for (int k = 0; k < 10; ++k) {
    Eigen::VectorXd q(model.dof());
    for (int i = 0; i < model.dof(); ++i) {
      const int ji = model.movableJoints()[static_cast<std::size_t>(i)];
      const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
      q[i] = j.lower + (j.upper - j.lower) * std::uniform_real_distribution<double>(0.05, 0.95)(rng);
    }
    for (const bool ff : {true, false}) {
      sim::WorldConfig config;
      config.solver_iterations = 50;
      config.feed_forward = ff;
      sim::World world(model, config);
      world.setConfiguration(q);
      world.setMotorTargets(q);
      for (int s = 0; s < 240; ++s) REQUIRE(world.step() == sim::StepStatus::Ok);
      const double error = (world.jointPositions() - q).cwiseAbs().maxCoeff();
      (ff ? worst_with : worst_without) = std::max(ff ? worst_with : worst_without, error);
    }
  }
  INFO("largest hold error: " << worst_with << " with feed-forward, " << worst_without << " without");
  CHECK(worst_with <= 1e-9);
  CHECK(worst_without > 1e-8);
}

TEST_CASE("a free-floating robot tumbling in the air moves in Bullet as the model's floating dynamics say",
          "[sim][dynamics][floating]") {
  std::mt19937 rng(23);
  const robot::Model model = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  sim::WorldConfig config;
  config.joint_motors = false;
  config.fixed_base = false;
  config.X_WR = robot::Pose::fromRpy({0.3, -0.2, 0.5}, {0, 0, 3});
  sim::World world(model, config);
  Eigen::VectorXd q(model.dof()), qd(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(model.movableJoints()[i])];
    q[i] = j.lower + (j.upper - j.lower) * std::uniform_real_distribution<double>(0.3, 0.7)(rng);
    qd[i] = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
  }
  world.setConfiguration(q);
  world.setJointVelocities(qd);
  sim::DynamicsCheck check(model, config);
  REQUIRE(check.applies());
  for (int k = 0; k < 50; ++k) {
    check.before(world);
    REQUIRE(world.step() == sim::StepStatus::Ok);
    check.after(world);
  }
  CHECK(check.steps() == 50);
  INFO("largest relative mismatch " << check.error());
  CHECK(check.error() >= 0.0);
  CHECK(check.error() <= 1e-9);
  CHECK(world.basePose().p.z() < 3.0);  // it falls
  CHECK(world.baseTwist().tail<3>().norm() > 1e-3);  // and turns, as the joints swing
}

TEST_CASE("the dynamics check names a joint that reaches Bullet's speed cap instead of reporting a mismatch",
          "[sim][dynamics]") {
  const robot::Model model = robot::loadUrdfString(R"(<robot name="fast"><link name="a"/>
    <link name="bob"><inertial><origin xyz="0 0 -1"/><mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="spin" type="continuous"><parent link="a"/><child link="bob"/><axis xyz="0 1 0"/></joint></robot>)");
  sim::WorldConfig config;
  config.joint_motors = false;
  sim::World world(model, config);
  CHECK(world.speedCap() == 100.0);  // Bullet's default: no joint asks for more
  world.setJointVelocities(Eigen::VectorXd::Constant(1, 150.0));
  sim::DynamicsCheck check(model, config);
  check.setTolerance(1e-6);
  for (int k = 0; k < 10; ++k) {
    check.before(world);
    world.step();
    check.after(world);
  }
  CHECK(world.jointVelocities()[0] <= 100.0);  // clamped at the first step, slowed by gravity since
  CHECK(check.speedCapped() ==
        std::vector<std::string>{"joint 'spin' reached Bullet's joint speed cap of 100 rad/s at step 1"});
  CHECK(check.steps() == 9);  // the clamped step is not compared; the others agree
  CHECK(check.firstDisagreement().empty());
  CHECK(check.error() < 1e-9);

  // a joint whose URDF limit is faster raises the cap to it
  const robot::Model quick = robot::loadUrdfString(R"(<robot name="quick"><link name="a"/>
    <link name="b"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial></link><joint name="rotor" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit effort="1" velocity="300"/></joint></robot>)");
  sim::World spinning(quick, config);
  CHECK(spinning.speedCap() == 300.0);
  spinning.setJointVelocities(Eigen::VectorXd::Constant(1, 250.0));
  spinning.step();
  CHECK(spinning.jointVelocities()[0] == Approx(250.0));
}
