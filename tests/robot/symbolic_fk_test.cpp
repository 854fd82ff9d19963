// Forward kinematics as expressions: the toy arm's T(q) as a student writes it, and every link of every robot
// evaluated against the numeric forward kinematics.
#include "robot/analysis/symbolic_fk.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "model_samples.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"

namespace {

using robot::TrigPolynomial;

// the largest entry difference between the expression and forward kinematics over n random configurations, for
// every link; `printed` evaluates the expression with its constants rounded as printed
double worstDeviation(const robot::Model& model, int n, bool printed) {
  std::vector<robot::SymbolicPose> poses;
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    poses.push_back(robot::symbolicForwardKinematics(model, l));
    if (printed) {
      robot::SymbolicPose& X = poses.back();
      for (auto& row : X.R)
        for (TrigPolynomial& e : row) e = e.rounded(X.decimals);
      for (TrigPolynomial& e : X.p) e = e.rounded(X.decimals);
    }
  }
  std::mt19937 rng(17);
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    const std::vector<robot::Pose> X = robot::computeLinkPoses(model, q);
    for (size_t l = 0; l < X.size(); ++l) {
      const robot::Pose S = poses[l].evaluate(q);
      worst = std::max({worst, (S.R - X[l].R).cwiseAbs().maxCoeff(), (S.p - X[l].p).cwiseAbs().maxCoeff()});
    }
  }
  return worst;
}

robot::Model asset(const std::string& name) { return robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/" + name + ".urdf"); }

}  // namespace

TEST_CASE("the toy arm's end effector T(q) comes out as written by hand, with the angle sum q1 + q2",
          "[robot][symbolic]") {
  const robot::Model model = robot::toyArmModel();
  const robot::SymbolicPose X = robot::symbolicForwardKinematics(model, model.findLink("end_effector"));
  CHECK(X.entryText(0, 0) == "cos(q1 + q2)");
  CHECK(X.entryText(0, 1) == "sin(q1 + q2)");
  CHECK(X.entryText(0, 2) == "0");
  CHECK(X.entryText(1, 0) == "-sin(q1 + q2)");
  CHECK(X.entryText(1, 1) == "cos(q1 + q2)");
  CHECK(X.entryText(2, 2) == "1");
  CHECK(X.entryText(0, 3) == "1.6 sin(q1) + 2 sin(q1 + q2)");
  CHECK(X.entryText(1, 3) == "1.6 cos(q1) + 2 cos(q1 + q2)");
  CHECK(X.entryText(2, 3) == "0.85 - q3");
  CHECK(X.entryText(3, 3) == "1");
  CHECK_THAT(X.latex(), Catch::Matchers::Contains("1.6 \\sin q_{1} + 2 \\sin(q_{1} + q_{2})"));
  CHECK_THAT(X.latex(), Catch::Matchers::Contains("-\\sin(q_{1} + q_{2}) & \\cos(q_{1} + q_{2}) & 0 &"));
  // the homework's check value T([0.1 pi, 0.2 pi, -0.3])
  const robot::Pose T = X.evaluate(Eigen::Vector3d(0.1 * M_PI, 0.2 * M_PI, -0.3));
  CHECK((T.p - Eigen::Vector3d(2.112, 2.697, 1.15)).cwiseAbs().maxCoeff() < 5e-4);
  CHECK(T.R(0, 0) == Approx(0.588).margin(5e-4));
  CHECK(T.R(0, 1) == Approx(0.809).margin(5e-4));
}

TEST_CASE("expressions of every toy-arm link equal forward kinematics at 1000 configurations", "[robot][symbolic]") {
  const robot::Model model = robot::toyArmModel();
  CHECK(worstDeviation(model, 1000, false) <= 1e-12);
  CHECK(worstDeviation(model, 1000, true) <= 1e-12);  // its constants print exactly
}

TEST_CASE("expressions of every link of the 7-DoF arm and the toy car equal forward kinematics", "[robot][symbolic]") {
  for (const char* name : {"seven_dof_arm", "toy_car"}) {
    const robot::Model model = asset(name);
    INFO(name);
    CHECK(worstDeviation(model, 1000, false) <= 1e-12);
    // as printed, each constant is off by at most half a unit in its last decimal (the arm's 4 decimals make
    // cos(pi/4) 0.7071, 7e-6 off), so no entry is more than 1e-4 off
    CHECK(worstDeviation(model, 200, true) <= 1e-4);
  }
}

TEST_CASE("expressions of random branched models with tilted axes equal forward kinematics", "[robot][symbolic]") {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const robot::Model model = test_models::randomTree(seed, 6);
    INFO(model.name());
    CHECK(worstDeviation(model, 200, false) <= 1e-12);
  }
}

TEST_CASE("the simplifier merges angle sums and differences and sin^2 + cos^2, keeping what does not match",
          "[robot][symbolic]") {
  const int n = 3;
  const TrigPolynomial s1 = TrigPolynomial::sinOf(0, n), c1 = TrigPolynomial::cosOf(0, n);
  const TrigPolynomial s2 = TrigPolynomial::sinOf(1, n), c2 = TrigPolynomial::cosOf(1, n);
  TrigPolynomial sum = (c1 * c2).scaled(2.5) + (s1 * s2).scaled(-2.5);
  sum.simplify();
  CHECK(sum.text() == "2.5 cos(q1 + q2)");
  TrigPolynomial difference = s1 * c2 + (c1 * s2).scaled(-1);
  difference.simplify();
  CHECK(difference.text() == "sin(q1 - q2)");
  TrigPolynomial reversed = c1 * s2 + (s1 * c2).scaled(-1);  // sin(q2 - q1) = -sin(q1 - q2)
  reversed.simplify();
  CHECK(reversed.text() == "-sin(q1 - q2)");
  TrigPolynomial one =
      (s1 * s1 * TrigPolynomial::valueOf(2, n)).scaled(3) + (c1 * c1 * TrigPolynomial::valueOf(2, n)).scaled(3);
  one.simplify();
  CHECK(one.text() == "3 q3");
  TrigPolynomial cos2 = TrigPolynomial::constant(2) + (s1 * s1).scaled(-2);
  cos2.simplify();
  CHECK(cos2.text() == "2 cos(q1)^2");
  // coefficients that differ a little merge with the difference kept: the value does not change
  TrigPolynomial near = c1 * c2 + (s1 * s2).scaled(-(1 + 1e-11));
  const Eigen::Vector3d q(0.3, -1.1, 0.2);
  const double before = near.evaluate(q);
  near.simplify();
  CHECK(near.evaluate(q) == Approx(before).epsilon(1e-15));
  CHECK(near.text() == "cos(q1 + q2)");
  // unrelated terms stay
  TrigPolynomial other = c1 * c2 + s1 * c2;
  other.simplify();
  CHECK(other.terms().size() == 2);
}
