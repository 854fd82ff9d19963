// Mimic joints in Bullet: set exactly with their leader, and held at multiplier x leader + offset while it moves.
#include <catch2/catch.hpp>
#include <cmath>

#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

namespace {

// a slide with two fingers: `right` follows `left` at -1, offset 0.01 (each finger 0.1 kg)
const char* kGripper = R"(<robot name="gripper">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="carriage"><inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="left_finger"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="right_finger"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="turn" type="revolute"><parent link="base"/><child link="carriage"/><origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="50" velocity="3"/></joint>
  <joint name="left" type="prismatic"><parent link="carriage"/><child link="left_finger"/><origin xyz="0.2 0.05 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/></joint>
  <joint name="right" type="prismatic"><parent link="carriage"/><child link="right_finger"/><origin xyz="0.2 -0.05 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.04" upper="0.01" effort="20" velocity="0.2"/>
    <mimic joint="left" multiplier="-1" offset="0.01"/></joint>
</robot>)";

double followError(const robot::Model& m, sim::World& w, const Eigen::VectorXd& q) {
  const std::vector<robot::Pose> X_fk = robot::computeLinkPoses(m, q);
  const std::vector<robot::Pose>& X_sim = w.readLinkPoses();
  const int right = m.findLink("right_finger");
  return robot::translationDistance(X_sim[right], X_fk[right]);
}

}  // namespace

TEST_CASE("a mimic joint is set exactly with its leader and follows it to 1e-6 when driven", "[sim][mimic]") {
  const robot::Model m = robot::loadUrdfString(kGripper, "gripper.urdf");
  REQUIRE(m.dof() == 2);
  sim::World set(m);
  const Eigen::Vector2d q(0.8, 0.03);
  set.setConfiguration(q);
  CHECK(followError(m, set, q) <= 1e-9);

  sim::World driven(m);
  const sim::DriveResult r = driven.driveTo(q, 3.0, 1e-9);
  INFO("max error " << r.max_error);
  CHECK(r.settled);
  CHECK(followError(m, driven, driven.jointPositions()) <= 1e-6);
  CHECK(followError(m, driven, q) <= 1e-6);
  // and along the way, one step behind at most
  sim::World moving(m);
  moving.setMotorTargets(q);
  double worst = 0;
  for (int i = 0; i < 240; ++i) {
    REQUIRE(moving.step() == sim::StepStatus::Ok);
    worst = std::max(worst, followError(m, moving, moving.jointPositions()));
  }
  INFO("worst " << worst);
  CHECK(worst <= 1.01 * 0.2 / 240);  // the leader's speed limit times one step
}
