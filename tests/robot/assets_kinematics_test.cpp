// The robots in assets/: they load, their poses at known configurations are the published ones, and every
// link's Jacobians match central differences of forward kinematics at 1000 random configurations.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "model_samples.h"
#include "robot/kinematics/jacobian.h"
#include "robot/urdf/urdf_loader.h"

namespace {

robot::Model asset(const std::string& name) { return robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/" + name + ".urdf"); }

double worstJacobianError(const robot::Model& model, int n) {
  std::mt19937 rng(99);
  robot::JacobianData data(model);
  robot::Matrix6Xd J(6, model.dof());
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q = test_models::randomConfiguration(model, rng);
    robot::updateKinematics(model, q, data);
    const std::vector<robot::Pose>& X = data.kinematics.X_WL;
    std::vector<std::vector<test_models::PoseDerivative>> d;
    for (int i = 0; i < model.dof(); ++i) d.push_back(test_models::poseDerivatives(model, q, i));
    for (int l = 0; l < static_cast<int>(X.size()); ++l) {
      robot::linkJacobian(model, data, l, robot::TwistFrame::Space, J);
      robot::Matrix6Xd Jb(6, model.dof());
      robot::linkJacobian(model, data, l, robot::TwistFrame::Body, Jb);
      for (int i = 0; i < model.dof(); ++i) {
        const Eigen::Vector3d w = test_models::vee(d[i][l].dR * X[l].R.transpose());
        Eigen::Matrix<double, 6, 1> s, b;
        s << d[i][l].dp - w.cross(X[l].p), w;
        b << X[l].R.transpose() * d[i][l].dp, X[l].R.transpose() * w;
        worst = std::max({worst, (J.col(i) - s).cwiseAbs().maxCoeff(), (Jb.col(i) - b).cwiseAbs().maxCoeff()});
      }
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("the 7-DoF arm at q = 0 has its flange at (0.088, 0, 0.926) pointing down, as its DH table gives",
          "[robot][assets]") {
  const robot::Model arm = asset("seven_dof_arm");
  REQUIRE(arm.dof() == 7);
  const auto X = robot::computeLinkPoses(arm, Eigen::VectorXd::Zero(7));
  const robot::Pose& flange = X[arm.findLink("flange")];
  CHECK((flange.p - Eigen::Vector3d(0.088, 0, 0.926)).norm() < 1e-15);
  CHECK((flange.R - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm() < 1e-15);
  // the tool point 0.1034 further along the flange's z axis, the hand turned -45 degrees about it
  CHECK((X[arm.findLink("end_effector")].p - Eigen::Vector3d(0.088, 0, 0.926 - 0.1034)).norm() < 1e-15);
}

TEST_CASE("the toy car is a tree: the front wheels hang from the steering link, which turns about a tilted axis",
          "[robot][assets]") {
  const robot::Model car = asset("toy_car");
  REQUIRE(car.dof() == 5);
  const int steering = car.findLink("front_steering");
  CHECK(car.links()[steering].child_joints.size() == 2);
  CHECK(car.links()[car.rootLink()].child_joints.size() == 3);
  // steering by 0.5 rad swings the front left wheel about the kingpin axis through (0.8, 0, -0.15)
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  q[0] = 0.5;
  const auto X = robot::computeLinkPoses(car, q);
  const Eigen::Vector3d axis(-std::sin(10 * M_PI / 180), 0, std::cos(10 * M_PI / 180)), pivot(0.8, 0, -0.15);
  const Eigen::Vector3d expected = pivot + Eigen::AngleAxisd(0.5, axis) * Eigen::Vector3d(0, 0.6, -0.1);
  CHECK((X[car.findLink("front_left_wheel")].p - expected).norm() < 1e-15);
  // the wheels spin about the body's y axis
  CHECK((X[car.findLink("rear_left_wheel")].R.col(2) - Eigen::Vector3d::UnitY()).norm() < 1e-15);
}

TEST_CASE("space and body jacobians of every link of the 7-DoF arm and the toy car match central differences",
          "[robot][jacobian][assets]") {
  for (const char* name : {"seven_dof_arm", "toy_car", "toy_arm"}) {
    const double worst = worstJacobianError(asset(name), 1000);
    INFO(name << ": largest difference " << worst);
    CHECK(worst <= 1e-12);
  }
}
