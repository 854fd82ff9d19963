// Planar joints: three values in q (x and y in the plane normal to the axis, then the turn about it), read as a
// prismatic, a prismatic and a continuous joint with massless frames between them.
#include <catch2/catch.hpp>

#include "robot/kinematics.h"
#include "robot/urdf_loader.h"

using Catch::Matchers::Contains;

namespace {

// a mobile base on a planar joint above the floor, with an arm on a revolute joint
std::string base(const char* axis) {
  return std::string(R"(<robot name="rover"><link name="floor"/>
  <link name="base"><inertial><mass value="10"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"/>
  <joint name="drive" type="planar"><parent link="floor"/><child link="base"/><origin xyz="0 0 0.1"/>
    <axis xyz=")") + axis + R"("/></joint>
  <joint name="lift" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0.2 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>)";
}

}  // namespace

TEST_CASE("a planar joint has three values in q: x, y and the turn about its axis", "[robot][urdf]") {
  const robot::Model m = robot::loadUrdfString(base("0 0 1"), "rover.urdf");
  REQUIRE(m.dof() == 4);
  CHECK(m.joints()[m.movableJoints()[0]].name == "drive_x");
  CHECK(m.joints()[m.movableJoints()[1]].name == "drive_y");
  CHECK(m.joints()[m.movableJoints()[2]].name == "drive_yaw");
  CHECK(m.joints()[m.movableJoints()[2]].type == robot::JointType::Continuous);
  CHECK(m.findLink("drive_x_frame") >= 0);
  const Eigen::Vector4d q(1.0, 2.0, 0.5, 0.0);
  const auto X = robot::computeLinkPoses(m, q);
  const robot::Pose& X_WB = X[m.findLink("base")];
  CHECK((X_WB.p - Eigen::Vector3d(1, 2, 0.1)).norm() <= 1e-15);
  CHECK((X_WB.R - Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()).norm() <= 1e-15);
  // the arm's joint turns with the base
  const Eigen::Vector3d arm = X[m.findLink("arm")].p;
  CHECK((arm - Eigen::Vector3d(1 + 0.2 * std::cos(0.5), 2 + 0.2 * std::sin(0.5), 0.4)).norm() <= 1e-15);
}

TEST_CASE("a planar joint's plane is normal to its axis, whichever axis it is", "[robot][urdf]") {
  const robot::Model m = robot::loadUrdfString(base("1 0 0"), "rover.urdf");
  const Eigen::Vector4d q(0.3, -0.4, 0.2, 0.0);
  const robot::Pose X_WB = robot::computeLinkPoses(m, q)[m.findLink("base")];
  // the plane's axes: y (x made normal to the axis is zero, so y), then x cross y = z; no motion along x
  CHECK((X_WB.p - Eigen::Vector3d(0, 0.3, 0.1 - 0.4)).norm() <= 1e-15);
  CHECK((X_WB.R - Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix()).norm() <= 1e-15);
}

TEST_CASE("a planar joint whose expanded names are taken is refused at its line", "[robot][urdf]") {
  std::string xml = base("0 0 1");
  xml.insert(xml.find("</robot>"), "<link name=\"drive_x_frame\"/><joint name=\"tool\" type=\"fixed\">"
                                   "<parent link=\"arm\"/><child link=\"drive_x_frame\"/></joint>\n");
  CHECK_THROWS_WITH(robot::loadUrdfString(xml, "rover.urdf"),
                    Contains("rover.urdf:4: joint 'drive': planar, but link 'drive_x_frame' exists already"));
}
