// Generic forward kinematics on small hand-made models.
#include <catch2/catch.hpp>
#include <cmath>

#include "robot/kinematics.h"
#include "robot/model.h"

namespace {

robot::ModelDef twoLinkDef(robot::JointType type, const Eigen::Vector3d& axis, const robot::Pose& X_PJ) {
  robot::ModelDef d;
  d.name = "two";
  d.links = {robot::LinkDef{"a", {}, {}, {}}, robot::LinkDef{"b", {}, {}, {}}};
  robot::JointDef j;
  j.name = "j";
  j.type = type;
  j.parent = "a";
  j.child = "b";
  j.X_PJ = X_PJ;
  j.axis = axis;
  j.lower = -10;
  j.upper = 10;
  d.joints = {j};
  return d;
}

}  // namespace

TEST_CASE("revolute joint rotates the child about its axis through the joint origin", "[robot][kinematics]") {
  const robot::Pose X_PJ = robot::Pose::fromRpy({0.3, -0.2, 0.9}, {1, 2, 3});
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -0.5).normalized();
  const robot::Model m = robot::Model::create(twoLinkDef(robot::JointType::Revolute, axis, X_PJ));
  const double q = 0.77;
  const auto X = robot::computeLinkPoses(m, Eigen::VectorXd::Constant(1, q));
  const robot::Pose expected = X_PJ * robot::Pose{Eigen::AngleAxisd(q, axis).toRotationMatrix(), {0, 0, 0}};
  REQUIRE((X[1].R - expected.R).norm() < 1e-14);
  REQUIRE((X[1].p - expected.p).norm() < 1e-14);
}

TEST_CASE("prismatic joint translates the child by q along its axis in the joint frame", "[robot][kinematics]") {
  const robot::Pose X_PJ = robot::Pose::fromRpy({0, 0, M_PI / 2}, {1, 0, 0});
  const robot::Model m = robot::Model::create(twoLinkDef(robot::JointType::Prismatic, {1, 0, 0}, X_PJ));
  const auto X = robot::computeLinkPoses(m, Eigen::VectorXd::Constant(1, 0.5));
  // the joint frame's x axis is the world's y axis
  REQUIRE((X[1].p - Eigen::Vector3d(1, 0.5, 0)).norm() < 1e-15);
}

TEST_CASE("forward kinematics rejects a configuration of the wrong size", "[robot][kinematics]") {
  const robot::Model m = robot::Model::create(twoLinkDef(robot::JointType::Continuous, {0, 0, 1}, {}));
  robot::KinematicsData data(m);
  REQUIRE_THROWS_WITH(robot::forwardKinematics(m, Eigen::VectorXd::Zero(2), data), "expected 1 joint values, got 2");
}

TEST_CASE("forward kinematics places the root at the data's base pose", "[robot][kinematics]") {
  const robot::Model m = robot::Model::create(twoLinkDef(robot::JointType::Fixed, {0, 0, 1}, robot::Pose::translation({0, 0, 1})));
  robot::KinematicsData data(m);
  data.X_WR = robot::Pose::translation({5, 0, 0});
  robot::forwardKinematics(m, Eigen::VectorXd::Zero(0), data);
  REQUIRE((data.X_WL[1].p - Eigen::Vector3d(5, 0, 1)).norm() == 0.0);
}

TEST_CASE("model rejects a zero axis, reversed limits and a link with two parents", "[robot][model]") {
  REQUIRE_THROWS_WITH(robot::Model::create(twoLinkDef(robot::JointType::Revolute, {0, 0, 0}, {})),
                      "joint 'j': axis is zero");
  auto d = twoLinkDef(robot::JointType::Revolute, {0, 0, 1}, {});
  d.joints[0].lower = 1;
  d.joints[0].upper = -1;
  REQUIRE_THROWS_WITH(robot::Model::create(d), Catch::Contains("lower limit 1 is above upper limit -1"));
  d = twoLinkDef(robot::JointType::Fixed, {0, 0, 1}, {});
  d.links.push_back(robot::LinkDef{"c", {}, {}, {}});
  robot::JointDef j2 = d.joints[0];
  j2.name = "j2";
  j2.parent = "c";
  d.joints.push_back(j2);
  REQUIRE_THROWS_WITH(robot::Model::create(d), Catch::Contains("link 'b' has two parents"));
}
