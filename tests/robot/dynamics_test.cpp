// The dynamics of the model: a pendulum in closed form, energy along a passive motion, external wrenches against
// the Jacobian, the centre of mass against forward kinematics, and errors at the API's entry.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "model_samples.h"
#include "robot/dynamics/dynamics.h"
#include "robot/kinematics/jacobian.h"
#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"

namespace {

// a pendulum: a revolute joint about y, the bob's centre of mass l below the joint, inertia b about y
robot::Model pendulum(double m, double l, double b) {
  return robot::loadUrdfString(R"(<robot name="pendulum"><link name="top"/>
  <link name="bob"><inertial><origin xyz="0 0 -)" + std::to_string(l) + R"("/><mass value=")" + std::to_string(m) +
                                   R"("/><inertia ixx="0.01" ixy="0" ixz="0" iyy=")" + std::to_string(b) +
                                   R"(" iyz="0" izz="0.02"/></inertial></link>
  <joint name="swing" type="continuous"><parent link="top"/><child link="bob"/><axis xyz="0 1 0"/></joint>
</robot>)",
                               "pendulum.urdf");
}

// the total energy after integrating the passive motion from (q, qd) for `seconds` with RK4 at `dt`
double energyDrift(const robot::Model& model, Eigen::VectorXd q, Eigen::VectorXd qd, double seconds, double dt) {
  robot::DynamicsData data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.dof());
  const auto energy = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) {
    return robot::kineticEnergy(model, data, x, xd) + robot::potentialEnergy(model, data, x);
  };
  const auto acc = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    return robot::forwardDynamics(model, data, x, xd, zero);
  };
  const double e0 = energy(q, qd);
  for (int k = 0; k < static_cast<int>(std::lround(seconds / dt)); ++k) {
    const Eigen::VectorXd a1 = acc(q, qd);
    const Eigen::VectorXd q2 = q + 0.5 * dt * qd, v2 = qd + 0.5 * dt * a1;
    const Eigen::VectorXd a2 = acc(q2, v2);
    const Eigen::VectorXd q3 = q + 0.5 * dt * v2, v3 = qd + 0.5 * dt * a2;
    const Eigen::VectorXd a3 = acc(q3, v3);
    const Eigen::VectorXd q4 = q + dt * v3, v4 = qd + dt * a3;
    const Eigen::VectorXd a4 = acc(q4, v4);
    q += dt / 6 * (qd + 2 * v2 + 2 * v3 + v4);
    qd += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  return std::abs(energy(q, qd) - e0) / std::max(1.0, std::abs(e0));
}

}  // namespace

TEST_CASE("a pendulum's inverse dynamics, mass matrix and gravity torque are those of its closed form",
          "[robot][dynamics]") {
  const double m = 1.5, l = 0.7, b = 0.03, g = 9.81;
  const robot::Model model = pendulum(m, l, b);
  robot::DynamicsData data(model);
  for (double q : {-2.0, -0.3, 0.0, 0.4, 1.9}) {
    const Eigen::VectorXd Q = Eigen::VectorXd::Constant(1, q);
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(1, 0.8), qdd = Eigen::VectorXd::Constant(1, -1.3);
    CHECK(robot::massMatrix(model, data, Q)(0, 0) == Approx(m * l * l + b).epsilon(1e-14));
    CHECK(robot::gravityTorques(model, data, Q)[0] == Approx(m * g * l * std::sin(q)).margin(1e-14));
    CHECK(robot::coriolisTorques(model, data, Q, qd)[0] == Approx(0.0).margin(1e-14));
    CHECK(robot::inverseDynamics(model, data, Q, qd, qdd)[0] ==
          Approx((m * l * l + b) * -1.3 + m * g * l * std::sin(q)).epsilon(1e-14));
    CHECK(robot::potentialEnergy(model, data, Q) == Approx(-m * g * l * std::cos(q)).margin(1e-14));
    CHECK(robot::kineticEnergy(model, data, Q, qd) == Approx(0.5 * (m * l * l + b) * 0.64).epsilon(1e-14));
  }
}

TEST_CASE("kinetic plus potential energy stays constant along a passive motion integrated finely",
          "[robot][dynamics]") {
  std::mt19937 rng(3);
  for (const robot::Model& model :
       {robot::toyArmModel(), robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf")}) {
    INFO(model.name());
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(model.dof(), 0.5);
    CHECK(energyDrift(model, q, qd, 1.0, 1e-4) <= 1e-6);
  }
}

TEST_CASE("an external wrench on a link changes the torques by the link's body Jacobian transposed",
          "[robot][dynamics]") {
  const robot::Model model = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  robot::DynamicsData data(model);
  robot::JacobianData jd(model);
  robot::Matrix6Xd J(6, model.dof());
  std::mt19937 rng(8);
  const int link = static_cast<int>(model.links().size()) - 1;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    const Eigen::VectorXd qd = Eigen::VectorXd::Random(model.dof()), qdd = Eigen::VectorXd::Random(model.dof());
    const Eigen::VectorXd free = robot::inverseDynamics(model, data, q, qd, qdd);
    robot::Vector6d F;
    F << 3.0, -1.0, 2.0, 0.2, 0.5, -0.4;  // N and N m, in the link's frame at its origin
    data.F_ext[static_cast<std::size_t>(link)] = F;
    data.use_external = true;
    const Eigen::VectorXd pushed = robot::inverseDynamics(model, data, q, qd, qdd);
    const Eigen::VectorXd qdd_pushed = robot::forwardDynamics(model, data, q, qd, free);
    data.use_external = false;
    robot::updateKinematics(model, q, jd);
    robot::linkJacobian(model, jd, link, robot::TwistFrame::Body, J);
    CHECK((pushed - (free - J.transpose() * F)).cwiseAbs().maxCoeff() <= 1e-12);
    // the same torques with the wrench give the accelerations of M qdd' = M qdd + J^T F
    const Eigen::MatrixXd M = robot::massMatrix(model, data, q);
    CHECK((M * (qdd_pushed - qdd) - J.transpose() * F).cwiseAbs().maxCoeff() <= 1e-9);
  }
}

TEST_CASE("the centre of mass is the mass-weighted mean of the links' centres in forward kinematics",
          "[robot][dynamics]") {
  const robot::Model model = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  robot::DynamicsData data(model);
  data.X_WR = robot::Pose::fromRpy(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1, 2, 3));
  std::mt19937 rng(4);
  const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
  robot::KinematicsData kd(model);
  kd.X_WR = data.X_WR;
  robot::forwardKinematics(model, q, kd);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t l = 0; l < model.links().size(); ++l)
    if (const auto& in = model.links()[l].inertial) moment += in->mass * (kd.X_WL[l] * in->X_LI.p);
  CHECK((robot::centreOfMass(model, data, q) - moment / model.totalMass()).norm() <= 1e-14);
  CHECK(robot::potentialEnergy(model, data, q) == Approx(9.81 * moment.z()).epsilon(1e-13));
}

TEST_CASE("the dynamics refuse vectors of the wrong size, naming what was expected", "[robot][dynamics]") {
  const robot::Model model = robot::toyArmModel();
  robot::DynamicsData data(model);
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3), two = Eigen::VectorXd::Zero(2);
  CHECK_THROWS_WITH(robot::inverseDynamics(model, data, two, three, three), "expected 3 joint values, got 2");
  CHECK_THROWS_WITH(robot::inverseDynamics(model, data, three, two, three), "expected 3 joint velocities, got 2");
  CHECK_THROWS_WITH(robot::forwardDynamics(model, data, three, three, two), "expected 3 joint torques, got 2");
  CHECK_THROWS_WITH(robot::massMatrix(model, data, two), "expected 3 joint values, got 2");
}
