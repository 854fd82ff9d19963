// Floating joints inside the tree: seven values of q (x, y, z, qw, qx, qy, qz), six velocities (the child's body
// twist), in the model, forward kinematics, the Jacobians and the URDF writer; refused where one value per joint
// is needed.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <random>

#include "robot/dynamics/dynamics.h"
#include "robot/kinematics/jacobian.h"
#include "robot/kinematics/joint_ranges.h"
#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

using Catch::Matchers::Contains;

namespace {

const char* kInertia = "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>";

// an arm on a revolute joint carrying a free object, which carries a wrist on a revolute joint and a tip
std::string carrier() {
  const std::string inertial = std::string("<inertial><mass value=\"1\"/>") + kInertia + "</inertial>";
  return "<robot name=\"carrier\">\n"
         "<link name=\"base\">" + inertial + "</link>\n"
         "<link name=\"arm\">" + inertial + "</link>\n"
         "<link name=\"object\">" + inertial + "</link>\n"
         "<link name=\"wrist\">" + inertial + "</link>\n"
         "<link name=\"tip\"/>\n"
         "<joint name=\"shoulder\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
         "<origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/>"
         "</joint>\n"
         "<joint name=\"free\" type=\"floating\"><parent link=\"arm\"/><child link=\"object\"/>"
         "<origin xyz=\"0.1 0 0.3\" rpy=\"0.2 0 0.5\"/></joint>\n"
         "<joint name=\"wrist_joint\" type=\"revolute\"><parent link=\"object\"/><child link=\"wrist\"/>"
         "<origin xyz=\"0 0.05 0.1\"/><axis xyz=\"1 0 0\"/>"
         "<limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/>"
         "</joint>\n"
         "<joint name=\"tip_joint\" type=\"fixed\"><parent link=\"wrist\"/><child link=\"tip\"/>"
         "<origin xyz=\"0.2 0 0\"/></joint>\n"
         "</robot>\n";
}

// q for the carrier: shoulder a, the free joint at (x, y, z) turned by `turn`, wrist b
Eigen::VectorXd carrierQ(double a, const Eigen::Vector3d& xyz, const Eigen::Quaterniond& turn, double b) {
  Eigen::VectorXd q(9);
  q << a, xyz, turn.w(), turn.x(), turn.y(), turn.z(), b;
  return q;
}

// q moved by the velocities u for a time dt: a one-value joint by u dt, the floating joint's child by its body
// twist (translation along its own axes, rotation about them)
Eigen::VectorXd advance(const robot::Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd out = q;
  for (int ji : m.movableJoints()) {
    const robot::Joint& j = m.joints()[static_cast<std::size_t>(ji)];
    if (j.type != robot::JointType::Floating) {
      out[j.q_index] += u[j.v_index] * dt;
      continue;
    }
    const Eigen::Quaterniond r(q[j.q_index + 3], q[j.q_index + 4], q[j.q_index + 5], q[j.q_index + 6]);
    const Eigen::Vector3d v = u.segment<3>(j.v_index), w = u.segment<3>(j.v_index + 3);
    // exact for a constant twist when v is along w or either is zero; the test takes a central difference
    const Eigen::Quaterniond turned = r * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * dt, w.normalized()));
    out.segment<3>(j.q_index) += r.toRotationMatrix() * v * dt;
    out.segment<4>(j.q_index + 3) << turned.w(), turned.x(), turned.y(), turned.z();
  }
  return out;
}

}  // namespace

TEST_CASE("a floating joint inside the tree has seven values of q and six velocities", "[robot][floating]") {
  const robot::Model m = robot::loadUrdfString(carrier(), "carrier.urdf");
  CHECK(m.nq() == 9);
  CHECK(m.dof() == 9);
  CHECK(m.nv() == 8);
  CHECK(m.hasFloatingJoints());
  const robot::Joint& free = m.joints()[static_cast<std::size_t>(m.findJoint("free"))];
  const robot::Joint& wrist = m.joints()[static_cast<std::size_t>(m.findJoint("wrist_joint"))];
  CHECK(free.type == robot::JointType::Floating);
  CHECK((free.q_index == 1 && free.v_index == 1 && free.nq() == 7 && free.nv() == 6));
  CHECK((wrist.q_index == 8 && wrist.v_index == 7));
  CHECK(m.qName(0) == "shoulder");
  CHECK(m.qName(1) == "free/x");
  CHECK(m.qName(4) == "free/qw");
  CHECK(m.qName(7) == "free/qz");
  CHECK(m.qName(8) == "wrist_joint");
  CHECK(m.qJoint(5) == m.findJoint("free"));
  CHECK(m.vName(4) == "free/wx");
  CHECK(m.vName(7) == "wrist_joint");
  const Eigen::VectorXd neutral = m.neutralConfiguration();
  CHECK(neutral == carrierQ(0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), 0));
}

TEST_CASE("a floating joint places its child at its origin times the pose its seven values give",
          "[robot][floating]") {
  const robot::Model m = robot::loadUrdfString(carrier(), "carrier.urdf");
  const Eigen::Quaterniond turn = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d xyz(0.3, -0.2, 0.5);
  const std::vector<robot::Pose> X = robot::computeLinkPoses(m, carrierQ(0.4, xyz, turn, -0.3));
  const robot::Joint& free = m.joints()[static_cast<std::size_t>(m.findJoint("free"))];
  const robot::Pose expected = X[static_cast<std::size_t>(m.findLink("arm"))] * free.X_PJ *
                               robot::Pose{turn.toRotationMatrix(), xyz};
  const robot::Pose& X_WO = X[static_cast<std::size_t>(m.findLink("object"))];
  CHECK((X_WO.p - expected.p).norm() <= 1e-15);
  CHECK((X_WO.R - expected.R).norm() <= 1e-15);
  // the joints after it move with it
  const robot::Joint& wrist = m.joints()[static_cast<std::size_t>(m.findJoint("wrist_joint"))];
  const robot::Pose wrist_expected =
      X_WO * wrist.X_PJ *
      robot::Pose{Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()).toRotationMatrix(), Eigen::Vector3d::Zero()};
  CHECK((X[static_cast<std::size_t>(m.findLink("wrist"))].p - wrist_expected.p).norm() <= 1e-15);
  CHECK((X[static_cast<std::size_t>(m.findLink("wrist"))].R - wrist_expected.R).norm() <= 1e-15);
}

TEST_CASE("the Jacobian columns of a floating joint map the child's body twist to the links' motion",
          "[robot][floating][jacobian]") {
  const robot::Model m = robot::loadUrdfString(carrier(), "carrier.urdf");
  robot::JacobianData data(m);
  robot::KinematicsData plus(m), minus(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int tip = m.findLink("tip");
  const Eigen::Vector3d p_LP(0.01, 0.02, -0.03);
  robot::Matrix6Xd J(6, m.nv());
  robot::Matrix3Xd Jv(3, m.nv());
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond turn = Eigen::Quaterniond::UnitRandom();
    const Eigen::VectorXd q = carrierQ(unit(rng), Eigen::Vector3d(unit(rng), unit(rng), unit(rng)), turn, unit(rng));
    robot::updateKinematics(m, q, data);
    robot::linkJacobian(m, data, tip, robot::TwistFrame::Body, J);
    robot::pointJacobian(m, data, tip, p_LP, Jv);
    for (int col = 0; col < m.nv(); ++col) {
      // one velocity at a time, so that the finite step follows it exactly
      const Eigen::VectorXd u = Eigen::VectorXd::Unit(m.nv(), col);
      const double h = 1e-6;
      robot::forwardKinematics(m, advance(m, q, u, h), plus);
      robot::forwardKinematics(m, advance(m, q, u, -h), minus);
      const robot::Pose& Xp = plus.X_WL[static_cast<std::size_t>(tip)];
      const robot::Pose& Xm = minus.X_WL[static_cast<std::size_t>(tip)];
      const robot::Pose& X0 = data.kinematics.X_WL[static_cast<std::size_t>(tip)];
      // body twist: v_b = R^T dp/dt, [w_b] = R^T dR/dt
      const Eigen::Vector3d v_b = X0.R.transpose() * (Xp.p - Xm.p) / (2 * h);
      const Eigen::Matrix3d W = X0.R.transpose() * (Xp.R - Xm.R) / (2 * h);
      const Eigen::Vector3d w_b(W(2, 1), W(0, 2), W(1, 0));
      INFO("column " << col << " (" << m.vName(col) << ")");
      CHECK((J.col(col).head<3>() - v_b).norm() <= 1e-8);
      CHECK((J.col(col).tail<3>() - w_b).norm() <= 1e-8);
      const Eigen::Vector3d dp = (Xp * p_LP - Xm * p_LP) / (2 * h);
      CHECK((Jv.col(col) - dp).norm() <= 1e-8);
    }
  }
}

TEST_CASE("a floating joint's quaternion must have norm 1 within 1e-6", "[robot][floating]") {
  const robot::Model m = robot::loadUrdfString(carrier(), "carrier.urdf");
  Eigen::VectorXd q = m.neutralConfiguration();
  REQUIRE_NOTHROW(m.checkConfiguration(q));
  q[4] = 1.0 + 5e-7;
  REQUIRE_NOTHROW(m.checkConfiguration(q));
  q[4] = 0.5;
  REQUIRE_THROWS_WITH(m.checkConfiguration(q),
                      "joint 'free': quaternion (qw, qx, qy, qz) has norm 0.5, expected 1 (within 1e-6)");
  REQUIRE_THROWS_WITH(m.checkQuaternions(Eigen::VectorXd::Zero(9)),
                      "joint 'free': quaternion (qw, qx, qy, qz) has norm 0, expected 1 (within 1e-6)");
  // a hand-typed quarter turn just outside the tolerance says by how much
  q.segment<4>(4) << 0.70711, 0, 0, 0.70711;
  REQUIRE_THROWS_WITH(m.checkConfiguration(q),
                      "joint 'free': quaternion (qw, qx, qy, qz) has norm 1.00000455, expected 1 (within 1e-6)");
  REQUIRE_THROWS_WITH(m.checkConfiguration(Eigen::VectorXd::Zero(8)), "expected 9 joint values, got 8");
}

TEST_CASE("urdf writer writes a floating joint back as one that loads to the same poses", "[robot][floating][urdf]") {
  std::string xml = carrier();
  xml.insert(xml.find("</joint>", xml.find("name=\"free\"")),
             "<limit effort=\"3\" velocity=\"4\"/><dynamics damping=\"0.5\"/>");
  const robot::Model m = robot::loadUrdfString(xml, "carrier.urdf");
  const std::string written = robot::writeUrdf(m);
  CHECK_THAT(written, Contains("type=\"floating\""));
  const robot::Model back = robot::loadUrdfString(written, "back.urdf");
  REQUIRE(back.nq() == m.nq());
  REQUIRE(back.nv() == m.nv());
  const robot::Joint& free = back.joints()[static_cast<std::size_t>(back.findJoint("free"))];
  CHECK((free.effort == 3.0 && free.velocity == 4.0 && free.damping == 0.5));
  const Eigen::VectorXd q = carrierQ(0.4, Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5), 1.0);
  const std::vector<robot::Pose> a = robot::computeLinkPoses(m, q), b = robot::computeLinkPoses(back, q);
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK((a[i].p - b[i].p).norm() <= 1e-15);
    CHECK((a[i].R - b[i].R).norm() <= 1e-15);
  }
}

TEST_CASE("a floating joint cannot mimic nor be mimicked", "[robot][floating]") {
  std::string mimicked = carrier();
  mimicked.insert(mimicked.find("<joint name=\"tip_joint\""),
                  "<link name=\"extra\"/><joint name=\"follower\" type=\"revolute\"><parent link=\"tip\"/>"
                  "<child link=\"extra\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
                  "velocity=\"1\"/><mimic joint=\"free\"/></joint>\n");
  REQUIRE_THROWS_WITH(robot::loadUrdfString(mimicked, "carrier.urdf"),
                      Contains("joint 'follower': mimics floating joint 'free', which has no single value"));
}

TEST_CASE("the parts that take one value per joint name the floating joint they do not support",
          "[robot][floating]") {
  const robot::Model m = robot::loadUrdfString(carrier(), "carrier.urdf");
  const std::string why = "does not support joint 'free', which is floating inside the tree";
  REQUIRE_THROWS_WITH(robot::DynamicsData(m), Contains("the dynamics " + why));
  REQUIRE_THROWS_WITH(robot::jointLimitRanges(m), Contains("joint ranges " + why));
  REQUIRE_THROWS_WITH(m.requireOneValuePerJoint("the workspace"), Contains("the workspace " + why));
  const robot::Model plain = robot::loadUrdfString("<robot name=\"p\"><link name=\"a\"/></robot>", "p.urdf");
  REQUIRE_NOTHROW(plain.requireOneValuePerJoint("the workspace"));
  CHECK_FALSE(plain.hasFloatingJoints());
}

TEST_CASE("a floating joint from a root link that only looks filled is read as a free base, before and after writing",
          "[robot][floating][urdf]") {
  // an element the loader does not read, and PyBullet's <plane>, which it leaves out: the root is empty either way
  for (const char* inside : {"<foo/>", "<visual><geometry><plane normal=\"0 0 1\"/></geometry></visual>"}) {
    const std::string xml = std::string("<robot name=\"r\"><link name=\"world\">") + inside +
                            "</link><link name=\"ball\"><inertial><mass value=\"1\"/>" + kInertia +
                            "</inertial></link><joint name=\"j\" type=\"floating\"><parent link=\"world\"/>"
                            "<child link=\"ball\"/></joint></robot>";
    INFO(inside);
    const robot::Model m = robot::loadUrdfString(xml, "r.urdf");
    CHECK(m.links().size() == 1);
    CHECK(m.nq() == 0);
    const robot::Model back = robot::loadUrdfString(robot::writeUrdf(m), "back.urdf");
    CHECK(back.links().size() == 1);
    CHECK(back.nq() == 0);
  }
  // a root with an inertial, even a massless one, is a link of its own: the floating joint stays
  const std::string kept = std::string("<robot name=\"r\"><link name=\"world\"><inertial><mass value=\"0\"/>") +
                           "<inertia ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
                           "</link><link name=\"ball\"/><joint name=\"j\" type=\"floating\">"
                           "<parent link=\"world\"/><child link=\"ball\"/></joint></robot>";
  const robot::Model m = robot::loadUrdfString(kept, "r.urdf");
  REQUIRE(m.nq() == 7);
  CHECK(robot::loadUrdfString(robot::writeUrdf(m), "back.urdf").nq() == 7);
}
