// Kinematics-only robots (no <inertial>) are simulated with inertials assumed from their geometry: the convex solid
// of a mesh, the exact solid of a primitive, and PyBullet's default where a moving link has no shape.
#include <catch2/catch.hpp>
#include <vector>

#include "robot/model/assumed_inertials.h"
#include "robot/urdf/urdf_loader.h"
#include "sim/hull_solid.h"
#include "sim/world.h"

namespace {

// a two-joint arm with no inertials: a box upper arm, a frame with no shape between, a sphere at the tip, a
// shapeless leaf on its own joint, and a massless tool frame welded to the tip
const char* kArm = R"(<robot name="kin">
  <link name="base"/>
  <link name="upper"><collision><origin xyz="0 0 0.5"/><geometry><box size="0.1 0.2 1"/></geometry></collision></link>
  <link name="frame"/>
  <link name="tip"><visual><geometry><sphere radius="0.1"/></geometry></visual></link>
  <link name="sensor"/>
  <link name="tool"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1000" velocity="2"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="frame"/><origin xyz="0 0 1"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1000" velocity="2"/></joint>
  <joint name="wrist" type="revolute"><parent link="frame"/><child link="tip"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1000" velocity="2"/></joint>
  <joint name="probe" type="continuous"><parent link="tip"/><child link="sensor"/><axis xyz="0 0 1"/></joint>
  <joint name="flange" type="fixed"><parent link="tip"/><child link="tool"/><origin xyz="0 0 0.1"/></joint>
</robot>)";

}  // namespace

TEST_CASE("convex solid of a cube's corners has the cube's volume, centroid and inertia", "[sim][mass]") {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(2.0 * (i & 1), 1.0 * ((i >> 1) & 1), 0.5 * ((i >> 2) & 1));
  points.emplace_back(1.0, 0.5, 0.25);  // an inside point changes nothing
  const auto solid = sim::convexSolid(points);
  REQUIRE(solid.has_value());
  CHECK(solid->mass == Approx(1.0).epsilon(1e-12));  // 2 x 1 x 0.5 m^3 at 1 kg/m^3
  CHECK((solid->X_LI.p - Eigen::Vector3d(1.0, 0.5, 0.25)).norm() < 1e-12);
  const Eigen::Matrix3d expected = robot::Geometry::box(Eigen::Vector3d(2, 1, 0.5)).solidInertia(1.0);
  CHECK((solid->I_I - expected).norm() < 1e-12);
  CHECK_FALSE(sim::convexSolid({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                Eigen::Vector3d(1, 1, 0)})
                  .has_value());  // flat: no volume
}

TEST_CASE("assumed inertials go to moving links from collision, else visual geometry, else PyBullet's default",
          "[sim][mass]") {
  const robot::Model model = robot::loadUrdfString(kArm, "kin.urdf");
  std::vector<std::string> names;
  for (int li : robot::linksNeedingInertials(model)) names.push_back(model.links()[li].name);
  // the frame carries the tip's mass and is left to the simulation's small share; the tool is welded to the tip
  CHECK(names == std::vector<std::string>{"upper", "tip", "sensor"});
  std::vector<std::string> warnings;
  const robot::Model m = sim::withSimulatedInertials(model, {}, warnings);
  const robot::Inertial& upper = *m.links()[m.findLink("upper")].inertial;
  CHECK(upper.mass == Approx(1000 * 0.1 * 0.2 * 1.0));
  CHECK((upper.X_LI.p - Eigen::Vector3d(0, 0, 0.5)).norm() < 1e-15);
  CHECK(upper.I_I.isApprox(robot::Geometry::box(Eigen::Vector3d(0.1, 0.2, 1)).solidInertia(20.0), 1e-12));
  const robot::Inertial& tip = *m.links()[m.findLink("tip")].inertial;
  CHECK(tip.mass == Approx(1000 * 4.0 / 3.0 * M_PI * 0.001));
  const robot::Inertial& sensor = *m.links()[m.findLink("sensor")].inertial;
  CHECK(sensor.mass == robot::kPyBulletDefaultMass);
  CHECK_FALSE(m.links()[m.findLink("frame")].inertial.has_value());
  REQUIRE(warnings.size() == 3);
  CHECK(warnings[0] ==
        "link 'upper' moves but has no <inertial>; simulated as 20 kg, a solid of its collision geometry at 1000 "
        "kg/m^3, as MuJoCo infers it");
  CHECK(warnings[2] ==
        "link 'sensor' moves but has no <inertial>; simulated as 1 kg, PyBullet's default for a link with no shape");

  // unchanged, the robot cannot be simulated; with its inertials it is driven to its target
  CHECK_THROWS_AS(sim::World(model), robot::ModelError);
  sim::World world(m);
  const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.4, -0.7, 0.3, 0.0).finished();
  const sim::DriveResult r = world.driveTo(q, 4.0, 1e-6);
  CHECK((world.jointPositions() - q).cwiseAbs().maxCoeff() < 1e-6);
  (void)r;
  robot::UrdfLoadOptions strict;
  strict.strict = true;
  CHECK_THROWS_WITH(robot::loadUrdfString(kArm, "kin.urdf", strict),
                    "kin.urdf:3: link 'upper' moves but has no <inertial> (the simulation would assume one)");
}

TEST_CASE("a floating base without inertials gets one for its root, and a declared zero mass carries nothing",
          "[sim][mass]") {
  const robot::Model rover = robot::loadUrdfString(R"(<robot name="rover">
    <link name="chassis"><collision><geometry><box size="1 0.5 0.2"/></geometry></collision></link>
    <link name="wheel"><collision><geometry><cylinder radius="0.1" length="0.05"/></geometry></collision></link>
    <joint name="axle" type="continuous"><parent link="chassis"/><child link="wheel"/><axis xyz="0 1 0"/></joint>
  </robot>)");
  CHECK(robot::linksNeedingInertials(rover) == std::vector<int>{1});  // a fixed base needs no mass of its own
  CHECK(robot::linksNeedingInertials(rover, true) == std::vector<int>{0, 1});
  std::vector<std::string> warnings;
  const robot::Model floating = sim::withSimulatedInertials(rover, {}, warnings, true);
  CHECK(floating.links()[0].inertial->mass == Approx(100.0));
  sim::WorldConfig config;
  config.fixed_base = false;
  CHECK_NOTHROW(sim::World(floating, config));

  // a shapeless frame on a joint, carrying only a tool whose <inertial> says 0 kg: the frame gets PyBullet's mass
  const robot::Model tool = robot::loadUrdfString(R"(<robot name="t"><link name="base"/><link name="frame"/>
    <link name="tip"><inertial><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
    </link>
    <joint name="j" type="continuous"><parent link="base"/><child link="frame"/><axis xyz="0 0 1"/></joint>
    <joint name="k" type="continuous"><parent link="frame"/><child link="tip"/><axis xyz="0 0 1"/></joint></robot>)");
  CHECK(robot::linksNeedingInertials(tool) == std::vector<int>{1});
}
