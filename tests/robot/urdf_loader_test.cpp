// The URDF loader: what it reads exactly, and every malformed input it refuses, with the element and line.
#include <console_bridge/console.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>

#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A URDF with one element per line: line 1 is <robot>, the given lines follow, the last line is </robot>.
std::string urdf(std::initializer_list<const char*> lines) {
  std::string s = "<robot name=\"r\">\n";
  for (const char* l : lines) s += std::string(l) + "\n";
  return s + "</robot>\n";
}

robot::Model load(const std::string& xml) { return robot::loadUrdfString(xml, "robot.urdf"); }

// with every warning an error
robot::Model loadStrict(const std::string& xml) {
  robot::UrdfLoadOptions o;
  o.strict = true;
  return robot::loadUrdfString(xml, "robot.urdf", o);
}

const char* kInertia = "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>";

// a temporary directory, removed with everything in it
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "urdf_loader_test.XXXXXX").string();
    REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
    path = tmpl;
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

void requireNear(const robot::Pose& a, const robot::Pose& b, double tol) {
  CAPTURE(robot::formatPose(a), robot::formatPose(b));
  REQUIRE(robot::translationDistance(a, b) <= tol);
  REQUIRE(robot::rotationDistance(a, b) <= tol);
}

}  // namespace

// ---- what a valid file loads as ----

TEST_CASE("urdf loader reads origins, inertials, shapes, materials, joints and limits exactly", "[robot][urdf]") {
  const std::string xml = urdf({
      "<material name=\"steel\"><color rgba=\"0.25 0.5 0.75 1\"/></material>",  // 2
      "<link name=\"base\">",
      "  <inertial><origin xyz=\"0.1 0.2 0.3\" rpy=\"0.4 -0.5 0.6\"/><mass value=\"2.5\"/>",
      "    <inertia ixx=\"1.5\" ixy=\"0.1\" ixz=\"-0.2\" iyy=\"2.5\" iyz=\"0.3\" izz=\"3.5\"/></inertial>",
      "  <visual name=\"body\"><origin xyz=\"0 0 0.5\" rpy=\"0 0 1.5707963267948966\"/>",
      "    <geometry><box size=\"1 2 3\"/></geometry><material name=\"steel\"/></visual>",
      "  <visual><geometry><mesh filename=\"package://r/m.stl\" scale=\"0.001 0.002 0.003\"/></geometry>",
      "    <material name=\"paint\"><color rgba=\"0.1 0.2 0.3 0.4\"/></material></visual>",
      "  <collision><geometry><box size=\"1 2 3\"/></geometry></collision>",
      "  <collision name=\"knob\"><origin xyz=\"1 0 0\"/><geometry><sphere radius=\"0.25\"/></geometry></collision>",
      "</link>",
      "<link name=\"wheel\"><visual><geometry><cylinder radius=\"0.3\" length=\"0.1\"/></geometry>",
      "  <material name=\"paint\"/></visual></link>",
      "<link name=\"slider\"/>",
      "<link name=\"arm\"/>",
      "<link name=\"tool\"/>",
      "<joint name=\"spin\" type=\"continuous\"><parent link=\"base\"/><child link=\"wheel\"/>",
      "  <origin xyz=\"1 2 3\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"0 0 2\"/><limit effort=\"5\" velocity=\"6\"/>",
      "  <dynamics damping=\"0.7\" friction=\"0.1\"/></joint>",
      "<joint name=\"slide\" type=\"prismatic\"><parent link=\"base\"/><child link=\"slider\"/>",
      "  <axis xyz=\"0 1 0\"/><limit lower=\"-0.5\" upper=\"0.25\" effort=\"100\" velocity=\"0.5\"/></joint>",
      "<joint name=\"elbow\" type=\"revolute\"><parent link=\"slider\"/><child link=\"arm\"/>",
      "  <limit lower=\"-1\" upper=\"2\" effort=\"3\" velocity=\"4\"/></joint>",
      "<joint name=\"mount\" type=\"fixed\"><parent link=\"arm\"/><child link=\"tool\"/>",
      "  <origin xyz=\"0 0 0.1\"/></joint>",
  });
  const robot::Model m = load(xml);
  REQUIRE(m.name() == "r");
  REQUIRE(m.links().size() == 5);
  REQUIRE(m.links()[0].name == "base");
  REQUIRE(m.links()[4].name == "tool");

  const robot::Link& base = m.links()[0];
  REQUIRE(base.inertial);
  REQUIRE(base.inertial->mass == 2.5);
  requireNear(base.inertial->X_LI, robot::Pose::fromRpy({0.4, -0.5, 0.6}, {0.1, 0.2, 0.3}), 1e-15);
  Eigen::Matrix3d I;
  I << 1.5, 0.1, -0.2, 0.1, 2.5, 0.3, -0.2, 0.3, 3.5;
  REQUIRE(base.inertial->I_I == I);

  REQUIRE(base.visuals.size() == 2);
  const robot::Shape& body = base.visuals[0];
  REQUIRE(body.name == "body");
  REQUIRE(body.geometry.type == robot::GeometryType::Box);
  REQUIRE(body.geometry.box_size == Eigen::Vector3d(1, 2, 3));
  requireNear(body.X_LG, robot::Pose::fromRpy({0, 0, M_PI / 2}, {0, 0, 0.5}), 1e-15);
  REQUIRE(body.material == "steel");
  REQUIRE(body.rgba == Eigen::Vector4d(0.25, 0.5, 0.75, 1));  // from the top-level material
  const robot::Shape& mesh = base.visuals[1];
  REQUIRE(mesh.geometry.type == robot::GeometryType::Mesh);
  REQUIRE(mesh.geometry.mesh_filename == "package://r/m.stl");
  REQUIRE(mesh.geometry.mesh_scale == Eigen::Vector3d(0.001, 0.002, 0.003));
  REQUIRE(mesh.rgba == Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));  // in place, in double precision
  REQUIRE(base.collisions.size() == 2);
  REQUIRE(base.collisions[0].geometry.type == robot::GeometryType::Box);
  REQUIRE(base.collisions[1].name == "knob");
  REQUIRE(base.collisions[1].geometry.type == robot::GeometryType::Sphere);
  REQUIRE(base.collisions[1].geometry.radius == 0.25);
  REQUIRE(base.collisions[1].X_LG.p == Eigen::Vector3d(1, 0, 0));
  REQUIRE(!base.collisions[1].rgba);

  const robot::Shape& wheel = m.links()[1].visuals.at(0);
  REQUIRE(wheel.geometry.type == robot::GeometryType::Cylinder);
  REQUIRE(wheel.geometry.radius == 0.3);
  REQUIRE(wheel.geometry.length == 0.1);
  REQUIRE(wheel.material == "paint");
  REQUIRE(wheel.rgba == Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));  // by name, from the earlier visual
  REQUIRE(!m.links()[1].inertial);

  REQUIRE(m.joints().size() == 4);
  REQUIRE(m.dof() == 3);
  const robot::Joint& spin = m.joints()[0];
  REQUIRE(spin.name == "spin");
  REQUIRE(spin.type == robot::JointType::Continuous);
  REQUIRE(spin.parent == "base");
  REQUIRE(spin.child == "wheel");
  requireNear(spin.X_PJ, robot::Pose::fromRpy({0.1, 0.2, 0.3}, {1, 2, 3}), 1e-15);
  REQUIRE(spin.X_PJ.p == Eigen::Vector3d(1, 2, 3));
  REQUIRE(spin.axis == Eigen::Vector3d(0, 0, 1));  // normalised
  REQUIRE(spin.effort == 5);
  REQUIRE(spin.velocity == 6);
  REQUIRE(spin.damping == 0.7);
  const robot::Joint& slide = m.joints()[1];
  REQUIRE(slide.type == robot::JointType::Prismatic);
  REQUIRE(slide.axis == Eigen::Vector3d(0, 1, 0));
  REQUIRE(slide.lower == -0.5);
  REQUIRE(slide.upper == 0.25);
  REQUIRE(slide.effort == 100);
  REQUIRE(slide.velocity == 0.5);
  const robot::Joint& elbow = m.joints()[2];
  REQUIRE(elbow.type == robot::JointType::Revolute);
  REQUIRE(elbow.axis == Eigen::Vector3d(1, 0, 0));  // the URDF default
  REQUIRE(elbow.lower == -1);
  REQUIRE(elbow.upper == 2);
  const robot::Joint& mount = m.joints()[3];
  REQUIRE(mount.type == robot::JointType::Fixed);
  REQUIRE(mount.X_PJ.p == Eigen::Vector3d(0, 0, 0.1));
  REQUIRE(mount.q_index == -1);
}

TEST_CASE("urdf loader follows the fixed-axis rpy convention R = Rz(yaw) Ry(pitch) Rx(roll)", "[robot][urdf]") {
  const robot::Model m = load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                    "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>",
                                    "<origin rpy=\"0.3 0.2 0.1\"/></joint>"}));
  Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  REQUIRE((m.joints()[0].X_PJ.R - R).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("urdf loader keeps the file order of joints, not urdfdom's name order", "[robot][urdf]") {
  const robot::Model m = load(urdf({
      "<link name=\"root\"/>",
      "<link name=\"m\"/>",
      "<link name=\"b\"/>",
      "<joint name=\"z_first\" type=\"continuous\"><parent link=\"root\"/><child link=\"m\"/></joint>",
      "<joint name=\"a_second\" type=\"continuous\"><parent link=\"m\"/><child link=\"b\"/></joint>",
  }));
  REQUIRE(m.joints()[0].name == "z_first");
  REQUIRE(m.joints()[1].name == "a_second");
  REQUIRE(m.joints()[m.movableJoints()[0]].name == "z_first");
  REQUIRE(m.joints()[m.movableJoints()[1]].name == "a_second");
  REQUIRE(m.links()[1].name == "m");
}

TEST_CASE("urdf loader reads the toy arm's URDF back as the same model, capsules fused", "[robot][urdf]") {
  const robot::Model built = robot::toyArmModel();
  const robot::Model loaded = load(robot::writeUrdf(built));
  REQUIRE(loaded.name() == built.name());
  REQUIRE(loaded.links().size() == built.links().size());
  REQUIRE(loaded.joints().size() == built.joints().size());
  for (size_t i = 0; i < built.links().size(); ++i) {
    const robot::Link& a = built.links()[i];
    const robot::Link& b = loaded.links()[i];
    CAPTURE(a.name);
    REQUIRE(a.name == b.name);
    REQUIRE(a.parent_joint == b.parent_joint);
    REQUIRE(a.inertial.has_value() == b.inertial.has_value());
    if (a.inertial) {
      REQUIRE(a.inertial->mass == b.inertial->mass);
      REQUIRE(a.inertial->I_I == b.inertial->I_I);
      requireNear(a.inertial->X_LI, b.inertial->X_LI, 1e-15);
    }
    for (const auto& [sa, sb] :
         {std::make_pair(&a.visuals, &b.visuals), std::make_pair(&a.collisions, &b.collisions)}) {
      REQUIRE(sa->size() == sb->size());
      for (size_t k = 0; k < sa->size(); ++k) {
        const robot::Shape& x = (*sa)[k];
        const robot::Shape& y = (*sb)[k];
        REQUIRE(x.geometry.type == y.geometry.type);
        REQUIRE(x.geometry.radius == y.geometry.radius);
        REQUIRE(x.geometry.length == y.geometry.length);
        REQUIRE(x.geometry.box_size == y.geometry.box_size);
        REQUIRE(x.rgba == y.rgba);
        REQUIRE(x.name == y.name);
        REQUIRE(x.material == y.material);
        requireNear(x.X_LG, y.X_LG, 1e-15);
      }
    }
  }
  REQUIRE(loaded.links()[loaded.findLink("link1")].visuals.at(0).geometry.type == robot::GeometryType::Capsule);
  for (size_t i = 0; i < built.joints().size(); ++i) {
    const robot::Joint& a = built.joints()[i];
    const robot::Joint& b = loaded.joints()[i];
    CAPTURE(a.name);
    REQUIRE(a.name == b.name);
    REQUIRE(a.type == b.type);
    REQUIRE(a.parent_link == b.parent_link);
    REQUIRE(a.child_link == b.child_link);
    REQUIRE(a.q_index == b.q_index);
    requireNear(a.X_PJ, b.X_PJ, 1e-15);
    if (a.movable()) REQUIRE((a.axis - b.axis).norm() <= 1e-15);
    REQUIRE(a.lower == b.lower);
    REQUIRE(a.upper == b.upper);
    REQUIRE(a.effort == b.effort);
    REQUIRE(a.velocity == b.velocity);
  }
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.1, -0.4, 0.3),
                                   Eigen::Vector3d(6.0, 1.5, -1.0), Eigen::Vector3d(0.1 * M_PI, 0.2 * M_PI, -0.3)}) {
    const auto Xa = robot::computeLinkPoses(built, q), Xb = robot::computeLinkPoses(loaded, q);
    for (size_t i = 0; i < Xa.size(); ++i) requireNear(Xa[i], Xb[i], 1e-12);
  }
}

TEST_CASE("urdf loader keeps a cylinder and two spheres separate unless they encode a capsule", "[robot][urdf]") {
  const char* cylinder = "<collision><geometry><cylinder radius=\"0.1\" length=\"1\"/></geometry></collision>";
  const auto shapes = [&](const char* top, const char* bottom) {
    const std::string xml = urdf({"<link name=\"a\">", cylinder, top, bottom, "</link>"});
    return load(xml).links()[0].collisions.size();
  };
  REQUIRE(shapes("<collision><origin xyz=\"0 0 0.5\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>",
                 "<collision><origin xyz=\"0 0 -0.5\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>") ==
          1);
  // a different radius, a sphere off the axis, a sphere that is named differently
  REQUIRE(shapes("<collision><origin xyz=\"0 0 0.5\"/><geometry><sphere radius=\"0.2\"/></geometry></collision>",
                 "<collision><origin xyz=\"0 0 -0.5\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>") ==
          3);
  REQUIRE(shapes("<collision><origin xyz=\"0 0.1 0.5\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>",
                 "<collision><origin xyz=\"0 0 -0.5\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>") ==
          3);
  REQUIRE(
      shapes("<collision name=\"x\"><origin xyz=\"0 0 0.5\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>",
             "<collision><origin xyz=\"0 0 -0.5\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>") == 3);
}

TEST_CASE("urdf loader loads the committed toy arm asset", "[robot][urdf]") {
  const std::string path = ROBOSANDBOX_ASSETS_DIR "/toy_arm.urdf";
  if (!fs::exists(path)) {
    WARN("no " << path << " yet; skipped");
    return;
  }
  const robot::Model m = robot::loadUrdfFile(path);
  REQUIRE(m.dof() == 3);
  const auto X = robot::computeLinkPoses(m, Eigen::Vector3d(0, M_PI / 4, 0.7));
  requireNear(X[m.findLink("end_effector")], robot::toyArmEndEffectorPose({0, M_PI / 4, 0.7}), 1e-12);
}

TEST_CASE("urdf loader prints nothing, even when urdfdom complains", "[robot][urdf]") {
  std::fflush(stdout);
  std::fflush(stderr);
  TempDir dir;
  const std::string out = dir.write("out.txt", "");
  const int saved_out = ::dup(1), saved_err = ::dup(2);
  std::FILE* f = std::fopen(out.c_str(), "w");
  REQUIRE(f);
  ::dup2(::fileno(f), 1);
  ::dup2(::fileno(f), 2);
  bool threw = false;
  try {
    load(urdf({"<link name=\"a\"><visual><geometry><box size=\"a b c\"/></geometry></visual></link>"}));
  } catch (const robot::ModelError&) {
    threw = true;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  ::dup2(saved_out, 1);
  ::dup2(saved_err, 2);
  ::close(saved_out);
  ::close(saved_err);
  std::fclose(f);
  REQUIRE(threw);
  REQUIRE(fs::file_size(out) == 0);
}

TEST_CASE("urdf loader restores the caller's console_bridge output handler", "[robot][urdf]") {
  struct Counting : console_bridge::OutputHandler {
    int messages = 0;
    void log(const std::string&, console_bridge::LogLevel, const char*, int) override { ++messages; }
  } counting;
  console_bridge::OutputHandler* const before = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&counting);
  REQUIRE_THROWS(load(urdf({"<link name=\"a\"><inertial><mass value=\"x\"/></inertial></link>"})));
  REQUIRE(counting.messages == 0);  // urdfdom's complaints went to the loader, not to the caller's handler
  REQUIRE(console_bridge::getOutputHandler() == &counting);
  CONSOLE_BRIDGE_logError("after loading");
  console_bridge::useOutputHandler(before);
  REQUIRE(counting.messages == 1);
}

TEST_CASE("urdf loader keeps '%' in names and never lets urdfdom read it as a printf format", "[robot][urdf]") {
  // urdfdom passes messages quoting the file to console_bridge as printf formats: "%s" or "%n" there would crash
  const robot::Model m = load(urdf({
      "<link name=\"a%n\"><visual name=\"v%s\"><geometry><mesh filename=\"package://r/a%20b.stl\"/></geometry>",
      "<material name=\"m%d\"><color rgba=\"1 0 0 1\"/></material></visual></link>",
      "<link name=\"b&#37;s\"/>",
      "<joint name=\"j%s\" type=\"fixed\"><parent link=\"a%n\"/><child link=\"b%s\"/></joint>",
  }));
  REQUIRE(m.links()[0].name == "a%n");
  REQUIRE(m.links()[0].visuals[0].name == "v%s");
  REQUIRE(m.links()[0].visuals[0].geometry.mesh_filename == "package://r/a%20b.stl");
  REQUIRE(m.links()[0].visuals[0].material == "m%d");
  REQUIRE(m.links()[1].name == "b%s");
  REQUIRE(m.joints()[0].name == "j%s");
  REQUIRE_THROWS_WITH(
      load(urdf({"<link name=\"a\">",
                 "<visual><geometry><box size=\"%s%s%s%s%s%s%s%s%s%s%n\"/></geometry></visual></link>"})),
      Contains("robot.urdf:3: link 'a': visual 0 failed to parse (Unable to parse component "
               "[%s%s%s%s%s%s%s%s%s%s%n]"));
}

// ---- what it refuses ----

TEST_CASE("urdf loader errors hold the file and line as fields", "[robot][urdf]") {
  try {
    load(urdf({"<link name=\"a\"/>", "<link name=\"a\"/>"}));
    FAIL("a duplicate link loaded");
  } catch (const robot::ModelError& e) {
    CHECK(e.location().file == "robot.urdf");
    CHECK(e.location().line == 3);
    CHECK(e.message() == "link 'a' is declared twice (first at line 2)");
  }
}

TEST_CASE("urdf loader rejects duplicate link and joint names", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"a\"/>"})),
                      "robot.urdf:3: link 'a' is declared twice (first at line 2)");
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>", "<link name=\"c\"/>",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>"})),
                      "robot.urdf:6: joint 'j' is declared twice (first at line 5)");
}

TEST_CASE("urdf loader rejects a link whose shape did not parse", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(
      load(urdf({"<link name=\"arm\">", "<visual><geometry><box size=\"a b c\"/></geometry></visual>", "</link>"})),
      Contains("robot.urdf:3: link 'arm': visual 0 failed to parse (Unable to parse component [a]"));
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"arm\">", "<collision><geometry><cone radius=\"1\" length=\"1\"/>",
                                 "</geometry></collision></link>"})),
                      "robot.urdf:3: link 'arm': collision 0 failed to parse (Unknown geometry type 'cone')");
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"arm\">", "<visual><geometry><sphere/></geometry></visual></link>"})),
                      Contains("robot.urdf:3: link 'arm': visual 0 failed to parse ("));
}

TEST_CASE("urdf loader with strict checks rejects an inertial that did not parse", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(
      load(urdf({"<link name=\"arm\">", "<inertial>", "<mass value=\"abc\"/>", kInertia, "</inertial></link>"})),
      "robot.urdf:3: link 'arm': inertial failed to parse (Inertial: mass [abc] is not a float)");
  REQUIRE_THROWS_WITH(loadStrict(urdf({"<link name=\"arm\">", "<inertial><mass value=\"1\"/></inertial></link>"})),
                      "robot.urdf:3: link 'arm' inertial has no <inertia>");
}

TEST_CASE("urdf loader with strict checks rejects an inertia with a negative principal moment, naming its line",
          "[robot][urdf]") {
  REQUIRE_THROWS_WITH(
      loadStrict(urdf({"<link name=\"arm\">", "<inertial><mass value=\"1\"/>",
                 "<inertia ixx=\"1\" iyy=\"1\" izz=\"-1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>", "</inertial></link>"})),
      "robot.urdf:3: link 'arm': inertia tensor has a negative principal moment (-1 kg m^2)");
  // positive diagonal, but off-diagonal terms that make it indefinite
  REQUIRE_THROWS_WITH(
      loadStrict(urdf({"<link name=\"arm\">", "<inertial><mass value=\"1\"/>",
                 "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"2\" ixz=\"0\" iyz=\"0\"/>", "</inertial></link>"})),
      Contains("negative principal moment (-1 kg m^2)"));
  // a massless link's zero inertia is fine
  CHECK_NOTHROW(load(urdf({"<link name=\"arm\">", "<inertial><mass value=\"0\"/>",
                           "<inertia ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>",
                           "</inertial></link>"})));
}

TEST_CASE("urdf loader reads a mimic joint that names no joint as independent, and strict rules refuse it",
          "[robot][urdf]") {
  const std::string text = urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>"
                                 "<axis xyz=\"0 0 1\"/><mimic joint=\"zz\"/></joint>"});
  REQUIRE_THROWS_WITH(loadStrict(text), "robot.urdf:4: joint 'j': mimics joint 'zz', which the robot does not have");
  std::vector<robot::UrdfWarning> warnings;
  const robot::Model m = robot::loadUrdfString(text, "robot.urdf", {}, &warnings);
  CHECK(m.dof() == 1);
  CHECK(m.mimicJoints().empty());
  REQUIRE(warnings.size() == 1);
  CHECK(robot::formatWarning("robot.urdf", warnings[0]) ==
        "robot.urdf:4: warning: joint 'j': mimics joint 'zz', which the robot does not have; read as an independent "
        "joint, as PyBullet reads it");
}

TEST_CASE("urdf loader rejects a shape without geometry or with two", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\">", "<visual/></link>"})),
                      "robot.urdf:3: link 'a' visual 0 has no <geometry>");
  REQUIRE_THROWS_WITH(
      load(urdf({"<link name=\"a\"><collision>",
                 "<geometry><box size=\"1 1 1\"/><sphere radius=\"1\"/></geometry></collision></link>"})),
      "robot.urdf:3: link 'a' collision 0: <geometry> must hold exactly one shape, it holds 2");
}

TEST_CASE("urdf loader rejects a second inertial, which urdfdom ignores", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\">", "<inertial><mass value=\"1\"/>", kInertia, "</inertial>",
                                 "<inertial><mass value=\"2\"/>", kInertia, "</inertial></link>"})),
                      "robot.urdf:6: link 'a' has more than one <inertial>");
}

TEST_CASE("urdf loader rejects a zero axis", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(
      load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                 "<joint name=\"j2\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>",
                 "<axis xyz=\"0 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>", "</joint>"})),
      "robot.urdf:4: joint 'j2': axis is zero");
}

TEST_CASE("urdf loader rejects a lower limit above the upper limit", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"j\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>",
                                 "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/></joint>"})),
                      "robot.urdf:4: joint 'j': lower limit 1 is above upper limit -1");
}

TEST_CASE("urdf loader rejects NaN and infinity in an origin", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>",
                                 "<origin xyz=\"0 nan 0\"/></joint>"})),
                      "robot.urdf:5: joint 'j': origin xyz '0 nan 0' has a non-finite number");
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"><visual>", "<origin rpy=\"0 0 -inf\"/>",
                                 "<geometry><box size=\"1 1 1\"/></geometry></visual></link>"})),
                      "robot.urdf:3: link 'a' visual 0: origin rpy '0 0 -inf' has a non-finite number");
  REQUIRE_THROWS_WITH(
      load(urdf({"<link name=\"a\"><inertial>", "<mass value=\"NaN\"/>", kInertia, "</inertial></link>"})),
      "robot.urdf:3: link 'a' inertial: mass value 'NaN' has a non-finite number");
}

TEST_CASE("urdf loader rejects a negative mass and a non-positive size", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(
      load(urdf({"<link name=\"a\">", "<inertial><mass value=\"-1\"/>", kInertia, "</inertial></link>"})),
      Contains("robot.urdf:3: link 'a': negative mass"));
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\">", "<visual><geometry><box size=\"1 1 1\"/></geometry></visual>",
                                 "<visual><geometry><box size=\"1 -1 1\"/></geometry></visual></link>"})),
                      "robot.urdf:4: link 'a' visual 1: box size must be three positive numbers");
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\">", "<collision><geometry><sphere radius=\"-2\"/>",
                                 "</geometry></collision></link>"})),
                      "robot.urdf:3: link 'a' collision 0: sphere radius must be positive");
}

TEST_CASE("urdf loader rejects a kinematic cycle", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"root\"/>", "<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>",
                                 "<joint name=\"k\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>"})),
                      "robot.urdf:3: link 'a' is part of a kinematic cycle through joints 'j', 'k'");
}

TEST_CASE("urdf loader rejects a link with two parents", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>", "<link name=\"c\"/>",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>",
                                 "<joint name=\"k\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>"})),
                      "robot.urdf:6: link 'b' has two parents: joints 'j' and 'k'");
}

TEST_CASE("urdf loader rejects two root links", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>"})),
                      "robot.urdf:3: links 'a' and 'b' both have no parent; a robot has one root link");
}

TEST_CASE("urdf loader rejects empty link and joint names", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"\"/>"})),
                      "robot.urdf:3: a link has an empty name");
  REQUIRE_THROWS_WITH(load(urdf({"<link/>"})), "robot.urdf:2: a link has no name attribute");
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"})),
                      "robot.urdf:4: a joint has an empty name");
}

TEST_CASE("urdf loader rejects a joint whose parent link is missing", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"j\" type=\"fixed\"><child link=\"b\"/></joint>"})),
                      "robot.urdf:4: joint 'j' has no <parent link=\"...\">");
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/>", "<child/></joint>"})),
                      "robot.urdf:5: joint 'j' has no <child link=\"...\">");
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"x\"/><child link=\"b\"/></joint>"})),
                      "robot.urdf:4: joint 'j': parent link 'x' does not exist");
}

TEST_CASE("urdf loader rejects an unknown joint type", "[robot][urdf]") {
  // (floating joints: floating_joint_test.cpp; planar joints are read as three joints: planar_joint_test.cpp)
  REQUIRE_THROWS_WITH(load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                                 "<joint name=\"x\" type=\"hinge\"><parent link=\"a\"/><child link=\"b\"/></joint>"})),
                      "robot.urdf:4: joint 'x': unknown type 'hinge'");
}

TEST_CASE("urdf loader rejects a joint that urdfdom fails to parse, with urdfdom's reason", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(
      load(urdf({"<link name=\"a\"/>", "<link name=\"b\"/>",
                 "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>"})),
      "robot.urdf:4: joint 'j': failed to parse (Joint [j] is of type REVOLUTE but it does not "
      "specify limits)");
}

TEST_CASE("urdf loader with strict checks rejects a material that is not defined", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(loadStrict(urdf({"<link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry>",
                                 "<material name=\"nope\"/></visual></link>"})),
                      "robot.urdf:3: link 'a' visual 0: material 'nope' is not defined");
}

TEST_CASE("urdf loader names the top-level material urdfdom refuses", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load(urdf({"<material name=\"m\"/>", "<link name=\"a\"/>"})),
                      Contains("robot.urdf:2: material 'm' failed to parse ("));
  REQUIRE_THROWS_WITH(load(urdf({"<material/>", "<link name=\"a\"/>"})),
                      Contains("robot.urdf:2: a material failed to parse ("));
}

TEST_CASE("urdf loader rejects malformed XML with TinyXML's reason, line and column", "[robot][urdf]") {
  REQUIRE_THROWS_WITH(load("<robot name=\"r\">\n<link name=\"a\">\n</robot>\n"),
                      Contains("robot.urdf:3:1: XML error: Error reading end tag"));
  REQUIRE_THROWS_WITH(load(""), Contains("robot.urdf:1:1: XML error: "));
  // TinyXML gives no place for an error at the end of the text: the end is named
  REQUIRE_THROWS_WITH(load("<robot name=\"r\">\n<link name=\"a\">"),
                      Contains("robot.urdf:2:16: XML error: Error reading Element value"));
  REQUIRE_THROWS_WITH(load("<robt name=\"r\"/>"), "robot.urdf:1: the root element is <robt>, not <robot>");
}

TEST_CASE("urdf loader refuses a million nested elements instead of crashing", "[robot][urdf]") {
  std::string deep = "<robot name=\"r\">";
  for (int i = 0; i < 1000000; ++i) deep += "<a>";
  REQUIRE_THROWS_WITH(load(deep), "robot.urdf:1: XML elements nested deeper than 100 levels");
}
