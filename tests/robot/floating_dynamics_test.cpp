// The dynamics of a free-floating base: forward against inverse dynamics, the mass matrix against Newton-Euler,
// a free body falling as gravity says, and energy along a passive motion in zero gravity.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "../kdl/mimic_gripper.h"
#include "model_samples.h"
#include "robot/dynamics/dynamics.h"
#include "robot/dynamics/floating_dynamics.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"

namespace {

std::vector<robot::Model> floatingModels() {
  std::vector<robot::Model> models;
  models.push_back(robot::toyArmModel());
  models.push_back(robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf"));
  // the gripper's base gets a mass: a massless free root would turn with its first joint, a singular mass matrix
  std::string gripper = test_models::kMimicGripperUrdf;
  gripper.replace(gripper.find(R"(<link name="base"/>)"), 19,
                  R"(<link name="base"><inertial><origin xyz="0 0.01 0.1"/><mass value="1.5"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.008"/></inertial></link>)");
  models.push_back(robot::loadUrdfString(gripper, "mimic_gripper.urdf"));
  return models;
}

robot::Vector6d randomTwist(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  robot::Vector6d V;
  for (int i = 0; i < 6; ++i) V[i] = u(rng);
  return V;
}

Eigen::VectorXd randomVector(Eigen::Index n, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace

TEST_CASE("floating forward dynamics leaves no wrench on the root and gives back the torques in inverse dynamics",
          "[robot][dynamics][floating]") {
  std::mt19937 rng(11);
  for (const robot::Model& model : floatingModels()) {
    INFO(model.name());
    robot::DynamicsData data(model);
    const Eigen::Index n = model.dof();
    for (int k = 0; k < 300; ++k) {
      data.X_WR = robot::Pose::fromRpy(randomTwist(rng, 3).head<3>(), randomTwist(rng, 1).tail<3>());
      const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
      const robot::Vector6d V = randomTwist(rng, 2);
      const Eigen::VectorXd qd = randomVector(n, rng, 2), tau = randomVector(n, rng, 5);
      const Eigen::VectorXd nu_dot = robot::floatingForwardDynamics(model, data, q, V, qd, tau);
      const Eigen::VectorXd back =
          robot::floatingInverseDynamics(model, data, q, V, qd, nu_dot.head<6>(), nu_dot.tail(n));
      const double scale = std::max(1.0, tau.cwiseAbs().maxCoeff());
      CHECK(back.head<6>().cwiseAbs().maxCoeff() <= 1e-9 * scale);
      CHECK((back.tail(n) - tau).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    }
  }
}

TEST_CASE("the floating mass matrix is symmetric positive definite and agrees with Newton-Euler",
          "[robot][dynamics][floating]") {
  std::mt19937 rng(12);
  for (const robot::Model& model : floatingModels()) {
    INFO(model.name());
    robot::DynamicsData data(model);
    const Eigen::Index n = model.dof();
    double mass = 0;
    for (const robot::BodyInertial& b : robot::bodyInertials(model)) mass += b.mass;
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
      const robot::Vector6d V = randomTwist(rng, 2), A = randomTwist(rng, 3);
      const Eigen::VectorXd qd = randomVector(n, rng, 2), qdd = randomVector(n, rng, 3);
      const Eigen::MatrixXd M = robot::floatingMassMatrix(model, data, q);
      CHECK((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * M.cwiseAbs().maxCoeff());
      CHECK(Eigen::LLT<Eigen::MatrixXd>(M).info() == Eigen::Success);
      // the robot's mass about the root; the joints' block is the fixed-base mass matrix
      CHECK(M.topLeftCorner<3, 3>().isApprox(mass * Eigen::Matrix3d::Identity(), 1e-12));
      CHECK(M.bottomRightCorner(n, n).isApprox(robot::massMatrix(model, data, q), 1e-12));
      Eigen::VectorXd nu_dot(n + 6);
      nu_dot << A, qdd;
      const Eigen::VectorXd bias = robot::floatingInverseDynamics(model, data, q, V, qd, robot::Vector6d::Zero(),
                                                                  Eigen::VectorXd::Zero(n));
      const Eigen::VectorXd full = robot::floatingInverseDynamics(model, data, q, V, qd, A, qdd);
      const Eigen::VectorXd expected = M * nu_dot + bias;
      CHECK((full - expected).cwiseAbs().maxCoeff() <= 1e-10 * std::max(1.0, full.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("a free-floating robot at rest falls with gravity, its joints unmoved", "[robot][dynamics][floating]") {
  const robot::Model model = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  robot::DynamicsData data(model);
  data.X_WR = robot::Pose::fromRpy({0.3, -0.4, 1.0}, {1, 2, 3});
  std::mt19937 rng(13);
  const Eigen::VectorXd q = test_models::randomConfiguration(model, rng), zero = Eigen::VectorXd::Zero(model.dof());
  const Eigen::VectorXd nu_dot = robot::floatingForwardDynamics(model, data, q, robot::Vector6d::Zero(), zero, zero);
  // every point accelerates at g: the root's acceleration is g in its own axes, no rotation, no joint motion
  CHECK((nu_dot.head<3>() - data.X_WR.R.transpose() * data.gravity_W).norm() <= 1e-12);
  CHECK(nu_dot.segment<3>(3).norm() <= 1e-12);
  CHECK(nu_dot.tail(model.dof()).norm() <= 1e-12);
}

TEST_CASE("a free-floating robot in zero gravity keeps its kinetic energy along a passive motion",
          "[robot][dynamics][floating]") {
  std::mt19937 rng(14);
  for (const robot::Model& model : floatingModels()) {
    INFO(model.name());
    robot::DynamicsData data(model);
    data.gravity_W.setZero();  // then the motion of (q, V_R, qd) does not depend on the root's pose
    const Eigen::Index n = model.dof();
    Eigen::VectorXd x(2 * n + 6);  // q, V_R, qd
    x << test_models::randomConfiguration(model, rng), randomTwist(rng, 1), randomVector(n, rng, 0.5);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const auto rate = [&](const Eigen::VectorXd& s) {
      Eigen::VectorXd r(2 * n + 6);
      r.head(n) = s.tail(n);
      r.tail(n + 6) = robot::floatingForwardDynamics(model, data, s.head(n), s.segment<6>(n), s.tail(n), zero);
      return r;
    };
    const auto energy = [&](const Eigen::VectorXd& s) {
      return robot::floatingKineticEnergy(model, data, s.head(n), s.segment<6>(n), s.tail(n));
    };
    const double e0 = energy(x), dt = 1e-4;
    for (int k = 0; k < 10000; ++k) {
      const Eigen::VectorXd k1 = rate(x), k2 = rate(x + 0.5 * dt * k1), k3 = rate(x + 0.5 * dt * k2),
                            k4 = rate(x + dt * k3);
      x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    CHECK(e0 > 0.01);
    CHECK(std::abs(energy(x) - e0) <= 1e-6 * e0);
    // and the energy is the quadratic form of the mass matrix
    const Eigen::VectorXd nu = x.tail(n + 6);
    CHECK(energy(x) == Approx(0.5 * nu.dot(robot::floatingMassMatrix(model, data, x.head(n)) * nu)).epsilon(1e-12));
  }
}

TEST_CASE("floating dynamics name a vector of the wrong size", "[robot][dynamics][floating]") {
  const robot::Model& model = robot::toyArmModel();
  robot::DynamicsData data(model);
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3), two = Eigen::VectorXd::Zero(2);
  const robot::Vector6d V = robot::Vector6d::Zero();
  CHECK_THROWS_WITH(robot::floatingForwardDynamics(model, data, two, V, three, three),
                    "expected 3 joint values, got 2");
  CHECK_THROWS_WITH(robot::floatingInverseDynamics(model, data, three, V, three, V, two),
                    "expected 3 joint accelerations, got 2");
  CHECK_THROWS_WITH(robot::floatingMassMatrix(model, data, two), "expected 3 joint values, got 2");
}
