// Planar joints: three values in q (x and y in the plane normal to the axis, then the turn about it), read as a
// prismatic, a prismatic and a continuous joint with massless frames between them, and written back as one.
#include <catch2/catch.hpp>
#include <algorithm>
#include <random>
#include <stdexcept>

#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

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

namespace {

// two planar joints, one tilted and turned with dynamics and limits, and joints after them, one mimicking a part;
// `rpy` the tilted one's origin
std::string twoPlanar(const std::string& rpy = "0 0.7 0") {
  return R"(<robot name="rovers"><link name="floor"/>
  <link name="base"><inertial><mass value="10"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><visual><geometry><box size="0.1 0.2 0.3"/></geometry></visual></link>
  <link name="sled"/>
  <link name="pad"/>
  <joint name="drive" type="planar"><parent link="floor"/><child link="base"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="lift" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0.2 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="slide" type="planar"><parent link="arm"/><child link="sled"/><origin xyz="0.1 -0.2 0.3" rpy=")" +
         rpy + R"("/>
    <axis xyz="0.3 -0.4 1.2"/><limit effort="7" velocity="2.5"/><dynamics damping="0.75"/></joint>
  <joint name="pad_turn" type="continuous"><parent link="sled"/><child link="pad"/><axis xyz="1 0 0"/>
    <mimic joint="slide_yaw" multiplier="2" offset="0.1"/></joint>
</robot>)";
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

bool samePlanar(const std::optional<robot::PlanarOf>& a, const std::optional<robot::PlanarOf>& b) {
  return a.has_value() == b.has_value() && (!a || (a->joint == b->joint && a->part == b->part));
}

// the same links, joints (with their planar parts), q order and forward kinematics at random q: numbers within
// 1e-15 (positions relative to their size: an origin's rpy read back can differ in its last bit)
void requireSameModel(const robot::Model& a, const robot::Model& b) {
  REQUIRE(a.name() == b.name());
  REQUIRE(a.links().size() == b.links().size());
  for (size_t i = 0; i < a.links().size(); ++i) {
    const robot::Link& la = a.links()[i];
    const robot::Link& lb = b.links()[i];
    CAPTURE(la.name);
    REQUIRE(la.name == lb.name);
    REQUIRE(la.inertial.has_value() == lb.inertial.has_value());
    if (la.inertial) REQUIRE(la.inertial->mass == lb.inertial->mass);
    REQUIRE(la.visuals.size() == lb.visuals.size());
    REQUIRE(la.collisions.size() == lb.collisions.size());
    REQUIRE(la.parent_joint == lb.parent_joint);
    REQUIRE(la.child_joints == lb.child_joints);
  }
  REQUIRE(a.joints().size() == b.joints().size());
  for (size_t i = 0; i < a.joints().size(); ++i) {
    const robot::Joint& ja = a.joints()[i];
    const robot::Joint& jb = b.joints()[i];
    CAPTURE(ja.name);
    REQUIRE(ja.name == jb.name);
    REQUIRE(ja.type == jb.type);
    REQUIRE(ja.parent_link == jb.parent_link);
    REQUIRE(ja.child_link == jb.child_link);
    REQUIRE(robot::translationDistance(ja.X_PJ, jb.X_PJ) <= 1e-15);
    REQUIRE(robot::rotationDistance(ja.X_PJ, jb.X_PJ) <= 1e-15);
    REQUIRE((ja.axis - jb.axis).norm() <= 1e-15);
    REQUIRE(ja.lower == jb.lower);
    REQUIRE(ja.upper == jb.upper);
    REQUIRE(ja.effort == jb.effort);
    REQUIRE(ja.velocity == jb.velocity);
    REQUIRE(ja.damping == jb.damping);
    REQUIRE(ja.q_index == jb.q_index);
    REQUIRE(ja.leader == jb.leader);
    REQUIRE(ja.q_scale == jb.q_scale);
    REQUIRE(ja.q_offset == jb.q_offset);
    REQUIRE(samePlanar(ja.planar, jb.planar));
  }
  REQUIRE(a.movableJoints() == b.movableJoints());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(a.dof());
    for (int k = 0; k < a.dof(); ++k) {  // within the limits and +-3
      const robot::Joint& j = a.joints()[a.movableJoints()[k]];
      const double lo = j.limited() ? std::max(j.lower, -3.0) : -3.0, hi = j.limited() ? std::min(j.upper, 3.0) : 3.0;
      q[k] = lo + (hi - lo) * unit(random);
    }
    const auto Xa = robot::computeLinkPoses(a, q), Xb = robot::computeLinkPoses(b, q);
    for (size_t i = 0; i < Xa.size(); ++i) {
      CAPTURE(trial, a.links()[i].name);
      REQUIRE(robot::translationDistance(Xa[i], Xb[i]) <= 1e-15 * std::max(1.0, Xa[i].p.norm()));
      REQUIRE(robot::rotationDistance(Xa[i], Xb[i]) <= 1e-15);
    }
  }
}

}  // namespace

TEST_CASE("urdf writer writes a planar joint back as one planar joint", "[robot][urdf]") {
  const robot::Model m = robot::loadUrdfString(twoPlanar(), "rovers.urdf");
  REQUIRE(m.dof() == 7);
  const robot::Joint& yaw = m.joints()[m.findJoint("slide_yaw")];
  REQUIRE(yaw.planar.has_value());
  CHECK(yaw.planar->joint == "slide");
  CHECK(yaw.planar->part == robot::PlanarPart::Yaw);
  CHECK_FALSE(m.joints()[m.findJoint("lift")].planar.has_value());
  const std::string urdf = robot::writeUrdf(m);
  INFO(urdf);
  CHECK(count(urdf, "type=\"planar\"") == 2);
  CHECK(count(urdf, "<joint ") == 4);
  CHECK(count(urdf, "<link ") == 5);
  CHECK(count(urdf, "_x_frame") == 0);
  CHECK(count(urdf, "_y_frame") == 0);
  CHECK(count(urdf, "drive_") == 0);
  CHECK(urdf.find("<joint name=\"drive\" type=\"planar\">\n    <parent link=\"floor\"/>\n    <child link=\"base\"/>\n"
                  "    <origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 0 1\"/>\n  </joint>\n") !=
        std::string::npos);
  // the tilted one keeps its limits' effort and velocity and its damping; its axis comes back as a unit vector
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.4, 1.2).normalized();
  CHECK((yaw.axis - n).norm() <= 1e-15);
  CHECK(urdf.find("<joint name=\"slide\" type=\"planar\">\n    <parent link=\"arm\"/>\n    <child link=\"sled\"/>\n") !=
        std::string::npos);
  CHECK(urdf.find("    <limit effort=\"7\" velocity=\"2.5\"/>\n    <dynamics damping=\"0.75\"/>\n  </joint>\n") !=
        std::string::npos);
  CHECK(urdf.find("<mimic joint=\"slide_yaw\" multiplier=\"2\" offset=\"0.1\"/>") != std::string::npos);
}

TEST_CASE("a planar joint read back from the URDF writer gives the same model, and its URDF the same bytes",
          "[robot][urdf]") {
  for (const std::string& xml : {twoPlanar(), base("0 0 1"), base("1 0 0"), base("0.6 0.8 0")}) {
    const robot::Model loaded = robot::loadUrdfString(xml, "rovers.urdf");
    const std::string written = robot::writeUrdf(loaded);
    const robot::Model again = robot::loadUrdfString(written, "rovers.urdf");
    requireSameModel(loaded, again);
    CHECK(robot::writeUrdf(again) == written);
  }
  // an origin turned about several axes: the same model (its rpy, as any joint's, may come back in the last bit)
  const robot::Model turned = robot::loadUrdfString(twoPlanar("0.4 -0.5 0.6"), "rovers.urdf");
  requireSameModel(turned, robot::loadUrdfString(robot::writeUrdf(turned), "rovers.urdf"));
}

TEST_CASE("model creation refuses joints marked as a planar joint's parts that do not make one", "[robot][urdf]") {
  const robot::Model m = robot::loadUrdfString(base("0 0 1"), "rover.urdf");
  const auto definition = [&] {
    robot::ModelDef def;
    def.name = m.name();
    for (const robot::Link& l : m.links()) def.links.push_back(l);
    for (const robot::Joint& j : m.joints()) def.joints.push_back(j);
    return def;
  };
  const auto find = [](auto& items, const std::string& name) -> auto& {
    for (auto& item : items)
      if (item.name == name) return item;
    throw std::logic_error("no " + name);
  };
  REQUIRE_NOTHROW(robot::Model::create(definition()));  // unchanged, it is one
  {
    robot::ModelDef def = definition();
    find(def.links, "drive_y_frame").visuals.push_back(
        robot::Shape{"", robot::Pose::identity(), robot::Geometry::sphere(0.1), std::nullopt, "", "", ""});
    CHECK_THROWS_WITH(robot::Model::create(def),
                      "joint 'drive_x': part x of planar joint 'drive', but link 'drive_y_frame' between its parts "
                      "has mass, shapes or other joints");
  }
  {
    robot::ModelDef def = definition();
    find(def.links, "drive_x_frame").inertial = robot::Inertial{1.0, robot::Pose::identity(),
                                                                Eigen::Matrix3d::Identity()};
    CHECK_THROWS_WITH(robot::Model::create(def), Contains("link 'drive_x_frame' between its parts has mass"));
  }
  {
    robot::ModelDef def = definition();
    std::swap(def.joints[1], def.joints[2]);  // yaw before y
    CHECK_THROWS_WITH(robot::Model::create(def),
                      "joint 'drive_x': part x of planar joint 'drive', but its part y does not follow it");
  }
  {
    robot::ModelDef def = definition();
    find(def.joints, "drive_x").planar.reset();
    CHECK_THROWS_WITH(robot::Model::create(def),
                      "joint 'drive_y': part y of planar joint 'drive', but not after its part x");
  }
  {
    robot::ModelDef def = definition();
    find(def.joints, "drive_yaw").planar.reset();
    CHECK_THROWS_WITH(robot::Model::create(def),
                      "joint 'drive_x': part x of planar joint 'drive', but its part yaw does not follow it");
  }
  {
    robot::ModelDef def = definition();
    find(def.joints, "lift").name = "drive";
    CHECK_THROWS_WITH(robot::Model::create(def), Contains("but the robot has a joint of that name"));
  }
  {
    robot::ModelDef def = definition();
    find(def.joints, "drive_y").X_PJ = robot::Pose::translation({0, 0, 0.1});
    CHECK_THROWS_WITH(robot::Model::create(def), Contains("its parts y and yaw are not at the identity origin"));
  }
  {
    robot::ModelDef def = definition();
    find(def.joints, "drive_y").axis = Eigen::Vector3d::UnitZ();
    CHECK_THROWS_WITH(robot::Model::create(def), Contains("its axes are not x, normal x x"));
  }
  {
    robot::ModelDef def = definition();
    find(def.joints, "drive_x").upper = 2.0;
    CHECK_THROWS_WITH(robot::Model::create(def), Contains("its part x's limits are not +-"));
  }
  {
    robot::ModelDef def = definition();
    find(def.joints, "drive_yaw").damping = 0.5;
    CHECK_THROWS_WITH(robot::Model::create(def), Contains("its parts differ in effort, velocity, damping or mimic"));
  }
  {
    robot::ModelDef def = definition();
    find(def.joints, "drive_y").type = robot::JointType::Revolute;
    CHECK_THROWS_WITH(robot::Model::create(def), Contains("its parts are not prismatic, prismatic and continuous"));
  }
  {
    // a joint hung on a frame between the parts
    robot::ModelDef def = definition();
    def.links.push_back(robot::LinkDef{"tool", std::nullopt, {}, {}});
    robot::JointDef tool;
    tool.name = "tool";
    tool.parent = "drive_x_frame";
    tool.child = "tool";
    def.joints.push_back(tool);
    CHECK_THROWS_WITH(robot::Model::create(def), Contains("link 'drive_x_frame' between its parts"));
  }
}
