// Rotations: the exponential map and its inverse, quaternions and the double cover, distances, and the
// homework's Problem 2 numbers.
#include "robot/math/rotation.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

namespace {

Eigen::Quaterniond randomUnitQuaternion(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

const double kS = 1.0 / std::sqrt(2.0);

}  // namespace

TEST_CASE("skew builds the cross-product matrix and unskew inverts it", "[robot][rotation]") {
  const Eigen::Vector3d w(0.3, -1.2, 2.5), v(-0.7, 0.1, 0.4);
  CHECK((robot::skew(w) * v - w.cross(v)).norm() < 1e-15);
  CHECK((robot::skew(w) + robot::skew(w).transpose()).norm() == 0.0);
  CHECK((robot::unskew(robot::skew(w)) - w).norm() == 0.0);
}

TEST_CASE("exp of exponential coordinates equals the angle-axis rotation, and log inverts it on [0, pi]",
          "[robot][rotation]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), angle(0, M_PI);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double t = k == 0 ? 1e-9 : angle(rng);
    const Eigen::Matrix3d R = robot::expSO3(t * n);
    REQUIRE((R - Eigen::AngleAxisd(t, n).toRotationMatrix()).norm() < 1e-14);
    REQUIRE((robot::logSO3(R) - t * n).norm() < 1e-12);
    REQUIRE((robot::matrixOf(robot::quaternionFromExpCoords(t * n)) - R).norm() < 1e-14);
  }
  CHECK(robot::expSO3(Eigen::Vector3d::Zero()) == Eigen::Matrix3d::Identity());
}

TEST_CASE("exponential coordinates of q and -q differ by 2 pi along one axis and give the same rotation",
          "[robot][rotation]") {
  std::mt19937 rng(4);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Quaterniond q = randomUnitQuaternion(rng);
    const Eigen::Quaterniond mq(-q.coeffs());
    const Eigen::Vector3d w = robot::expCoordsOf(q), wm = robot::expCoordsOf(mq);
    const robot::AxisAngle a = robot::axisAngleOf(q);
    REQUIRE((w - wm - 2 * M_PI * a.axis).norm() < 1e-12);
    REQUIRE((robot::expSO3(w) - robot::expSO3(wm)).norm() < 1e-12);
    REQUIRE((robot::expSO3(w) - robot::matrixOf(q)).norm() < 1e-12);
    // the canonical choice has angle in [0, pi] and is the same for q and -q
    const Eigen::Vector3d c = robot::canonicalExpCoords(w);
    REQUIRE(c.norm() <= M_PI + 1e-15);
    REQUIRE((c - robot::canonicalExpCoords(wm)).norm() < 1e-12);
  }
}

TEST_CASE("the homework's p and q: 90 degrees about x and y, their midpoint of norm 0.866 turns 70.5 degrees",
          "[robot][rotation]") {
  const Eigen::Quaterniond p(kS, kS, 0, 0), q(kS, 0, kS, 0);
  CHECK((robot::expCoordsOf(p) - Eigen::Vector3d(M_PI / 2, 0, 0)).norm() < 1e-15);
  CHECK((robot::expCoordsOf(q) - Eigen::Vector3d(0, M_PI / 2, 0)).norm() < 1e-15);
  CHECK((robot::expCoordsOf(Eigen::Quaterniond(-p.coeffs())) - Eigen::Vector3d(-3 * M_PI / 2, 0, 0)).norm() < 1e-14);
  const Eigen::Vector4d half = 0.5 * (p.coeffs() + q.coeffs());
  CHECK(half.norm() == Approx(std::sqrt(3.0) / 2).epsilon(1e-15));
  const Eigen::Quaterniond r = robot::normalizedQuaternion(Eigen::Quaterniond(half));
  CHECK((r.coeffs() - robot::slerp(p, q, 0.5).coeffs()).norm() < 1e-15);
  const robot::AxisAngle a = robot::axisAngleOf(r);
  CHECK((a.axis - Eigen::Vector3d(kS, kS, 0)).norm() < 1e-15);
  CHECK(a.angle == Approx(2 * std::acos(std::sqrt(2.0 / 3.0))).epsilon(1e-14));
  CHECK(a.angle * 180 / M_PI == Approx(70.5288).margin(1e-4));
  Eigen::Matrix3d M;
  M << 2, 1, 2, 1, 2, -2, -2, 2, 1;
  CHECK((robot::matrixOf(r) - M / 3).norm() < 1e-15);
}

TEST_CASE("exp of a sum differs from the product of exps unless the skew matrices commute", "[robot][rotation]") {
  const Eigen::Vector3d a(M_PI / 2, 0, 0), b(0, M_PI / 2, 0);
  CHECK((robot::expSO3(a + b) - robot::expSO3(a) * robot::expSO3(b)).norm() > 1.0);
  CHECK((robot::skew(a) * robot::skew(b) - robot::skew(b) * robot::skew(a)).norm() > 1.0);
  // parallel vectors commute, and then the identity holds
  const Eigen::Vector3d c(0.3, -0.2, 0.5), d = -2.5 * c;
  CHECK((robot::skew(c) * robot::skew(d) - robot::skew(d) * robot::skew(c)).norm() < 1e-15);
  CHECK((robot::expSO3(c + d) - robot::expSO3(c) * robot::expSO3(d)).norm() < 1e-14);
}

TEST_CASE("composition and inversion of quaternions match the products of their matrices", "[robot][rotation]") {
  std::mt19937 rng(5);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Quaterniond a = randomUnitQuaternion(rng), b = randomUnitQuaternion(rng);
    REQUIRE((robot::matrixOf(robot::composeQuaternions(a, b)) - robot::matrixOf(a) * robot::matrixOf(b)).norm() <
            1e-14);
    REQUIRE((robot::matrixOf(robot::inverseQuaternion(a)) * robot::matrixOf(a) - Eigen::Matrix3d::Identity()).norm() <
            1e-14);
    const Eigen::Quaterniond back = robot::quaternionOf(robot::matrixOf(a));
    REQUIRE(robot::antipodalDistance(back, a) < 1e-14);
    REQUIRE(back.w() >= 0);
  }
  CHECK_THROWS_AS(robot::normalizedQuaternion(Eigen::Quaterniond(0, 0, 0, 0)), std::domain_error);
}

TEST_CASE("slerp moves at constant angular speed along the arc between its ends", "[robot][rotation]") {
  std::mt19937 rng(6);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Quaterniond a = randomUnitQuaternion(rng);
    Eigen::Quaterniond b = randomUnitQuaternion(rng);
    if (a.coeffs().dot(b.coeffs()) < 0) b.coeffs() = -b.coeffs();  // the shorter arc
    const double total = robot::geodesicAngle(a, b);
    for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      const Eigen::Quaterniond s = robot::slerp(a, b, t);
      REQUIRE(std::abs(s.norm() - 1) < 1e-14);
      REQUIRE(robot::geodesicAngle(a, s) == Approx(t * total).margin(1e-12));
    }
  }
}

TEST_CASE("the L2 distance of quaternions tells q from -q, the antipodal-aware one does not", "[robot][rotation]") {
  std::mt19937 rng(8);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Quaterniond a = randomUnitQuaternion(rng), b = randomUnitQuaternion(rng);
    const Eigen::Quaterniond mb(-b.coeffs());
    REQUIRE(robot::geodesicAngle(a, b) == Approx(robot::geodesicAngle(a, mb)).margin(1e-14));
    REQUIRE(robot::antipodalDistance(a, b) == Approx(robot::antipodalDistance(a, mb)).margin(1e-15));
    REQUIRE(robot::antipodalDistance(a, b) == Approx(2 * std::sin(robot::geodesicAngle(a, b) / 4)).margin(1e-14));
    REQUIRE(robot::geodesicAngle(a, b) ==
            Approx(std::acos(
                       std::clamp(((robot::matrixOf(a).transpose() * robot::matrixOf(b)).trace() - 1) / 2, -1.0, 1.0)))
                .margin(1e-7));
  }
  const Eigen::Quaterniond q(kS, kS, 0, 0), mq(-kS, -kS, 0, 0);
  CHECK(robot::quaternionL2Distance(q, mq) == Approx(2.0));
  CHECK(robot::antipodalDistance(q, mq) == 0.0);
  CHECK(robot::geodesicAngle(q, mq) == 0.0);
}
