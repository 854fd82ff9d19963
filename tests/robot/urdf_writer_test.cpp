// The generated URDF: committed bytes, and a lossless round trip through the loader.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "robot/kinematics.h"
#include "robot/toy_arm.h"
#include "robot/urdf_loader.h"
#include "robot/urdf_writer.h"

TEST_CASE("committed assets/toy_arm.urdf is byte-identical to a fresh generation", "[robot][urdf_writer]") {
  std::ifstream in(ROBOSANDBOX_ASSETS_DIR "/toy_arm.urdf", std::ios::binary);
  REQUIRE(in.good());
  std::stringstream committed;
  committed << in.rdbuf();
  // regenerate with: robosandbox urdf toy_arm -o assets/toy_arm.urdf
  REQUIRE(committed.str() == robot::writeUrdf(robot::toyArmModel()));
}

TEST_CASE("toy arm read back from its URDF has the same links, joints, masses and poses", "[robot][urdf_writer]") {
  const robot::Model built = robot::toyArmModel();
  const robot::Model loaded = robot::loadUrdfString(robot::writeUrdf(built), "toy_arm.urdf");
  REQUIRE(loaded.links().size() == built.links().size());
  REQUIRE(loaded.joints().size() == built.joints().size());
  REQUIRE(loaded.dof() == 3);
  for (size_t i = 0; i < built.links().size(); ++i) {
    const robot::Link& a = built.links()[i];
    const robot::Link& b = loaded.links()[i];
    REQUIRE(a.name == b.name);
    REQUIRE(a.inertial.has_value() == b.inertial.has_value());
    if (a.inertial) {
      REQUIRE(a.inertial->mass == b.inertial->mass);
      REQUIRE((a.inertial->I_I - b.inertial->I_I).cwiseAbs().maxCoeff() <= 1e-15);
    }
    REQUIRE(a.collisions.size() == b.collisions.size());  // capsules come back as one capsule
    for (size_t k = 0; k < a.collisions.size(); ++k)
      REQUIRE(a.collisions[k].geometry.type == b.collisions[k].geometry.type);
  }
  const Eigen::Vector3d q(1.1, -0.4, 0.3);
  const auto Xa = robot::computeLinkPoses(built, q), Xb = robot::computeLinkPoses(loaded, q);
  for (size_t i = 0; i < Xa.size(); ++i) {
    REQUIRE(robot::translationDistance(Xa[i], Xb[i]) <= 1e-14);
    REQUIRE(robot::rotationDistance(Xa[i], Xb[i]) <= 1e-14);
  }
}

TEST_CASE("numbers are written in their shortest round-trip form", "[robot][urdf_writer]") {
  REQUIRE(robot::formatShortest(1.7) == "1.7");
  REQUIRE(robot::formatShortest(-0.0) == "0");
  REQUIRE(std::stod(robot::formatShortest(M_PI / 2)) == M_PI / 2);
}
