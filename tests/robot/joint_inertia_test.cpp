#include <catch2/catch.hpp>
#include <random>

#include "robot/dynamics/joint_inertia.h"
#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"

namespace {

// Twice the kinetic energy of the whole robot moving with joint velocity e_i (unit speed of joint qi), from
// link velocities taken by central differences of the forward kinematics: an independent route to M_ii.
double twiceKineticEnergy(const robot::Model& model, const Eigen::VectorXd& q, int qi) {
  const double h = 1e-6;
  Eigen::VectorXd qp = q, qm = q;
  qp[qi] += h;
  qm[qi] -= h;
  const auto Xp = robot::computeLinkPoses(model, qp), Xm = robot::computeLinkPoses(model, qm);
  const auto X = robot::computeLinkPoses(model, q);
  double e2 = 0;
  for (size_t li = 0; li < model.links().size(); ++li) {
    const auto& in = model.links()[li].inertial;
    if (!in) continue;
    const Eigen::Vector3d cp = (Xp[li] * in->X_LI).p, cm = (Xm[li] * in->X_LI).p;
    const Eigen::Vector3d v = (cp - cm) / (2 * h);
    const Eigen::Matrix3d dR = (Xp[li].R - Xm[li].R) / (2 * h);
    const Eigen::Matrix3d W = dR * X[li].R.transpose();  // the skew matrix of the angular velocity
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    const Eigen::Matrix3d R_WI = X[li].R * in->X_LI.R;
    e2 += in->mass * v.squaredNorm() + w.dot(R_WI * in->I_I * R_WI.transpose() * w);
  }
  return e2;
}

}  // namespace

TEST_CASE("joint inertias of the toy arm equal twice the kinetic energy at unit joint speed", "[robot][dynamics]") {
  const robot::Model arm = robot::toyArmModel();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(3);
    q << 2 * M_PI * u(rng), M_PI * (u(rng) - 0.5), 2 * u(rng) - 1;
    const Eigen::VectorXd M = robot::jointInertias(arm, q);
    for (int qi = 0; qi < 3; ++qi) CHECK(M[qi] == Approx(twiceKineticEnergy(arm, q, qi)).epsilon(1e-6));
  }
}

TEST_CASE("the prismatic joint of the toy arm moves the mass of link3, the end effector and both pads",
          "[robot][dynamics]") {
  const robot::Model arm = robot::toyArmModel();
  const Eigen::VectorXd M = robot::jointInertias(arm, Eigen::Vector3d(1.0, 0.5, 0.2));
  CHECK(M[2] == Approx(1.0 + 0.5 + 2 * 0.2).epsilon(1e-12));
  // joint1 moves everything joint2 moves, and more
  CHECK(M[0] > M[1]);
}

TEST_CASE("joint inertias reject a configuration of the wrong size", "[robot][dynamics]") {
  REQUIRE_THROWS_WITH(robot::jointInertias(robot::toyArmModel(), Eigen::VectorXd::Zero(2)),
                      Catch::Matchers::Contains("expected 3 joint values, got 2"));
}
