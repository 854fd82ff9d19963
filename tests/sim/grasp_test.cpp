// Grasping that holds: the panda's hand (../shared/robots, where present) closes its two fingers, one a mimic
// joint, on a 5 cm cube and a 2 cm cylinder of 0.1 kg on the ground with a spring-damper drive of 20 N, lifts it
// 20 cm and holds it for 2 s; the object moves less than 1 mm in the hand's frame while held.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "robot/kinematics/inverse_kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

namespace {

const std::string kRobots = ROBOSANDBOX_SOURCE_DIR "/../shared/robots";
const std::string kPanda = kRobots + "/example-robot-data/robots/panda_description/urdf/panda.urdf";

struct GraspOutcome {
  double closed_width = 0;  // m, the leading finger's joint value once closed
  double lifted = 0;        // m, how far the object rose
  double slip = 0;          // m, how far it moved in the hand's frame over the hold
};

// the hand pointing down with its fingers along world y, its tool point at p
Eigen::VectorXd reach(const robot::Model& model, const Eigen::Vector3d& p, const Eigen::VectorXd& seed) {
  robot::InverseKinematics ik(model, model.findLink("panda_hand_tcp"));
  Eigen::VectorXd q = seed;
  const robot::Pose X_WT = robot::Pose::fromQuaternion(Eigen::Quaterniond(0, 1, 0, 0), p);
  REQUIRE(ik.solve(X_WT, q).converged);
  return q;
}

GraspOutcome graspAndHold(const world::BodyDef& object) {
  robot::UrdfLoadOptions load;
  load.packages.package_paths = {kRobots};
  const robot::Model model = robot::loadUrdfFile(kPanda, load);
  sim::WorldConfig config;
  config.ground.enabled = true;
  sim::World world(model, config);
  const int body = world.addRigidBody(object);
  const int finger = model.dof() - 1;  // panda_finger_joint1; joint2 mimics it
  const Eigen::Vector3d at = object.X_WB.p;
  Eigen::VectorXd home(model.dof());
  home << 0, -0.3, 0, -2.2, 0, 2.0, 0.785, 0.04;
  Eigen::VectorXd above = reach(model, at + Eigen::Vector3d(0, 0, 0.12), home);
  Eigen::VectorXd down = reach(model, at, above);
  Eigen::VectorXd up = reach(model, at + Eigen::Vector3d(0, 0, 0.2), down);
  above[finger] = down[finger] = 0.04;
  up[finger] = 0.0;
  world.setConfiguration(above);
  sim::DriveProperty gripper;
  gripper.stiffness = 1e4;  // N/m
  gripper.damping = 50.0;   // N s/m
  gripper.force_limit = 20.0;  // N per finger
  world.setDriveProperty(finger, gripper);
  const double h = world.config().timestep;
  // cosine-eased joint-space moves, the fingers aimed at `width`
  const auto move = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to, double seconds, double width) {
    const int n = static_cast<int>(std::lround(seconds / h));
    for (int k = 1; k <= n; ++k) {
      const double s = 0.5 - 0.5 * std::cos(M_PI * k / n);
      Eigen::VectorXd q = from + (to - from) * s;
      q[finger] = width;
      world.setMotorTargets(q);
      REQUIRE(world.step() == sim::StepStatus::Ok);
    }
  };
  move(above, down, 1.0, 0.04);
  move(down, down, 0.5, 0.0);  // close
  GraspOutcome out;
  out.closed_width = world.jointPositions()[finger];
  const double z0 = world.readBodyPoses()[body].p.z();
  move(down, up, 1.5, 0.0);  // lift
  const int tcp = model.findLink("panda_hand_tcp");
  const auto inHand = [&] {
    const robot::Pose X_WT = world.readLinkPoses()[tcp];
    return Eigen::Vector3d((X_WT.inverse() * world.readBodyPoses()[body]).p);
  };
  const Eigen::Vector3d held = inHand();
  out.lifted = world.readBodyPoses()[body].p.z() - z0;
  move(up, up, 2.0, 0.0);  // hold
  out.slip = (inHand() - held).norm();
  return out;
}

}  // namespace

TEST_CASE("the panda's hand lifts a 5 cm cube and a 2 cm cylinder 20 cm and holds each with under 1 mm of slip",
          "[sim][grasp]") {
  if (!std::ifstream(kPanda)) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  world::BodyDef cube;
  cube.name = "cube";
  cube.geometry = robot::Geometry::box(Eigen::Vector3d::Constant(0.05));
  cube.mass = 0.1;
  cube.friction = 1.0;
  cube.X_WB.p = Eigen::Vector3d(0.5, 0.0, 0.025);
  const GraspOutcome c = graspAndHold(cube);
  CHECK(c.closed_width == Approx(0.025).margin(5e-4));  // each finger on a face of the cube
  CHECK(c.lifted == Approx(0.2).margin(2e-3));
  CHECK(c.slip < 1e-3);

  world::BodyDef cylinder = cube;
  cylinder.name = "cylinder";
  cylinder.geometry = robot::Geometry::cylinder(0.01, 0.05);
  const GraspOutcome y = graspAndHold(cylinder);
  CHECK(y.closed_width == Approx(0.01).margin(5e-4));
  CHECK(y.lifted == Approx(0.2).margin(2e-3));
  CHECK(y.slip < 1e-3);
}
