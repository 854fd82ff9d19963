// The lowest point of shapes and robots: exact for primitives in any orientation, against sampled surfaces.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "robot/kinematics/lowest_point.h"
#include "robot/builtin/toy_arm.h"
#include "robot/kinematics/kinematics.h"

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
