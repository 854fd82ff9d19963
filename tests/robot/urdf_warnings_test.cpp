// The URDF loader's lenient reading: problems the robot can be built despite are warnings with a stated fallback,
// and strict loading turns each into an error at its line.
#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "robot/urdf/urdf_loader.h"

using Catch::Matchers::Contains;

namespace {

std::string urdf(std::initializer_list<const char*> lines, const char* robot = "<robot name=\"r\">") {
  std::string s = std::string(robot) + "\n";
  for (const char* l : lines) s += std::string(l) + "\n";
  return s + "</robot>\n";
}

struct Loaded {
  robot::Model model;
  std::vector<robot::UrdfWarning> warnings;
};

Loaded loadLenient(const std::string& xml, const std::string& source = "robot.urdf") {
  std::vector<robot::UrdfWarning> w;
  robot::Model m = robot::loadUrdfString(xml, source, {}, &w);
  return {std::move(m), std::move(w)};
}

robot::Model loadStrict(const std::string& xml) {
  robot::UrdfLoadOptions o;
  o.strict = true;
  return robot::loadUrdfString(xml, "robot.urdf", o);
}

const char* kTwoLinks = "<link name=\"a\"/><link name=\"b\"/>";

}  // namespace

TEST_CASE("urdf loader draws a visual with an undefined material in the default colour, with a warning",
          "[robot][urdf]") {
  const std::string xml = urdf({"<link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry>",
                                "<material name=\"nope\"/></visual></link>"});
  const Loaded l = loadLenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].line == 3);
  CHECK(l.warnings[0].message == "link 'a' visual 0: material 'nope' is not defined; drawn in the default colour");
  CHECK_FALSE(l.warnings[0].changes_physics);
  CHECK(robot::formatWarning("robot.urdf", l.warnings[0]) ==
        "robot.urdf:3: warning: link 'a' visual 0: material 'nope' is not defined; drawn in the default colour");
  const robot::Shape& v = l.model.links()[0].visuals.at(0);
  CHECK_FALSE(v.rgba.has_value());
  CHECK(v.material.empty());
  REQUIRE_THROWS_WITH(loadStrict(xml), "robot.urdf:3: link 'a' visual 0: material 'nope' is not defined");
}

TEST_CASE("urdf loader takes missing inertia terms as zero, with a warning per term", "[robot][urdf]") {
  const std::string xml = urdf({"<link name=\"a\"><inertial><mass value=\"2\"/>",
                                "<inertia ixx=\"0.2\" iyy=\"0.2\" izz=\"0.3\" ixz=\"0.01\"/></inertial></link>"});
  const Loaded l = loadLenient(xml);
  REQUIRE(l.warnings.size() == 2);
  CHECK(l.warnings[0].message == "link 'a' inertia has no ixy attribute; taken as 0");
  CHECK(l.warnings[1].message == "link 'a' inertia has no iyz attribute; taken as 0");
  CHECK(l.warnings[0].line == 3);
  const Eigen::Matrix3d& I = l.model.links()[0].inertial->I_I;
  CHECK(I(0, 0) == 0.2);
  CHECK(I(0, 1) == 0.0);
  CHECK(I(0, 2) == 0.01);
  CHECK(I(2, 2) == 0.3);
  CHECK(l.model.links()[0].inertial->mass == 2.0);
  REQUIRE_THROWS_WITH(loadStrict(xml), "robot.urdf:3: link 'a' inertia has no ixy attribute");
}

TEST_CASE("urdf loader names a robot with an empty name after its file, with a warning", "[robot][urdf]") {
  const Loaded l = loadLenient(urdf({"<link name=\"a\"/>"}, "<robot name=\"\">"), "/some/where/my_bot.urdf");
  CHECK(l.model.name() == "my_bot");
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].message == "the robot has an empty name; named 'my_bot' after the file");
  const Loaded unnamed = loadLenient(urdf({"<link name=\"a\"/>"}, "<robot>"), "x/other.urdf");
  CHECK(unnamed.model.name() == "other");
  REQUIRE_THROWS_WITH(loadStrict(urdf({"<link name=\"a\"/>"}, "<robot name=\"\">")),
                      "robot.urdf:1: the robot has an empty name");
}

TEST_CASE("urdf loader reads a revolute joint with lower above upper as unlimited, as PyBullet does",
          "[robot][urdf]") {
  const std::string xml =
      urdf({kTwoLinks, "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>",
            "<axis xyz=\"0 0 1\"/><limit lower=\"1\" upper=\"-1\" effort=\"5\" velocity=\"2\"/></joint>"});
  const Loaded l = loadLenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].line == 4);
  CHECK(l.warnings[0].message ==
        "joint 'j': lower limit 1 is above upper limit -1; read as unlimited (a continuous joint), as PyBullet does");
  const robot::Joint& j = l.model.joints()[0];
  CHECK(j.type == robot::JointType::Continuous);
  CHECK(j.effort == 5.0);
  CHECK(j.velocity == 2.0);
  Eigen::VectorXd q(1);
  q << 3.0;
  CHECK_NOTHROW(l.model.checkConfiguration(q));
  REQUIRE_THROWS_WITH(loadStrict(xml), "robot.urdf:4: joint 'j': lower limit 1 is above upper limit -1");
}

TEST_CASE("urdf loader raises a negative principal moment of inertia for simulation, with a warning that says so",
          "[robot][urdf]") {
  // a tensor as an exporter wrote it for a tiny part: positive diagonal, indefinite with its products
  const std::string xml = urdf({"<link name=\"antenna\"><inertial><mass value=\"0.000001\"/>",
                                "<inertia ixx=\"2.371e-8\" ixy=\"6.119e-8\" ixz=\"1.179e-8\" iyy=\"2.833e-8\" "
                                "iyz=\"7.74e-9\" izz=\"3.849e-8\"/></inertial></link>"});
  const Loaded l = loadLenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].changes_physics);
  CHECK(l.warnings[0].line == 2);
  CHECK_THAT(l.warnings[0].message, Contains("link 'antenna': inertia tensor has a negative principal moment ("));
  CHECK_THAT(l.warnings[0].message,
             Contains("(at least 1e-6 of the largest, and as the triangle inequality needs) for simulation"));
  const Eigen::Matrix3d& I = l.model.links()[0].inertial->I_I;
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  CHECK(moments.minCoeff() >= 1e-6 * moments.maxCoeff() * (1 - 1e-9));
  CHECK_FALSE(robot::triangleInequalityViolation(I).has_value());  // a tensor a rigid body can have
  CHECK((I - I.transpose()).cwiseAbs().maxCoeff() == 0.0);
  CHECK_THROWS_WITH(loadStrict(xml), Contains("robot.urdf:2: link 'antenna': inertia tensor has a negative principal"));
}

TEST_CASE("urdf loader reads PyBullet's capsule and leaves out its plane, each with a warning", "[robot][urdf]") {
  const std::string xml =
      urdf({"<link name=\"a\">", "<collision><geometry><capsule radius=\"0.1\" length=\"0.5\"/></geometry></collision>",
            "<collision><geometry><plane normal=\"0 0 1\"/></geometry></collision>",
            "<visual><geometry><box size=\"1 1 1\"/></geometry></visual>", "</link>"});
  const Loaded l = loadLenient(xml);
  const robot::Link& a = l.model.links()[0];
  REQUIRE(a.collisions.size() == 1);
  CHECK(a.collisions[0].geometry.type == robot::GeometryType::Capsule);
  CHECK(a.collisions[0].geometry.radius == 0.1);
  CHECK(a.collisions[0].geometry.length == 0.5);
  REQUIRE(a.visuals.size() == 1);
  REQUIRE(l.warnings.size() == 2);
  CHECK(l.warnings[0].message == "link 'a' collision 0: PyBullet's <capsule> is not URDF; read as a capsule along z");
  CHECK_THAT(l.warnings[1].message, Contains("link 'a' collision 1: PyBullet's <plane> is not URDF; left out"));
  CHECK(l.warnings[1].line == 4);
  REQUIRE_THROWS_WITH(loadStrict(xml), "robot.urdf:3: link 'a' collision 0: PyBullet's <capsule> is not URDF");
}

TEST_CASE("urdf loader reads a material written inside geometry as the visual's material", "[robot][urdf]") {
  const std::string xml = urdf({"<material name=\"red\"><color rgba=\"1 0 0 1\"/></material>",
                                "<link name=\"a\"><visual><geometry><box size=\"1 1 1\"/>",
                                "<material name=\"red\"/></geometry></visual></link>"});
  const Loaded l = loadLenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].line == 4);
  CHECK(l.warnings[0].message == "link 'a' visual 0: a <material> inside <geometry>; read as the visual's material");
  const robot::Shape& v = l.model.links()[0].visuals.at(0);
  CHECK(v.geometry.type == robot::GeometryType::Box);
  REQUIRE(v.rgba.has_value());
  CHECK(*v.rgba == Eigen::Vector4d(1, 0, 0, 1));
  REQUIRE_THROWS_WITH(loadStrict(xml), "robot.urdf:4: link 'a' visual 0: a <material> inside <geometry>");
}

TEST_CASE("urdf loader keeps real errors errors however lenient it is", "[robot][urdf]") {
  CHECK_THROWS_WITH(loadLenient(urdf({"<link name=\"a\"/>",
                                      "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"z\"/></joint>"})),
                    "robot.urdf:3: joint 'j': child link 'z' does not exist");
  CHECK_THROWS_WITH(loadLenient(urdf({kTwoLinks, "<joint name=\"j\" type=\"screw\"><parent link=\"a\"/>"
                                                 "<child link=\"b\"/></joint>"})),
                    "robot.urdf:3: joint 'j': unknown type 'screw'");
}

TEST_CASE("urdf loader reads a floating joint from an empty world link as a free root, with a warning",
          "[robot][urdf]") {
  const std::string xml =
      urdf({"<link name=\"world\"/>", "<link name=\"base\"><visual><geometry><box size=\"1 1 1\"/></geometry>"
                                      "</visual></link>",
            "<link name=\"leg\"/>",
            "<joint name=\"float\" type=\"floating\"><parent link=\"world\"/><child link=\"base\"/></joint>",
            "<joint name=\"hip\" type=\"revolute\"><parent link=\"base\"/><child link=\"leg\"/><axis xyz=\"0 1 0\"/>"
            "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"});
  const Loaded l = loadLenient(xml);
  CHECK(l.model.links().size() == 2);
  CHECK(l.model.links()[l.model.rootLink()].name == "base");
  CHECK(l.model.dof() == 1);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].line == 5);
  CHECK_THAT(l.warnings[0].message, Contains("joint 'float' is floating from the empty link 'world'; both left out"));
  CHECK_THROWS_WITH(loadStrict(xml), "robot.urdf:5: joint 'float' is floating from the empty link 'world'");
  // a floating joint anywhere else stays in the tree, with no warning: seven values of q
  const Loaded inner = loadLenient(urdf({"<link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual>"
                                         "</link>",
                                         "<link name=\"b\"/>",
                                         "<joint name=\"f\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/>"
                                         "</joint>"}));
  CHECK(inner.warnings.empty());
  CHECK(inner.model.links().size() == 2);
  CHECK(inner.model.nq() == 7);
}

TEST_CASE("urdf loader balances an inertia that violates the triangle inequality as MuJoCo does, with a warning",
          "[robot][urdf]") {
  const std::string xml = urdf({"<link name=\"slab\"><inertial><mass value=\"1\"/>",
                                "<inertia ixx=\"1\" iyy=\"1\" izz=\"5\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"});
  const Loaded l = loadLenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].changes_physics);
  CHECK(l.warnings[0].line == 2);
  CHECK(l.warnings[0].message ==
        "link 'slab': inertia tensor violates the triangle inequality (principal moments 1, 1, 5 kg m^2: the largest "
        "exceeds the sum of the others), which no rigid body does; its moments set to their mean, 2.33 kg m^2, as "
        "MuJoCo's balanceinertia does");
  const Eigen::Matrix3d& I = l.model.links()[0].inertial->I_I;
  CHECK_FALSE(robot::triangleInequalityViolation(I).has_value());
  CHECK(I.isApprox(7.0 / 3.0 * Eigen::Matrix3d::Identity(), 1e-15));
  CHECK_THROWS_WITH(loadStrict(xml), Contains("robot.urdf:2: link 'slab': inertia tensor violates the triangle"));
  // a thin rod (1, 1, 0) and a flat plate (1, 1, 2) are at the limit, and allowed
  CHECK_FALSE(robot::triangleInequalityViolation(Eigen::Vector3d(1, 1, 0).asDiagonal()).has_value());
  CHECK_FALSE(robot::triangleInequalityViolation(Eigen::Vector3d(1, 1, 2).asDiagonal()).has_value());
}

TEST_CASE("urdf loader normalises an axis whose components are near the largest double", "[robot][urdf]") {
  const Loaded l = loadLenient(urdf({kTwoLinks, "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>",
                                     "<child link=\"b\"/><axis xyz=\"1e200 1e200 0\"/></joint>"}));
  const Eigen::Vector3d axis = l.model.joints()[0].axis;
  CHECK(axis.isApprox(Eigen::Vector3d(1, 1, 0).normalized(), 1e-15));
}

TEST_CASE("urdf loader balances an inertia just off the triangle inequality for simulation, with a warning",
          "[robot][urdf]") {
  // moments 1, 2, 3.6: the largest 1.2 times the others' sum, as exporters' estimates of small parts are
  const std::string xml = urdf({"<link name=\"finger\"><inertial><mass value=\"0.1\"/>",
                                "<inertia ixx=\"1\" iyy=\"2\" izz=\"3.6\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"});
  const Loaded l = loadLenient(xml);
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].changes_physics);
  CHECK_THAT(l.warnings[0].message, Contains("violates the triangle inequality"));
  CHECK_THAT(l.warnings[0].message, Contains("its moments set to their mean, 2.2 kg m^2, as MuJoCo's balanceinertia"));
  const Eigen::Matrix3d& I = l.model.links()[0].inertial->I_I;
  CHECK_FALSE(robot::triangleInequalityViolation(I).has_value());
  CHECK(I(0, 0) == Approx(2.2));
  CHECK(I(2, 2) == Approx(2.2));
  CHECK_THROWS(loadStrict(xml));
}

TEST_CASE("urdf loader cuts a robot name longer than 256 bytes, with a warning", "[robot][urdf]") {
  const std::string name(100000, 'x');
  const std::string robot = "<robot name=\"" + name + "\">";
  const Loaded l = loadLenient(urdf({"<link name=\"a\"/>"}, robot.c_str()));
  CHECK(l.model.name() == std::string(256, 'x') + "...");
  REQUIRE(l.warnings.size() == 1);
  CHECK(l.warnings[0].message == "the robot's name is 100000 bytes long; cut to its first 256 bytes and '...'");
}
