// The lowest point of shapes and robots: exact for primitives in any orientation, against sampled surfaces.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "robot/kinematics/lowest_point.h"
#include "robot/builtin/toy_arm.h"
#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"

TEST_CASE("the lowest point of a box, sphere, cylinder and capsule in any orientation is exact",
          "[robot][geometry]") {
  const robot::Pose X = robot::Pose::fromRpy(Eigen::Vector3d(0.3, -0.7, 1.1), Eigen::Vector3d(1, 2, 3));
  // brute force over each shape's surface: the lowest of many surface points approaches the exact value from above
  const auto sampled = [&](const robot::Geometry& g) {
    double lowest = std::numeric_limits<double>::infinity();
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double u = M_PI * i / n, v = 2 * M_PI * j / n;
        Eigen::Vector3d p;
        const Eigen::Vector3d dir(std::sin(u) * std::cos(v), std::sin(u) * std::sin(v), std::cos(u));
        switch (g.type) {
          case robot::GeometryType::Box: p = 0.5 * g.box_size.cwiseProduct(dir.cwiseSign()); break;
          case robot::GeometryType::Sphere: p = g.radius * dir; break;
          case robot::GeometryType::Cylinder:
            p = Eigen::Vector3d(g.radius * std::cos(v), g.radius * std::sin(v), (i % 2 ? 0.5 : -0.5) * g.length);
            break;
          default:  // capsule: a sphere swept along z
            p = g.radius * dir + Eigen::Vector3d(0, 0, (dir.z() > 0 ? 0.5 : -0.5) * g.length);
        }
        lowest = std::min(lowest, (X * p).z());
      }
    return lowest;
  };
  for (const robot::Geometry& g : {robot::Geometry::box(Eigen::Vector3d(0.4, 0.2, 1.0)), robot::Geometry::sphere(0.3),
                                   robot::Geometry::cylinder(0.2, 0.8), robot::Geometry::capsule(0.1, 0.6)}) {
    const double exact = robot::lowestPointZ(g, X);
    CHECK(exact <= sampled(g) + 1e-12);
    CHECK(sampled(g) - exact <= 2e-3);
  }
  robot::Geometry mesh;
  mesh.type = robot::GeometryType::Mesh;
  CHECK(std::isinf(robot::lowestPointZ(mesh, X)));  // no reader
}

TEST_CASE("the toy arm at q = 0 stands with its base box on z = 0", "[robot][geometry]") {
  const robot::Model model = robot::toyArmModel();
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, Eigen::Vector3d::Zero());
  CHECK(robot::lowestVisualZ(model, X_WL) == Approx(0.0).margin(1e-12));
}

namespace {

// a base box standing 0.5 m over its link frame, with an arm link whose collision sphere (radius 0.1) hangs
// 1 m below its joint and whose visual sits higher up; with_collision false leaves the collision elements out
robot::Model standingRobot(bool with_collision) {
  const std::string collision = with_collision ? R"(<collision><origin xyz="0 0 -1"/><geometry><sphere radius="0.1"/></geometry></collision>)" : "";
  return robot::loadUrdfString(R"(<robot name="stand">
  <link name="base"><visual><origin xyz="0 0 0.5"/><geometry><box size="1 1 1"/></geometry></visual></link>
  <link name="arm"><visual><geometry><sphere radius="0.1"/></geometry></visual>)" +
                               collision + R"(</link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.5"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>)");
}

}  // namespace

TEST_CASE("the base lift stands a robot on its lowest collision point at the configuration given",
          "[robot][geometry]") {
  const robot::Model model = standingRobot(true);
  const robot::Pose X_WR = robot::Pose::fromRpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3));
  bool found = false;
  // at q = 0 the sphere's lowest point is 0.5 - 1 - 0.1 = -0.6 below the root: the root goes to z = 0.6 + 0.25
  robot::Pose X = robot::liftOntoGround(model, X_WR, Eigen::VectorXd::Zero(1), 0.25, {}, &found);
  CHECK(found);
  CHECK(X.p.x() == 1.0);
  CHECK(X.p.y() == 2.0);
  CHECK(X.p.z() == Approx(0.85).margin(1e-12));
  // swung up by pi the sphere, the only collision shape, is 0.5 + 1 - 0.1 = 1.4 above the root (the box, a
  // visual of a robot with collision geometry, does not count)
  X = robot::liftOntoGround(model, X_WR, Eigen::VectorXd::Constant(1, M_PI), 0.0);
  CHECK(X.p.z() == Approx(-1.4).margin(1e-12));
}

TEST_CASE("the base lift stands a robot without collision geometry on its visuals", "[robot][geometry]") {
  const robot::Model model = standingRobot(false);
  bool found = false;
  const robot::Pose X = robot::liftOntoGround(model, robot::Pose(), Eigen::VectorXd::Zero(1), 0.0, {}, &found);
  CHECK(found);
  CHECK(X.p.z() == Approx(0.0).margin(1e-12));  // the box's bottom is the lowest visual point, at the root
  const robot::Model bare = robot::loadUrdfString(R"(<robot name="bare"><link name="only"/></robot>)");
  const robot::Pose X_bare = robot::liftOntoGround(bare, robot::Pose(), Eigen::VectorXd::Zero(0), 0.5, {}, &found);
  CHECK_FALSE(found);
  CHECK(X_bare.p.z() == 0.0);
}
