// ManiSkill's controllers on the panda of ../shared/robots (where present): joint targets reached, joint steps
// taken from where the joints are, the end effector moved along the asked direction, the gripper opened and
// closed, and bad controllers and actions refused naming what is wrong.
#include <catch2/catch.hpp>

#include <fstream>
#include <memory>

#include "control/arm_controller.h"
#include "robot/urdf/urdf_loader.h"

using Catch::Contains;

namespace {

const robot::Model* panda() {
  static const std::unique_ptr<robot::Model> model = []() -> std::unique_ptr<robot::Model> {
    const std::string robots = ROBOSANDBOX_SOURCE_DIR "/../shared/robots";
    const std::string urdf = robots + "/example-robot-data/robots/panda_description/urdf/panda.urdf";
    if (!std::ifstream(urdf)) return nullptr;
    robot::UrdfLoadOptions load;
    load.packages.package_paths = {robots};
    return std::make_unique<robot::Model>(robot::loadUrdfFile(urdf, load));
  }();
  return model.get();
}

// the panda's world at 240 Hz, the arm in the middle of its ranges and the gripper open
struct PandaWorld {
  const robot::Model& model;
  std::unique_ptr<sim::World> world;
  Eigen::VectorXd home;
  explicit PandaWorld(const robot::Model& m) : model(m) {
    sim::WorldConfig c;
    c.solver_iterations = 50;
    world = std::make_unique<sim::World>(model, c);
    home = Eigen::VectorXd::Zero(model.dof());
    for (int qi = 0; qi < model.dof(); ++qi) {
      const robot::Joint& j = model.joints()[static_cast<std::size_t>(model.movableJoints()[static_cast<std::size_t>(qi)])];
      home[qi] = 0.5 * (j.lower + j.upper);
    }
    home[finger()] = 0.04;
    world->setConfiguration(home);
  }
  int finger() const { return model.dof() - 1; }  // panda_finger_joint1, last in q
  control::ControllerDef def(control::ControlMode mode) const {
    control::ControllerDef d;
    d.mode = mode;
    d.finger = finger();
    d.tool_link = model.findLink("panda_hand_tcp");
    return d;
  }
};

}  // namespace

TEST_CASE("pd_joint_pos drives the arm to the joint targets and the gripper to the width asked", "[control]") {
  if (!panda()) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  PandaWorld p(*panda());
  control::ArmController c(*p.world, p.def(control::ControlMode::PdJointPos));
  REQUIRE(c.actionSize() == 8);
  CHECK(c.stepsPerAction() == 12);
  CHECK(c.actionLow()[7] == -0.01);
  Eigen::VectorXd action = p.home;
  action.head<7>() += Eigen::VectorXd::Constant(7, 0.3);
  action[7] = 0.02;
  for (int k = 0; k < 40; ++k) REQUIRE(c.step(action) == sim::StepStatus::Ok);  // 2 s
  const Eigen::VectorXd q = p.world->jointPositions();
  CHECK((q.head<7>() - action.head<7>()).cwiseAbs().maxCoeff() < 1e-3);
  CHECK(q[7] == Approx(0.02).margin(1e-3));
}

TEST_CASE("pd_joint_pos holds the panda where it stands within 1e-5 rad, its seven drives stepped together",
          "[control]") {
  if (!panda()) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  PandaWorld p(*panda());
  control::ArmController c(*p.world, p.def(control::ControlMode::PdJointPos));
  for (int k = 0; k < 20; ++k) REQUIRE(c.step(p.home) == sim::StepStatus::Ok);  // 1 s
  CHECK((p.world->jointPositions().head<7>() - p.home.head<7>()).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("pd_joint_delta_pos steps the joints from where they are, at most joint_delta an action", "[control]") {
  if (!panda()) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  PandaWorld p(*panda());
  control::ArmController c(*p.world, p.def(control::ControlMode::PdJointDeltaPos));
  REQUIRE(c.actionSize() == 8);
  Eigen::VectorXd hold = Eigen::VectorXd::Zero(8);
  hold[7] = 1.0;  // open
  for (int k = 0; k < 20; ++k) c.step(hold);
  CHECK((p.world->jointPositions() - p.home).cwiseAbs().maxCoeff() < 1e-3);
  Eigen::VectorXd turn = hold;
  turn[0] = 5.0;  // clipped to 1
  double before = p.world->jointPositions()[0];
  for (int k = 0; k < 5; ++k) {
    c.step(turn);
    const double now = p.world->jointPositions()[0];
    CHECK(now > before);
    CHECK(now - before <= 0.1 + 1e-9);
    CHECK(c.targets()[0] == Approx(before + 0.1));
    before = now;
  }
  // from where the joint is, each target 0.1 ahead: the drive's 0.1 s time constant covers about a third of it
  CHECK(before - p.home[0] > 0.15);
}

TEST_CASE("pd_ee_delta_pose moves the end effector along the asked root-frame direction", "[control]") {
  if (!panda()) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  PandaWorld p(*panda());
  const control::ControllerDef def = p.def(control::ControlMode::PdEeDeltaPose);
  control::ArmController c(*p.world, def);
  REQUIRE(c.actionSize() == 7);
  const robot::Pose X0 = p.world->readLinkPoses()[static_cast<std::size_t>(def.tool_link)];
  Eigen::VectorXd down = Eigen::VectorXd::Zero(7);
  down[2] = -0.5;  // 5 cm down an action
  down[6] = 1.0;
  for (int k = 0; k < 4; ++k) c.step(down);
  for (int k = 0; k < 10; ++k) c.step(Eigen::VectorXd::Unit(7, 6));  // hold and settle
  const robot::Pose X1 = p.world->readLinkPoses()[static_cast<std::size_t>(def.tool_link)];
  const Eigen::Vector3d d = X1.p - X0.p;
  // each action aims 5 cm below where the tool is (at most 20 cm in all); the drives cover part of each
  CHECK(d.z() < -0.05);
  CHECK(d.z() > -0.2 - 1e-3);
  CHECK(d.head<2>().norm() < 5e-3);
  CHECK(Eigen::AngleAxisd(X1.R * X0.R.transpose()).angle() < 0.01);
}

TEST_CASE("the gripper action closes the fingers at -1 and opens them at +1", "[control]") {
  if (!panda()) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  PandaWorld p(*panda());
  control::ArmController c(*p.world, p.def(control::ControlMode::PdJointDeltaPos));
  Eigen::VectorXd a = Eigen::VectorXd::Zero(8);
  a[7] = -1.0;
  for (int k = 0; k < 20; ++k) c.step(a);
  CHECK(p.world->jointPositions()[7] < 1e-3);
  a[7] = 1.0;
  for (int k = 0; k < 20; ++k) c.step(a);
  CHECK(p.world->jointPositions()[7] == Approx(0.04).margin(1e-3));
}

TEST_CASE("a controller whose rate does not divide the simulation's, or a bad action, is refused", "[control]") {
  if (!panda()) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  PandaWorld p(*panda());
  control::ControllerDef def = p.def(control::ControlMode::PdJointDeltaPos);
  def.control_rate = 7.0;
  CHECK_THROWS_WITH(control::ArmController(*p.world, def), Contains("control_rate: 7") && Contains("whole steps"));
  def = p.def(control::ControlMode::PdEeDeltaPose);
  def.tool_link = -1;
  CHECK_THROWS_WITH(control::ArmController(*p.world, def), Contains("tool_link"));
  control::ArmController c(*p.world, p.def(control::ControlMode::PdJointDeltaPos));
  CHECK_THROWS_WITH(c.step(Eigen::VectorXd::Zero(3)), Contains("action: expected 8 values, got 3"));
  CHECK_THROWS_WITH(c.step(Eigen::VectorXd::Constant(8, NAN)), Contains("finite"));
  CHECK(control::controlModeNamed("pd_ee_delta_pose") == control::ControlMode::PdEeDeltaPose);
  CHECK_THROWS_WITH(control::controlModeNamed("pd_ee_pose"), Contains("expected one of pd_joint_pos"));
}
