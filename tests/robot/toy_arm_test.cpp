// The toy arm's check values, and the closed-form T(q) against the generic forward kinematics.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"

using robot::Pose;

namespace {

Pose expectedPose(double x, double y, double z, double w, double qx, double qy, double qz) {
  return Pose::fromQuaternion(Eigen::Quaterniond(w, qx, qy, qz), Eigen::Vector3d(x, y, z));
}

// the pose of a named link from the generic FK of the built model
Pose linkPose(const robot::Model& m, const std::vector<Pose>& X, const char* name) {
  const int i = m.findLink(name);
  REQUIRE(i >= 0);
  return X[i];
}

void requireNear(const Pose& a, const Pose& b, double tol) {
  CAPTURE(robot::formatPose(a), robot::formatPose(b));
  REQUIRE(robot::translationDistance(a, b) <= tol);
  REQUIRE(robot::rotationDistance(a, b) <= tol);
}

}  // namespace

TEST_CASE("toy arm reproduces every link pose of the check values at q = 0", "[robot][toy_arm]") {
  const robot::Model m = robot::toyArmModel();
  const std::vector<Pose> X = robot::computeLinkPoses(m, Eigen::Vector3d::Zero());
  requireNear(linkPose(m, X, "base"), expectedPose(0, 0, 0, 1, 0, 0, 0), 1e-12);
  requireNear(linkPose(m, X, "link1"), expectedPose(0, 0.8, 1.7, 1, 0, 0, 0), 1e-12);
  requireNear(linkPose(m, X, "link2"), expectedPose(0, 2.4, 2.1, 1, 0, 0, 0), 1e-12);
  requireNear(linkPose(m, X, "link3"), expectedPose(0, 3.6, 2.1, 1, 0, 0, 0), 1e-12);
  requireNear(linkPose(m, X, "end_effector"), expectedPose(0, 3.6, 0.85, 1, 0, 0, 0), 1e-12);
  requireNear(linkPose(m, X, "left_pad"), expectedPose(0, 3.05, 0.5, 1, 0, 0, 0), 1e-12);
  requireNear(linkPose(m, X, "right_pad"), expectedPose(0, 4.15, 0.5, 1, 0, 0, 0), 1e-12);
}

TEST_CASE("toy arm's prismatic joint moves link3 and the end effector down by q3", "[robot][toy_arm]") {
  const robot::Model m = robot::toyArmModel();
  const std::vector<Pose> X = robot::computeLinkPoses(m, Eigen::Vector3d(0, 0, 0.7));
  requireNear(linkPose(m, X, "link3"), expectedPose(0, 3.6, 1.4, 1, 0, 0, 0), 1e-12);
  requireNear(linkPose(m, X, "end_effector"), expectedPose(0, 3.6, 0.15, 1, 0, 0, 0), 1e-12);
  REQUIRE(linkPose(m, X, "left_pad").p.z() == Approx(-0.2).margin(1e-12));
  REQUIRE(linkPose(m, X, "right_pad").p.z() == Approx(-0.2).margin(1e-12));
}

TEST_CASE("toy arm at q = (0, pi/4, 0.7) matches the homework's printed poses", "[robot][toy_arm]") {
  const robot::Model m = robot::toyArmModel();
  const std::vector<Pose> X = robot::computeLinkPoses(m, Eigen::Vector3d(0, M_PI / 4, 0.7));
  // the homework prints six significant digits
  requireNear(linkPose(m, X, "link3"), expectedPose(1.41421, 3.01421, 1.4, 0.92388, 0, 0, -0.382683), 1e-5);
  requireNear(linkPose(m, X, "right_pad"), expectedPose(1.80312, 3.40312, -0.2, 0.92388, 0, 0, -0.382683), 1e-5);
  REQUIRE(robot::formatPose(linkPose(m, X, "link3")) == "Pose([1.41421, 3.01421, 1.4], [0.92388, 0, 0, -0.382683])");
}

TEST_CASE("closed-form T(q) matches the homework's hint at q = (0.1pi, 0.2pi, -0.3)", "[robot][toy_arm]") {
  const Eigen::Matrix4d T = robot::toyArmEndEffectorPose(Eigen::Vector3d(0.1 * M_PI, 0.2 * M_PI, -0.3)).matrix();
  Eigen::Matrix4d hint;
  hint << 0.588, 0.809, 0, 2.112, -0.809, 0.588, 0, 2.697, 0, 0, 1, 1.15, 0, 0, 0, 1;
  REQUIRE((T - hint).cwiseAbs().maxCoeff() < 5e-4);  // the hint has three decimals
}

TEST_CASE("closed form equals generic forward kinematics over 1000 random configurations", "[robot][toy_arm]") {
  const robot::Model m = robot::toyArmModel();
  robot::KinematicsData data(m);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> q1(0, 2 * M_PI), q2(-M_PI / 2, M_PI / 2), q3(-1, 1);
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d q(q1(rng), q2(rng), q3(rng));
    robot::forwardKinematics(m, q, data);
    const auto cf = robot::toyArmClosedFormPoses(q);
    for (size_t k = 0; k < robot::kToyArmFigureLinks.size(); ++k) {
      const Pose& X = data.X_WL[m.findLink(robot::kToyArmFigureLinks[k])];
      worst = std::max({worst, robot::translationDistance(X, cf[k]), robot::rotationDistance(X, cf[k])});
    }
  }
  REQUIRE(worst <= 1e-12);
}

TEST_CASE("toy arm's configuration order is joint1, joint2, joint3 with the homework's limits", "[robot][toy_arm]") {
  const robot::Model m = robot::toyArmModel();
  REQUIRE(m.dof() == 3);
  const char* names[] = {"joint1", "joint2", "joint3"};
  for (int i = 0; i < 3; ++i) REQUIRE(m.joints()[m.movableJoints()[i]].name == names[i]);
  REQUIRE(m.joints()[m.movableJoints()[0]].upper == Approx(2 * M_PI));
  REQUIRE(m.joints()[m.movableJoints()[1]].lower == Approx(-M_PI / 2));
  REQUIRE(m.joints()[m.movableJoints()[2]].type == robot::JointType::Prismatic);
  REQUIRE_THROWS_WITH(m.checkConfiguration(Eigen::Vector3d(0, 2.0, 0)),
                      Catch::Contains("joint 'joint2'") && Catch::Contains("outside its limits"));
  REQUIRE_THROWS_WITH(m.checkConfiguration(Eigen::Vector2d(0, 0)), "expected 3 joint values, got 2");
}
