#include <catch2/catch.hpp>

#include "scenes/trajectory.h"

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
