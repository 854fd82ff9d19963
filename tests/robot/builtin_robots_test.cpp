// The registry of built-in robots: names, generated URDFs read back once, closed-form poses against the FK.
#include <catch2/catch.hpp>

#include <random>

#include "robot/builtin/builtin_robots.h"
#include "robot/kinematics/kinematics.h"

TEST_CASE("built-in robots are found by name and unknown names are not", "[robot][builtin]") {
  REQUIRE(robot::findBuiltinRobot("toy_arm") != nullptr);
  CHECK(robot::findBuiltinRobot("toy_arm.urdf") == nullptr);
  CHECK(robot::findBuiltinRobot("") == nullptr);
  CHECK(robot::builtinRobotNames() == "toy_arm");
}

TEST_CASE("a built-in robot's model is read back from its URDF once per process", "[robot][builtin]") {
  const robot::BuiltinRobot& toy = *robot::findBuiltinRobot("toy_arm");
  const robot::Model& a = robot::builtinRobotModel(toy);
  CHECK(&a == &robot::builtinRobotModel(toy));
  CHECK(&robot::builtinRobotUrdf(toy) == &robot::builtinRobotUrdf(toy));
  CHECK(robot::builtinRobotUrdf(toy).find("<robot name=\"toy_arm\"") != std::string::npos);
  CHECK(a.dof() == toy.build().dof());
  CHECK(a.links().size() == toy.build().links().size());
}

TEST_CASE("every built-in robot's closed-form poses equal the generic FK over random configurations",
          "[robot][builtin]") {
  std::mt19937 rng(7);
  for (const robot::BuiltinRobot& r : robot::builtinRobots()) {
    if (!r.closed_form.poses) continue;
    const robot::Model& model = robot::builtinRobotModel(r);
    const auto ranges = model.movableJoints();
    robot::KinematicsData data(model);
    std::vector<robot::Pose> X_cf;
    for (int k = 0; k < 200; ++k) {
      Eigen::VectorXd q(model.dof());
      for (int i = 0; i < model.dof(); ++i) {
        const robot::Joint& j = model.joints()[static_cast<std::size_t>(ranges[static_cast<std::size_t>(i)])];
        std::uniform_real_distribution<double> u(j.lower, j.upper);
        q[i] = u(rng);
      }
      robot::forwardKinematics(model, q, data);
      r.closed_form.poses(q, X_cf);
      REQUIRE(X_cf.size() == r.closed_form.links.size());
      for (std::size_t l = 0; l < X_cf.size(); ++l) {
        const int li = model.findLink(r.closed_form.links[l]);
        REQUIRE(li >= 0);
        CHECK(robot::translationDistance(X_cf[l], data.X_WL[static_cast<std::size_t>(li)]) < 1e-12);
        CHECK(robot::rotationDistance(X_cf[l], data.X_WL[static_cast<std::size_t>(li)]) < 1e-12);
      }
    }
  }
}
