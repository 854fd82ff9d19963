// Mimic joints: not values of q, but their leader's value times a multiplier plus an offset, in the model,
// forward kinematics, Jacobians and the URDF writer.
#include <catch2/catch.hpp>
#include <random>

#include "robot/kinematics/jacobian.h"
#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

using Catch::Matchers::Contains;

namespace {

// an arm with a two-finger gripper: `right` mimics `left` (-1, +0.01), and `tip` mimics `right` (2, 0.1)
std::string gripper(bool mimic) {
  const std::string right_mimic = mimic ? R"(<mimic joint="left" multiplier="-1" offset="0.01"/>)" : "";
  const std::string tip_mimic = mimic ? R"(<mimic joint="right" multiplier="2" offset="0.1"/>)" : "";
  return R"(<robot name="gripper">
  <link name="base"/><link name="arm"/><link name="left_finger"/><link name="right_finger"/><link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.5" rpy="0.1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="left" type="prismatic"><parent link="arm"/><child link="left_finger"/><origin xyz="0.3 0.05 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.2"/></joint>
  <joint name="right" type="prismatic"><parent link="arm"/><child link="right_finger"/><origin xyz="0.3 -0.05 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.04" upper="0.01" effort="10" velocity="0.2"/>)" +
         right_mimic + R"(</joint>
  <joint name="wrist" type="revolute"><parent link="right_finger"/><child link="tip"/><origin xyz="0.05 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="10" velocity="2"/>)" +
         tip_mimic + R"(</joint>
</robot>)";
}

// q of the model without mimic joints (shoulder, left, right, wrist) from q of the one with them
Eigen::VectorXd expanded(const Eigen::VectorXd& q) {
  const double right = -q[1] + 0.01;
  return (Eigen::VectorXd(4) << q[0], q[1], right, 2 * right + 0.1).finished();
}

}  // namespace

TEST_CASE("mimic joints are not values of q: they follow their leader through chains of mimics", "[robot][mimic]") {
  const robot::Model m = robot::loadUrdfString(gripper(true), "gripper.urdf");
  CHECK(m.dof() == 2);
  REQUIRE(m.mimicJoints().size() == 2);
  const robot::Joint& right = m.joints()[m.findJoint("right")];
  const robot::Joint& wrist = m.joints()[m.findJoint("wrist")];
  CHECK(right.mimics());
  CHECK(right.leader == m.findJoint("left"));
  CHECK(wrist.leader == m.findJoint("left"));  // through right
  CHECK(right.q_index == 1);
  CHECK(wrist.q_scale == -2.0);
  CHECK(wrist.q_offset == Approx(0.12));
  REQUIRE(right.mimic.has_value());
  CHECK(right.mimic->joint == "left");
  const Eigen::Vector2d q(0.4, 0.03);
  CHECK(right.valueAt(q) == Approx(-0.02));
}

TEST_CASE("forward kinematics and Jacobians of mimic joints match the model with their values set by hand",
          "[robot][mimic]") {
  const robot::Model coupled = robot::loadUrdfString(gripper(true), "gripper.urdf");
  const robot::Model free = robot::loadUrdfString(gripper(false), "free.urdf");
  robot::JacobianData jc(coupled), jf(free);
  robot::Matrix6Xd Jc(6, 2), Jf(6, 4);
  robot::Matrix3Xd Pc(3, 2), Pf(3, 4);
  // dq_free / dq_coupled
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(4, 2);
  E(0, 0) = 1;
  E(1, 1) = 1;
  E(2, 1) = -1;
  E(3, 1) = -2;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d q(-3 + 6 * u(rng), 0.04 * u(rng));
    robot::updateKinematics(coupled, q, jc);
    robot::updateKinematics(free, expanded(q), jf);
    for (size_t l = 0; l < coupled.links().size(); ++l) {
      CHECK(robot::translationDistance(jc.kinematics.X_WL[l], jf.kinematics.X_WL[l]) <= 1e-12);
      CHECK(robot::rotationDistance(jc.kinematics.X_WL[l], jf.kinematics.X_WL[l]) <= 1e-12);
      for (robot::TwistFrame frame : {robot::TwistFrame::Space, robot::TwistFrame::Body}) {
        robot::linkJacobian(coupled, jc, static_cast<int>(l), frame, Jc);
        robot::linkJacobian(free, jf, static_cast<int>(l), frame, Jf);
        CHECK((Jc - Jf * E).cwiseAbs().maxCoeff() <= 1e-12);
      }
      robot::pointJacobian(coupled, jc, static_cast<int>(l), {0.01, 0.02, 0.03}, Pc);
      robot::pointJacobian(free, jf, static_cast<int>(l), {0.01, 0.02, 0.03}, Pf);
      CHECK((Pc - Pf * E).cwiseAbs().maxCoeff() <= 1e-12);
      const Eigen::Vector2d qdot(0.3, -0.1);
      CHECK((robot::pointVelocity(coupled, jc, static_cast<int>(l), {0.01, 0.02, 0.03}, qdot) -
             robot::pointVelocity(free, jf, static_cast<int>(l), {0.01, 0.02, 0.03}, E * qdot))
                .norm() <= 1e-12);
    }
  }
}

TEST_CASE("the URDF writer keeps mimic joints, and a read-back model couples them alike", "[robot][mimic]") {
  const robot::Model m = robot::loadUrdfString(gripper(true), "gripper.urdf");
  const std::string text = robot::writeUrdf(m);
  CHECK_THAT(text, Contains("<mimic joint=\"left\" multiplier=\"-1\" offset=\"0.01\"/>"));
  const robot::Model back = robot::loadUrdfString(text, "back.urdf");
  CHECK(back.dof() == 2);
  const Eigen::Vector2d q(1.1, 0.02);
  const auto a = robot::computeLinkPoses(m, q), b = robot::computeLinkPoses(back, q);
  for (size_t l = 0; l < a.size(); ++l) CHECK(robot::translationDistance(a[l], b[l]) == 0.0);
}

TEST_CASE("urdf loader rejects mimic joints in a cycle or of a fixed joint", "[robot][mimic]") {
  const std::string links = R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>)";
  CHECK_THROWS_WITH(robot::loadUrdfString(links + R"(
    <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j2"/></joint>
    <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1"/></joint></robot>)",
                                          "r.urdf"),
                    Contains("its mimic joints form a cycle"));
  CHECK_THROWS_WITH(robot::loadUrdfString(links + R"(
    <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1"/></joint></robot>)",
                                          "r.urdf"),
                    "r.urdf:3: joint 'j2': mimics fixed joint 'j1'");
}
