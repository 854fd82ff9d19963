// Moving links without mass: simulated when what they carry has mass (with a warning), refused when nothing does.
#include <catch2/catch.hpp>

#include <algorithm>

#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

using Catch::Matchers::Contains;

namespace {

// base -> (revolute z) massless frame -> (revolute y) a 1 kg arm; `tip_mass` 0 makes the whole chain massless
std::string chain(const char* tip_mass) {
  return std::string(R"(<robot name="chain">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="frame"/>
  <link name="arm"><inertial><origin xyz="0.25 0 0"/><mass value=")") +
         tip_mass + R"("/><inertia ixx="0.001" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="frame"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="5"/></joint>
  <joint name="pitch" type="revolute"><parent link="frame"/><child link="arm"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="5"/></joint>
</robot>)";
}

}  // namespace

TEST_CASE("a massless link that carries mass is simulated with a warning, and a kinematic set is exact",
          "[sim][mass]") {
  const robot::Model model = robot::loadUrdfString(chain("1"), "chain.urdf");
  sim::World world(model);
  REQUIRE(world.warnings().size() == 1);
  CHECK(world.warnings()[0] ==
        "link 'frame' moves but has no mass; given 1e-06 kg (1e-6 of the mass it carries) so that it can be simulated");
  Eigen::VectorXd q(2);
  q << 0.7, -0.4;
  world.setConfiguration(q);
  const std::vector<robot::Pose> X_fk = robot::computeLinkPoses(model, q);
  const std::vector<robot::Pose>& X_sim = world.readLinkPoses();
  for (size_t i = 0; i < X_fk.size(); ++i) {
    CHECK(robot::translationDistance(X_sim[i], X_fk[i]) <= 1e-9);
    CHECK(robot::rotationDistance(X_sim[i], X_fk[i]) <= 1e-9);
  }
  // and the motors drive it there under gravity
  sim::World driven(model);
  driven.setMotorTargets(q);
  for (int i = 0; i < 480; ++i) REQUIRE(driven.step() == sim::StepStatus::Ok);
  CHECK(std::abs(driven.jointPositions()[0] - q[0]) <= 1e-6);
  CHECK(std::abs(driven.jointPositions()[1] - q[1]) <= 1e-6);
}

TEST_CASE("a moving part with no mass anywhere is refused, naming its link", "[sim][mass]") {
  const robot::Model model = robot::loadUrdfString(chain("0"), "chain.urdf");
  CHECK_THROWS_WITH(sim::World(model), Contains("link 'frame', the links fixed to it and everything it carries have no mass"));
}

TEST_CASE("a link whose inertia no rigid body can have is refused by name, and simulated once balanced",
          "[sim][mass]") {
  const robot::Model m = robot::loadUrdfString(R"(<robot name="r"><link name="a"/>
    <link name="slab"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="5" ixy="0" ixz="0" iyz="0"/>
    </inertial></link>
    <joint name="j" type="continuous"><parent link="a"/><child link="slab"/><axis xyz="0 0 1"/></joint></robot>)");
  CHECK_NOTHROW(sim::World(m));  // the loader balanced it
  robot::ModelDef def;
  def.name = m.name();
  for (const robot::Link& l : m.links()) def.links.push_back(l);
  for (const robot::Joint& j : m.joints()) def.joints.push_back(j);
  def.links[1].inertial->I_I = Eigen::Vector3d(1, 1, 5).asDiagonal();  // as a model built in code can have it
  const robot::Model unbalanced = robot::Model::create(def);
  CHECK_THROWS_WITH(sim::World(unbalanced),
                    Catch::StartsWith("link 'slab': its inertia violates the triangle inequality"));
}

TEST_CASE("a pendulum is held by its joint limit when it reaches it, and swings freely short of it", "[sim][limits]") {
  const robot::Model m = robot::loadUrdfString(R"(<robot name="r"><link name="a"/>
    <link name="bob"><inertial><origin xyz="0 0 -1"/><mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="swing" type="revolute"><parent link="a"/><child link="bob"/><axis xyz="0 1 0"/>
      <limit lower="-0.3" upper="0.3" effort="10" velocity="10"/></joint></robot>)");
  sim::WorldConfig c;
  c.joint_motors = false;
  sim::World world(m, c);
  world.setConfiguration(Eigen::VectorXd::Constant(1, 0.25));
  double lowest = 1, highest = -1;
  for (int i = 0; i < 960; ++i) {
    REQUIRE(world.step() == sim::StepStatus::Ok);
    const double q = world.jointPositions()[0];
    lowest = std::min(lowest, q);
    highest = std::max(highest, q);
  }
  // it swings from 0.25 through 0 toward -0.25, beyond which the limit at -0.3 never comes: no contact with it
  CHECK(lowest > -0.3 - 1e-3);
  // pushed past the lower limit's reach it is held at the limit
  world.setConfiguration(Eigen::VectorXd::Constant(1, -0.29));
  world.setJointVelocities(Eigen::VectorXd::Constant(1, -3.0));
  for (int i = 0; i < 240; ++i) REQUIRE(world.step() == sim::StepStatus::Ok);
  CHECK(world.jointPositions()[0] > -0.3 - 0.01);
  CHECK(highest <= 0.26);
}
