// Twist and point Jacobians against central differences of forward kinematics, and the homework's point velocity.
#include "robot/kinematics/jacobian.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "model_samples.h"
#include "robot/kinematics/kinematic_chain.h"
#include "robot/math/rotation.h"
#include "robot/builtin/toy_arm.h"

namespace {

// The twists per unit q_i of every link from the pose derivatives: space [dp - w x p; w] with [w] = dR R^T,
// body [R^T dp; w_b] with [w_b] = R^T dR.
struct Differenced {
  robot::Matrix6Xd space, body;
};
std::vector<Differenced> differencedJacobians(const robot::Model& model, const Eigen::VectorXd& q) {
  const std::vector<robot::Pose> X = robot::computeLinkPoses(model, q);
  std::vector<Differenced> out(
      X.size(), Differenced{robot::Matrix6Xd::Zero(6, model.dof()), robot::Matrix6Xd::Zero(6, model.dof())});
  for (int i = 0; i < model.dof(); ++i) {
    const auto d = test_models::poseDerivatives(model, q, i);
    for (size_t l = 0; l < X.size(); ++l) {
      const Eigen::Vector3d w = test_models::vee(d[l].dR * X[l].R.transpose());
      out[l].space.col(i) << d[l].dp - w.cross(X[l].p), w;
      out[l].body.col(i) << X[l].R.transpose() * d[l].dp, test_models::vee(X[l].R.transpose() * d[l].dR);
    }
  }
  return out;
}

// The largest difference between the Jacobians of every link and their central-difference values over n
// random configurations.
double worstJacobianError(const robot::Model& model, int n, unsigned seed) {
  std::mt19937 rng(seed);
  robot::JacobianData data(model);
  robot::Matrix6Xd J(6, model.dof());
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    const auto expected = differencedJacobians(model, q);
    robot::updateKinematics(model, q, data);
    for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
      robot::linkJacobian(model, data, l, robot::TwistFrame::Space, J);
      worst = std::max(worst, (J - expected[l].space).cwiseAbs().maxCoeff());
      robot::linkJacobian(model, data, l, robot::TwistFrame::Body, J);
      worst = std::max(worst, (J - expected[l].body).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("space and body jacobians of every toy-arm link match central differences of forward kinematics",
          "[robot][jacobian]") {
  const double worst = worstJacobianError(robot::toyArmModel(), 1000, 1);
  INFO("largest difference " << worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("space and body jacobians of random branched models with tilted axes match central differences",
          "[robot][jacobian]") {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const robot::Model model = test_models::randomTree(seed, 10);
    const double worst = worstJacobianError(model, 200, seed);
    INFO(model.name() << ": largest difference " << worst);
    CHECK(worst <= 1e-12);
  }
}

TEST_CASE("the body jacobian is the space jacobian moved by the adjoint of the inverse link pose",
          "[robot][jacobian]") {
  const robot::Model model = test_models::randomTree(42, 10);
  std::mt19937 rng(7);
  robot::JacobianData data(model);
  robot::Matrix6Xd Js(6, model.dof()), Jb(6, model.dof());
  for (int k = 0; k < 100; ++k) {
    robot::updateKinematics(model, test_models::randomConfiguration(model, rng), data);
    for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
      robot::linkJacobian(model, data, l, robot::TwistFrame::Space, Js);
      robot::linkJacobian(model, data, l, robot::TwistFrame::Body, Jb);
      // Ad(X_LW) for [v; w]: w_b = R^T w_s, v_b = R^T (v_s + w_s x p)
      const robot::Pose& X = data.kinematics.X_WL[l];
      Eigen::Matrix<double, 6, 6> Ad = Eigen::Matrix<double, 6, 6>::Zero();
      Ad.topLeftCorner<3, 3>() = X.R.transpose();
      Ad.topRightCorner<3, 3>() = -X.R.transpose() * robot::skew(X.p);
      Ad.bottomRightCorner<3, 3>() = X.R.transpose();
      REQUIRE((Ad * Js - Jb).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}

TEST_CASE("a link's space jacobian has zero columns for joints that do not move it", "[robot][jacobian]") {
  const robot::Model model = robot::toyArmModel();
  robot::JacobianData data(model);
  robot::updateKinematics(model, Eigen::Vector3d(0.3, 0.2, 0.1), data);
  robot::Matrix6Xd J(6, 3);
  robot::linkJacobian(model, data, model.findLink("link1"), robot::TwistFrame::Space, J);
  CHECK(J.col(0).norm() > 0.5);
  CHECK(J.col(1).norm() == 0.0);
  CHECK(J.col(2).norm() == 0.0);
  // joint1 turns about -z through the origin: w = (0, 0, -1), v = p x a = 0
  CHECK((J.col(0) - (Eigen::Matrix<double, 6, 1>() << 0, 0, 0, 0, 0, -1).finished()).norm() < 1e-15);
}

TEST_CASE("point jacobians match central differences of the point's world position", "[robot][jacobian]") {
  const robot::Model model = test_models::randomTree(3, 10);
  std::mt19937 rng(11);
  robot::JacobianData data(model);
  robot::Matrix3Xd Jv(3, model.dof());
  const Eigen::Vector3d p_LP(0.3, -0.2, 0.45);
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    robot::updateKinematics(model, q, data);
    const Eigen::VectorXd qdot = Eigen::VectorXd::Random(model.dof());
    for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
      robot::pointJacobian(model, data, l, p_LP, Jv);
      robot::Matrix3Xd expected(3, model.dof());
      for (int i = 0; i < model.dof(); ++i) {
        const auto d = test_models::poseDerivatives(model, q, i);
        expected.col(i) = d[l].dR * p_LP + d[l].dp;
      }
      worst = std::max(worst, (Jv - expected).cwiseAbs().maxCoeff());
      const Eigen::Vector3d v = robot::pointVelocity(model, data, l, p_LP, qdot);
      worst = std::max(worst, (v - expected * qdot).cwiseAbs().maxCoeff());
    }
  }
  INFO("largest difference " << worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("the velocity of the centre of left_pad matches its hand-derived closed form", "[robot][jacobian]") {
  // left_pad's centre: p = (1.6 s1 + 1.45 s12, 1.6 c1 + 1.45 c12, 0.5 - q3), so
  // dp/dt = (1.6 c1 qd1 + 1.45 c12 (qd1 + qd2), -1.6 s1 qd1 - 1.45 s12 (qd1 + qd2), -qd3)
  const robot::Model model = robot::toyArmModel();
  const int pad = model.findLink("left_pad");
  robot::JacobianData data(model);
  std::mt19937 rng(5);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    const Eigen::Vector3d qd = Eigen::Vector3d::Random() * 3;
    robot::updateKinematics(model, q, data);
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c12 = std::cos(q[0] + q[1]), s12 = std::sin(q[0] + q[1]);
    const Eigen::Vector3d expected(1.6 * c1 * qd[0] + 1.45 * c12 * (qd[0] + qd[1]),
                                   -1.6 * s1 * qd[0] - 1.45 * s12 * (qd[0] + qd[1]), -qd[2]);
    REQUIRE((robot::pointVelocity(model, data, pad, Eigen::Vector3d::Zero(), qd) - expected).norm() < 1e-13);
  }
  // the homework's question: theta = (-pi/6, pi/6, 1/2), theta-dot = (1, 2, 1); R = I there, so v_e = v_s
  robot::updateKinematics(model, Eigen::Vector3d(-M_PI / 6, M_PI / 6, 0.5), data);
  const Eigen::Vector3d v_s = robot::pointVelocity(model, data, pad, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 1));
  CHECK((v_s - Eigen::Vector3d(0.8 * std::sqrt(3.0) + 4.35, 0.8, -1.0)).norm() < 1e-14);
  CHECK((data.kinematics.X_WL[pad].p - Eigen::Vector3d(-0.8, 1.6 * std::sqrt(3.0) / 2 + 1.45, 0.0)).norm() < 1e-14);
}

TEST_CASE("jacobians reject an output of the wrong size and an unknown link", "[robot][jacobian]") {
  const robot::Model model = robot::toyArmModel();
  robot::JacobianData data(model);
  robot::updateKinematics(model, Eigen::Vector3d::Zero(), data);
  robot::Matrix6Xd J(6, 2);
  CHECK_THROWS_AS(robot::linkJacobian(model, data, 1, robot::TwistFrame::Space, J), robot::ModelError);
  robot::Matrix6Xd J3(6, 3);
  CHECK_THROWS_AS(robot::linkJacobian(model, data, 99, robot::TwistFrame::Space, J3), robot::ModelError);
  CHECK_THROWS_AS(robot::pointVelocity(model, data, 1, Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(2)),
                  robot::ModelError);
  CHECK_THROWS_WITH(robot::requireLink(model, "hand"), Catch::Matchers::Contains("no link 'hand' in toy_arm"));
}
