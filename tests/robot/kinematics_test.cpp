// Generic forward kinematics on small hand-made models.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "robot/kinematics/kinematics.h"
#include "robot/math/sin_cos.h"
#include "robot/model/model.h"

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

// Every link's X_WL composed joint by joint from the model's own transforms: X_WC = X_WP X_PJ motion(q).
std::vector<robot::Pose> composedLinkPoses(const robot::Model& m, const Eigen::VectorXd& q) {
  std::vector<robot::Pose> X(m.links().size());
  for (int ji : m.traversal()) {
    const robot::Joint& j = m.joints()[ji];
    robot::Pose motion;
    if (j.type == robot::JointType::Prismatic) motion.p = q[j.q_index] * j.axis;
    if (j.type == robot::JointType::Revolute || j.type == robot::JointType::Continuous)
      motion.R = robot::rotationAboutAxis(j.axis, q[j.q_index]);
    X[j.child_link] = X[j.parent_link] * j.X_PJ * motion;
  }
  return X;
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

TEST_CASE("forward kinematics agrees with composed joint transforms for axes along x, y, z and oblique ones",
          "[robot][kinematics]") {
  // a chain whose joints cover every fast path and the general ones: unrotated and rotated joint frames,
  // revolute axes along +x, -y, +z and an oblique axis, a continuous joint, prismatic joints, fixed joints
  const std::vector<std::pair<robot::JointType, Eigen::Vector3d>> joints = {
      {robot::JointType::Revolute, Eigen::Vector3d::UnitX()},
      {robot::JointType::Revolute, -Eigen::Vector3d::UnitY()},
      {robot::JointType::Fixed, Eigen::Vector3d::UnitX()},
      {robot::JointType::Continuous, Eigen::Vector3d::UnitZ()},
      {robot::JointType::Revolute, Eigen::Vector3d(1, 2, -2).normalized()},
      {robot::JointType::Prismatic, Eigen::Vector3d::UnitZ()},
      {robot::JointType::Prismatic, Eigen::Vector3d(0, 3, 4) / 5.0},
      {robot::JointType::Fixed, Eigen::Vector3d::UnitX()},
  };
  for (const bool rotated : {false, true}) {
    robot::ModelDef d;
    d.name = "chain";
    d.links.push_back(robot::LinkDef{"l0", {}, {}, {}});
    for (size_t i = 0; i < joints.size(); ++i) {
      d.links.push_back(robot::LinkDef{"l" + std::to_string(i + 1), {}, {}, {}});
      robot::JointDef j;
      j.name = "j" + std::to_string(i);
      j.type = joints[i].first;
      j.parent = "l" + std::to_string(i);
      j.child = "l" + std::to_string(i + 1);
      j.axis = joints[i].second;
      j.lower = -3;
      j.upper = 3;
      const Eigen::Vector3d rpy = rotated ? Eigen::Vector3d(0.3 * i, -0.2, 0.1 * i) : Eigen::Vector3d::Zero();
      j.X_PJ = robot::Pose::fromRpy(rpy, Eigen::Vector3d(0.1 * i, 0.2, -0.3));
      d.joints.push_back(j);
    }
    const robot::Model m = robot::Model::create(d);
    Eigen::VectorXd q(m.dof());
    for (int i = 0; i < m.dof(); ++i) q[i] = 0.37 * (i + 1) - 1.1;
    const auto X = robot::computeLinkPoses(m, q);
    robot::Pose X_W;  // composed by hand: X_PJ, then the joint's own motion
    for (size_t i = 0; i < joints.size(); ++i) {
      const robot::Joint& j = m.joints()[i];
      robot::Pose motion;
      if (j.type == robot::JointType::Prismatic) motion.p = q[j.q_index] * j.axis;
      if (j.type == robot::JointType::Revolute || j.type == robot::JointType::Continuous)
        motion.R = robot::rotationAboutAxis(j.axis, q[j.q_index]);
      X_W = X_W * j.X_PJ * motion;
      INFO("rotated joint frames: " << rotated << ", link " << i + 1);
      CHECK(robot::translationDistance(X[i + 1], X_W) < 1e-14);
      CHECK(robot::rotationDistance(X[i + 1], X_W) < 1e-7);  // acos near 1 loses half the digits
      CHECK((X[i + 1].R - X_W.R).cwiseAbs().maxCoeff() < 1e-14);
    }
  }
}

TEST_CASE("forward kinematics agrees with composed joint transforms for quarter-turn origins and negative axes",
          "[robot][kinematics]") {
  // chains of four joints from the root: every origin rpy with angles in {0, pi/2, -pi/2, pi, 0.4} (the quarter
  // turns of DH-style arms, and turns about one frame axis) with every axis +-x, +-y, +-z, as revolute,
  // continuous, prismatic and fixed joints, origins with zero and non-zero components
  const double angles[] = {0.0, M_PI / 2, -M_PI / 2, M_PI, 0.4};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(),  -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                  -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitZ()};
  const robot::JointType types[] = {robot::JointType::Revolute, robot::JointType::Continuous,
                                    robot::JointType::Prismatic, robot::JointType::Fixed};
  robot::ModelDef d;
  d.name = "quarter_turns";
  d.links.push_back(robot::LinkDef{"root", {}, {}, {}});
  int n = 0;
  for (double roll : angles)
    for (double pitch : angles)
      for (double yaw : angles)
        for (const Eigen::Vector3d& axis : axes)
          for (const robot::JointType type : types) {
            const std::string child = "l" + std::to_string(n + 1);
            d.links.push_back(robot::LinkDef{child, {}, {}, {}});
            robot::JointDef j;
            j.name = "j" + std::to_string(n);
            j.type = type;
            j.parent = n % 4 == 0 ? "root" : "l" + std::to_string(n);
            j.child = child;
            j.axis = axis;
            j.lower = -10;
            j.upper = 10;
            j.X_PJ = robot::Pose::fromRpy({roll, pitch, yaw}, Eigen::Vector3d(n % 2 * 0.3, n % 3 * -0.2, 0.1));
            d.joints.push_back(j);
            ++n;
          }
  const robot::Model m = robot::Model::create(d);
  robot::KinematicsData data(m);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-10.0, 10.0);  // several turns, every quadrant of sin and cos
  double worst = 0;
  for (int c = 0; c < 20; ++c) {
    Eigen::VectorXd q(m.dof());
    for (int i = 0; i < m.dof(); ++i)  // prismatic joints within +-1 m
      q[i] = u(rng) * (m.joints()[m.movableJoints()[i]].type == robot::JointType::Prismatic ? 0.1 : 1.0);
    robot::forwardKinematics(m, q, data);
    const std::vector<robot::Pose> X = composedLinkPoses(m, q);
    for (size_t l = 0; l < X.size(); ++l)
      worst = std::max({worst, (data.X_WL[l].R - X[l].R).cwiseAbs().maxCoeff(),
                        (data.X_WL[l].p - X[l].p).cwiseAbs().maxCoeff()});
  }
  INFO("largest difference " << worst << " over " << n << " joints");
  CHECK(worst < 1e-14);
}

TEST_CASE("sinCos matches std::sin and std::cos to two units of roundoff for any angle", "[robot][kinematics]") {
  std::vector<double> xs = {0.0, -0.0, 1e-300, -1e-12, M_PI, -M_PI, M_PI / 2, 1e5, -1e5, 1e5 + 0.5, 1e300};
  for (int k = -400; k <= 400; ++k)  // around the multiples of pi/4, where the quadrant changes
    for (const double x : {k * M_PI / 4, std::nextafter(k * M_PI / 4, -1e9), std::nextafter(k * M_PI / 4, 1e9)})
      xs.push_back(x);
  std::mt19937 rng(5);
  for (const double range : {1e-3, 3.5, 10.0, 1e5, 1e7})
    for (int i = 0; i < 20000; ++i) xs.push_back(std::uniform_real_distribution<double>(-range, range)(rng));
  double worst = 0;
  for (const double x : xs) {
    double s = 0, c = 0;
    robot::sinCos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  INFO("largest difference " << worst << " over " << xs.size() << " angles");
  CHECK(worst <= 2 * std::numeric_limits<double>::epsilon());
  double s = 1, c = 0;
  robot::sinCos(0.0, s, c);
  CHECK((s == 0.0 && c == 1.0));
  robot::sinCos(std::numeric_limits<double>::infinity(), s, c);
  CHECK((std::isnan(s) && std::isnan(c)));
  robot::sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  CHECK((std::isnan(s) && std::isnan(c)));
}
