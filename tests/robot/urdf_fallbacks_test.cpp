// What urdfdom, PyBullet, Pinocchio and RViz load and the strict rules refuse: each pattern of the public robots
// that other tools accept loads with one warning at the offending element's own line, and --strict refuses it with
// its own message.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

namespace fs = std::filesystem;

namespace {

struct Loaded {
  robot::Model model;
  std::vector<std::string> warnings;  // formatted, "robot.urdf:LINE: warning: ..."
};

Loaded lenient(const std::string& xml, robot::UrdfLoadOptions o = {}) {
  std::vector<robot::UrdfWarning> w;
  robot::Model m = robot::loadUrdfString(xml, "robot.urdf", o, &w);
  std::vector<std::string> text;
  for (const robot::UrdfWarning& x : w) text.push_back(robot::formatWarning("robot.urdf", x));
  return {std::move(m), std::move(text)};
}

std::string strictError(const std::string& xml, robot::UrdfLoadOptions o = {}) {
  o.strict = true;
  try {
    robot::loadUrdfString(xml, "robot.urdf", o);
  } catch (const robot::ModelError& e) {
    return e.what();
  }
  return "loaded";
}

const char* kJoint =
    "  <link name=\"a\"/><link name=\"b\"/>\n"
    "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/>\n";

}  // namespace

TEST_CASE("urdf loader takes the first of several materials of a visual, as urdfdom does", "[robot][urdf]") {
  const std::string xml =
      "<robot name=\"r\">\n"
      "  <material name=\"red\"><color rgba=\"1 0 0 1\"/></material>\n"
      "  <link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry>\n"
      "    <material name=\"red\"/>\n"
      "    <material name=\"blue\"><color rgba=\"0 0 1 1\"/></material>\n"
      "  </visual></link>\n"
      "</robot>\n";
  const Loaded l = lenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0] ==
        "robot.urdf:5: warning: link 'a' visual 0 has more than one <material>; the first (line 4) is used, as "
        "urdfdom and PyBullet do");
  REQUIRE(l.model.links()[0].visuals[0].rgba.has_value());
  CHECK(*l.model.links()[0].visuals[0].rgba == Eigen::Vector4d(1, 0, 0, 1));
  CHECK(strictError(xml) == "robot.urdf:5: link 'a' visual 0 has more than one <material>");
}

TEST_CASE("urdf loader leaves zero-size shapes out of drawing and collision and keeps the link", "[robot][urdf]") {
  const std::string xml =
      "<robot name=\"r\">\n"
      "  <link name=\"a\">\n"
      "    <visual><geometry><box size=\"0 0 0\"/></geometry></visual>\n"
      "    <visual><geometry><box size=\"1 1 1\"/></geometry></visual>\n"
      "    <collision><geometry><sphere radius=\"0\"/></geometry></collision>\n"
      "  </link>\n"
      "</robot>\n";
  const Loaded l = lenient(xml);
  REQUIRE(l.warnings.size() == 2);
  CHECK(l.warnings[0] ==
        "robot.urdf:3: warning: link 'a' visual 0: a box of size '0 0 0' has no extent; left out of drawing and "
        "collision, as RViz and PyBullet draw and collide with nothing there");
  CHECK(l.warnings[1] ==
        "robot.urdf:5: warning: link 'a' collision 0: a sphere of radius 0 has no extent; left out of drawing and "
        "collision, as RViz and PyBullet draw and collide with nothing there");
  CHECK(l.model.links()[0].visuals.size() == 1);
  CHECK(l.model.links()[0].visuals[0].geometry.box_size == Eigen::Vector3d(1, 1, 1));
  CHECK(l.model.links()[0].collisions.empty());
  CHECK(strictError(xml) == "robot.urdf:3: link 'a' visual 0: a box of size '0 0 0' has no extent");
}

TEST_CASE("urdf loader reads a negative effort or velocity as no limit, at the limit's own line", "[robot][urdf]") {
  const std::string xml = std::string("<robot name=\"r\">\n") + kJoint +
                          "    <limit lower=\"-1\" upper=\"1\"\n"
                          "           effort=\"-1\" velocity=\"-2\"/>\n"
                          "  </joint>\n"
                          "</robot>\n";
  const Loaded l = lenient(xml);
  REQUIRE(l.warnings.size() == 2);
  CHECK(l.warnings[0] ==
        "robot.urdf:4: warning: joint 'j': effort -1 is negative (SDF's \"no limit\"); read as unlimited, as "
        "PyBullet reads it");
  CHECK(l.warnings[1] ==
        "robot.urdf:4: warning: joint 'j': velocity -2 is negative (SDF's \"no limit\"); read as unlimited, as "
        "PyBullet reads it");
  const robot::Joint& j = l.model.joints()[0];
  CHECK(j.effort == 0.0);  // 0: unlimited
  CHECK(j.velocity == 0.0);
  CHECK(j.lower == -1.0);
  CHECK(strictError(xml) == "robot.urdf:4: joint 'j': effort -1 is negative (SDF's \"no limit\")");
}

TEST_CASE("urdf loader ignores an origin written inside geometry, which is not a second shape", "[robot][urdf]") {
  const std::string xml =
      "<robot name=\"r\">\n"
      "  <link name=\"a\"><visual><origin xyz=\"0 0 2\"/>\n"
      "    <geometry>\n"
      "      <origin xyz=\"0 0 1\"/>\n"
      "      <box size=\"1 1 1\"/>\n"
      "    </geometry>\n"
      "  </visual></link>\n"
      "</robot>\n";
  const Loaded l = lenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0] ==
        "robot.urdf:4: warning: link 'a' visual 0: an <origin> inside <geometry>; ignored, as PyBullet ignores it "
        "(the shape sits at the <origin> beside its <geometry>)");
  CHECK(l.model.links()[0].visuals[0].X_LG.p == Eigen::Vector3d(0, 0, 2));
  CHECK(strictError(xml) == "robot.urdf:4: link 'a' visual 0: an <origin> inside <geometry>");
}

TEST_CASE("urdf loader ignores a mimic on a fixed joint, as urdfdom and Pinocchio do", "[robot][urdf]") {
  const std::string xml = std::string("<robot name=\"r\">\n") + kJoint +
                          "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
                          "  <link name=\"c\"/>\n"
                          "  <joint name=\"f\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/>\n"
                          "    <mimic joint=\"j\" multiplier=\"2\"/></joint>\n"
                          "</robot>\n";
  const Loaded l = lenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0] ==
        "robot.urdf:7: warning: joint 'f': a fixed joint carries a <mimic>; ignored, as urdfdom and Pinocchio "
        "ignore it");
  CHECK(l.model.dof() == 1);
  CHECK(l.model.mimicJoints().empty());
  CHECK(strictError(xml) == "robot.urdf:7: joint 'f': a fixed joint carries a <mimic>");
}

TEST_CASE("urdf loader resolves package:/// with three slashes as package://, with a warning", "[robot][urdf]") {
  char tmpl[] = "/tmp/urdf_fallbacks_test.XXXXXX";
  REQUIRE(::mkdtemp(tmpl) != nullptr);
  const fs::path root = tmpl;
  fs::create_directories(root / "shelf" / "robot_data" / "meshes");
  std::ofstream(root / "shelf" / "robot_data" / "package.xml") << "<package><name>robot_data</name></package>\n";
  std::ofstream(root / "shelf" / "robot_data" / "meshes" / "part.stl") << "solid p\nendsolid p\n";
  fs::create_directories(root / "urdf");
  const std::string xml =
      "<robot name=\"r\">\n"
      "  <link name=\"a\"><visual>\n"
      "    <geometry><mesh filename=\"package:///robot_data/meshes/part.stl\"/></geometry>\n"
      "  </visual></link>\n"
      "</robot>\n";
  robot::UrdfLoadOptions o;
  o.folder = (root / "urdf").string();
  o.packages.package_paths = {(root / "shelf").string()};
  const Loaded l = lenient(xml, o);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0] ==
        "robot.urdf:2: warning: link 'a' visual 0: mesh 'package:///robot_data/meshes/part.stl': three slashes "
        "after package: name no package; read as 'package://robot_data/meshes/part.stl'");
  CHECK(l.model.links()[0].visuals[0].geometry.mesh_path ==
        (root / "shelf" / "robot_data" / "meshes" / "part.stl").string());
  CHECK(strictError(xml, o) ==
        "robot.urdf:2: link 'a' visual 0: mesh 'package:///robot_data/meshes/part.stl': three slashes after "
        "package: name no package");
  fs::remove_all(root);
}

TEST_CASE("urdf loader refuses an unexpanded xacro file in one line that says how to expand it", "[robot][urdf]") {
  const std::string macro =
      "<?xml version=\"1.0\"?>\n"
      "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
      "  <link name=\"a\"/>\n"
      "  <xacro:include filename=\"$(find cam)/urdf/cam.xacro\"/>\n"
      "  <joint name=\"j\" type=\"fixed\"><parent link=\"camera_left\"/><child link=\"a\"/></joint>\n"
      "</robot>\n";
  const std::string expected =
      "robot.urdf:4: this is an unexpanded xacro file (an <xacro:include> element): expand it first, with `xacro "
      "robot.urdf > robot_expanded.urdf` in a ROS install";
  CHECK_THROWS_WITH(lenient(macro), expected);
  CHECK(strictError(macro) == expected);
  // a substitution left in a file that declares the namespace says so too; the namespace alone, as xacro's output
  // keeps it, does not
  CHECK_THROWS_WITH(lenient("<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n<link name=\"a\">"
                            "<visual><geometry><box size=\"${w} 1 1\"/></geometry></visual></link></robot>"),
                    "robot.urdf:2: this is an unexpanded xacro file (the substitution '${w} 1 1'): expand it first, "
                    "with `xacro robot.urdf > robot_expanded.urdf` in a ROS install");
  CHECK(lenient("<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><link name=\"a\"/></robot>")
            .warnings.empty());
  robot::UrdfLoadOptions o;
  CHECK_THROWS_WITH(robot::loadUrdfString(macro, "arm.urdf.xacro", o),
                    Catch::Contains("with `xacro arm.urdf.xacro > arm.urdf` in a ROS install"));
}

TEST_CASE("urdf loader keeps a capsule of length 0, a sphere, and writes it back as one", "[robot][urdf]") {
  const std::string xml =
      "<robot name=\"r\"><link name=\"a\"><collision><geometry><capsule radius=\"0.05\" length=\"0\"/></geometry>"
      "</collision></link></robot>\n";
  const Loaded l = lenient(xml);
  REQUIRE(l.model.links()[0].collisions.size() == 1);
  CHECK(l.model.links()[0].collisions[0].geometry.type == robot::GeometryType::Capsule);
  const robot::Model again = robot::loadUrdfString(robot::writeUrdf(l.model), "written.urdf");
  REQUIRE(again.links()[0].collisions.size() == 1);
  CHECK(again.links()[0].collisions[0].geometry.radius == 0.05);
}

TEST_CASE("urdf loader reads a world link holding only a zero-size shape as empty, so a floating joint from it is the "
          "free base, the same after writing",
          "[robot][urdf]") {
  const std::string xml =
      "<robot name=\"r\"><link name=\"world\"><visual><geometry><origin xyz=\"0 0 1\"/><box size=\"0 0 0\"/>"
      "</geometry></visual></link>"
      "<link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" "
      "iyz=\"0\"/></inertial></link>"
      "<joint name=\"free\" type=\"floating\"><parent link=\"world\"/><child link=\"base\"/></joint></robot>\n";
  const Loaded l = lenient(xml);
  CHECK(l.model.links().size() == 1);
  CHECK(l.model.dof() == 0);
  const robot::Model again = robot::loadUrdfString(robot::writeUrdf(l.model), "written.urdf");
  CHECK(again.links().size() == l.model.links().size());
  CHECK(again.dof() == l.model.dof());
}
