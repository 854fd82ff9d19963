#include <catch2/catch.hpp>

#include <cmath>

#include "robot/urdf/urdf_loader.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"
#include "scenes/trajectory.h"
#include "sim/world.h"

namespace {

std::vector<scenes::Waypoint> threePoints() {
  std::vector<scenes::Waypoint> w(3);
  w[0].time = 0.0;
  w[0].q = Eigen::Vector2d(0.0, 1.0);
  w[1].time = 1.0;
  w[1].q = Eigen::Vector2d(1.0, 1.0);
  w[2].time = 3.0;
  w[2].q = Eigen::Vector2d(2.0, -1.0);
  return w;
}

}  // namespace

TEST_CASE("linear trajectories interpolate each segment at its own constant rate", "[scenes][trajectory]") {
  const auto w = threePoints();
  Eigen::VectorXd q(2), qdot(2);
  scenes::sampleTrajectory(w, scenes::Interpolation::Linear, 2.0, q, qdot);
  CHECK(q[0] == Approx(1.5));
  CHECK(q[1] == Approx(0.0));
  CHECK(qdot[0] == Approx(0.5));
  CHECK(qdot[1] == Approx(-1.0));
}

TEST_CASE("cubic trajectories pass through every waypoint and start and end at rest", "[scenes][trajectory]") {
  const auto w = threePoints();
  Eigen::VectorXd q(2), qdot(2);
  for (const auto& p : w) {
    scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, p.time, q, qdot);
    CHECK((q - p.q).norm() < 1e-12);
  }
  scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, 1e-9, q, qdot);
  CHECK(qdot.norm() < 1e-6);
  scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, 3.0 - 1e-9, q, qdot);
  CHECK(qdot.norm() < 1e-6);
  scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, 5.0, q, qdot);  // after the end it holds still
  CHECK((q - w.back().q).norm() == 0.0);
  CHECK(qdot.norm() == 0.0);
}

TEST_CASE("cubic trajectories have continuous rates across waypoints, matching finite differences",
          "[scenes][trajectory]") {
  const auto w = threePoints();
  Eigen::VectorXd a(2), b(2), qa(2), qb(2), qdot(2), dummy(2);
  scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, 1.0 - 1e-7, a, qa);
  scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, 1.0 + 1e-7, b, qb);
  CHECK((qa - qb).norm() < 1e-5);
  for (double t : {0.3, 1.7, 2.6}) {
    scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, t, a, qdot);
    scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, t + 1e-6, b, dummy);
    scenes::sampleTrajectory(w, scenes::Interpolation::Cubic, t - 1e-6, qa, dummy);
    CHECK(((b - qa) / 2e-6 - qdot).norm() < 1e-6);
  }
}

namespace {

// the largest distance of the simulated joints from the waypoints at the waypoints' times, tracking the example
// 7-DoF trajectory with 50 solver iterations, with or without the motors' feed-forward torques
double waypointLag(bool feed_forward) {
  const scenes::SceneDef scene = scenes::loadSceneFile(ROBOSANDBOX_SOURCE_DIR "/scenes/examples/seven_dof_trajectory.yaml");
  const scenes::CaseDef& c = scene.cases.at(0);
  const robot::Model model = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  sim::WorldConfig config = scenes::worldConfigOf(scene);
  config.solver_iterations = 50;
  config.feed_forward = feed_forward;
  sim::World world(model, config);
  world.setConfiguration(c.waypoints.front().q);
  world.setMotorTargets(c.waypoints.back().q);
  Eigen::VectorXd q(model.dof()), qd(model.dof()), qdd(model.dof());
  Eigen::Ref<Eigen::VectorXd> qdd_ref(qdd);
  double lag = 0;
  for (long step = 0; step <= c.steps; ++step) {
    const double t = step * config.timestep;
    scenes::sampleTrajectory(c.waypoints, c.interpolation, t, q, qd, &qdd_ref);
    world.trackMotorTargets(q, qd, &qdd);
    for (const scenes::Waypoint& w : c.waypoints)
      if (std::lround(w.time / config.timestep) == step)
        lag = std::max(lag, (world.jointPositions() - w.q).cwiseAbs().maxCoeff());
    REQUIRE(world.step() == sim::StepStatus::Ok);
  }
  return lag;
}

}  // namespace

TEST_CASE("with feed-forward torques the 7-DoF arm tracks a cubic trajectory within 1e-6 rad at its waypoints",
          "[scenes][trajectory][dynamics]") {
  const double with = waypointLag(true), without = waypointLag(false);
  INFO("lag at the waypoints: " << with << " rad with feed-forward, " << without << " without");
  CHECK(with <= 1e-6);
  CHECK(without > with);
}

TEST_CASE("a cubic trajectory's sampled acceleration is the derivative of its sampled velocity",
          "[scenes][trajectory]") {
  const scenes::SceneDef scene = scenes::loadSceneFile(ROBOSANDBOX_SOURCE_DIR "/scenes/examples/seven_dof_trajectory.yaml");
  const scenes::CaseDef& c = scene.cases.at(0);
  const Eigen::Index n = c.waypoints.front().q.size();
  Eigen::VectorXd q(n), v0(n), v1(n), a(n);
  Eigen::Ref<Eigen::VectorXd> a_ref(a);
  for (double t : {0.3, 1.4, 2.7}) {
    const double h = 1e-6;
    scenes::sampleTrajectory(c.waypoints, c.interpolation, t - h, q, v0);
    scenes::sampleTrajectory(c.waypoints, c.interpolation, t + h, q, v1);
    scenes::sampleTrajectory(c.waypoints, c.interpolation, t, q, v0, &a_ref);
    scenes::sampleTrajectory(c.waypoints, c.interpolation, t - h, q, v0);
    CHECK(((v1 - v0) / (2 * h) - a).cwiseAbs().maxCoeff() <= 1e-6);
  }
}
