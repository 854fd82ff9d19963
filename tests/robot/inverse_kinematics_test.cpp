// Inverse kinematics: full poses and positions reached within the limits from the zero seed, the seed's own
// solution kept, mimic limits obeyed, unreachable targets reported, and bad input refused.
#include <catch2/catch.hpp>

#include <random>

#include "model_samples.h"
#include "robot/kinematics/inverse_kinematics.h"
#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"

using Catch::Matchers::Contains;
using test_models::randomConfiguration;

namespace {

robot::Model sevenDof() { return robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf"); }

int tipOf(const robot::Model& model) { return static_cast<int>(model.links().size()) - 1; }

robot::Pose poseAt(const robot::Model& model, int link, const Eigen::VectorXd& q) {
  return robot::computeLinkPoses(model, q)[static_cast<std::size_t>(link)];
}

bool withinLimits(const robot::Model& model, const Eigen::VectorXd& q) {
  for (int ji : model.movableJoints()) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
    if (j.limited() && (q[j.q_index] < j.lower - 1e-12 || q[j.q_index] > j.upper + 1e-12)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("inverse kinematics reaches full poses of the 7-DoF arm from the zero seed within the limits",
          "[robot][ik]") {
  const robot::Model model = sevenDof();
  const int tip = tipOf(model);
  robot::InverseKinematics ik(model, tip);
  std::mt19937 rng(7);
  int converged = 0;
  const int targets = 300;
  for (int k = 0; k < targets; ++k) {
    const robot::Pose X_goal = poseAt(model, tip, randomConfiguration(model, rng));
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
    const robot::IkResult r = ik.solve(X_goal, q);
    CHECK(withinLimits(model, q));
    if (!r.converged) continue;
    ++converged;
    // the answer's own forward kinematics is at the target, as the result says
    const robot::Pose X = poseAt(model, tip, q);
    CHECK(robot::translationDistance(X, X_goal) <= 1e-6);
    CHECK(robot::rotationDistance(X, X_goal) <= 1e-6);
    CHECK(r.position_error == Approx(robot::translationDistance(X, X_goal)).margin(1e-12));
  }
  CHECK(converged >= targets - 1);
}

TEST_CASE("position-only inverse kinematics reaches the point in any orientation", "[robot][ik]") {
  const robot::Model model = sevenDof();
  const int tip = tipOf(model);
  robot::IkOptions options;
  options.position_only = true;
  robot::InverseKinematics ik(model, tip, options);
  std::mt19937 rng(3);
  for (int k = 0; k < 50; ++k) {
    robot::Pose X_goal = poseAt(model, tip, randomConfiguration(model, rng));
    X_goal.R = Eigen::Matrix3d::Identity();  // ignored
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
    const robot::IkResult r = ik.solve(X_goal, q);
    REQUIRE(r.converged);
    CHECK((poseAt(model, tip, q).p - X_goal.p).norm() <= 1e-6);
  }
}

TEST_CASE("inverse kinematics keeps the solution next to a seed that is near it", "[robot][ik]") {
  const robot::Model model = sevenDof();
  const int tip = tipOf(model);
  robot::InverseKinematics ik(model, tip);
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q_goal = randomConfiguration(model, rng);
    Eigen::VectorXd q = q_goal + Eigen::VectorXd::Constant(model.dof(), 0.02);
    const robot::IkResult r = ik.solve(poseAt(model, tip, q_goal), q);
    REQUIRE(r.converged);
    CHECK(r.attempts == 1);
    CHECK((q - q_goal).lpNorm<Eigen::Infinity>() < 0.1);  // the seed's branch, not another arm configuration
  }
}

TEST_CASE("inverse kinematics answers the nearest of several converged restarts", "[robot][ik]") {
  const robot::Model model = sevenDof();
  const int tip = tipOf(model);
  robot::IkOptions one, many;
  many.candidates = 8;  // the same random starts as `one`, the first eight that converge compared
  robot::InverseKinematics ik_one(model, tip, one), ik_many(model, tip, many);
  std::mt19937 rng(5);
  int compared = 0;
  for (int k = 0; k < 200 && compared < 5; ++k) {
    const robot::Pose X_goal = poseAt(model, tip, randomConfiguration(model, rng));
    const Eigen::VectorXd seed = randomConfiguration(model, rng);
    Eigen::VectorXd q1 = seed, q8 = seed;
    const robot::IkResult r1 = ik_one.solve(X_goal, q1), r8 = ik_many.solve(X_goal, q8);
    if (r1.attempts == 1) continue;  // the seed's own descent converged (for both alike)
    REQUIRE(r1.converged);
    REQUIRE(r8.converged);
    ++compared;
    CHECK((q8 - seed).lpNorm<Eigen::Infinity>() <= (q1 - seed).lpNorm<Eigen::Infinity>() + 1e-12);
    CHECK(r8.attempts >= r1.attempts);
  }
  CHECK(compared == 5);
}

TEST_CASE("inverse kinematics reports a target out of reach as not converged, with its errors", "[robot][ik]") {
  const robot::Model model = sevenDof();
  const int tip = tipOf(model);
  robot::IkOptions options;
  options.restarts = 3;
  robot::InverseKinematics ik(model, tip, options);
  robot::Pose X_far = poseAt(model, tip, Eigen::VectorXd::Zero(model.dof()));
  X_far.p.x() += 100.0;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  const robot::IkResult r = ik.solve(X_far, q);
  CHECK_FALSE(r.converged);
  CHECK(r.attempts == 4);
  CHECK(r.position_error > 90.0);
  CHECK(withinLimits(model, q));
}

TEST_CASE("inverse kinematics keeps a mimic joint within its own limits through its leader", "[robot][ik]") {
  // a slider whose follower moves twice as far with limits [0, 0.2]: the leader is held to [0, 0.1]
  const robot::Model model = robot::loadUrdfString(R"(<robot name="pair">
  <link name="base"/><link name="a"/><link name="b"/>
  <joint name="lead" type="prismatic"><parent link="base"/><child link="a"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="follow" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="1" velocity="1"/><mimic joint="lead" multiplier="2"/></joint>
</robot>)");
  robot::IkOptions options;
  options.position_only = true;
  robot::InverseKinematics ik(model, model.findLink("b"), options);
  CHECK(ik.lower()[0] == 0.0);
  CHECK(ik.upper()[0] == Approx(0.1));
  robot::Pose X_goal;
  X_goal.p = Eigen::Vector3d(0.24, 0, 0);  // 3 x 0.08
  Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
  REQUIRE(ik.solve(X_goal, q).converged);
  CHECK(q[0] == Approx(0.08).margin(1e-6));
  X_goal.p.x() = 0.6;  // 3 x 0.2: the follower's limit stops the leader at 0.1
  CHECK_FALSE(ik.solve(X_goal, q).converged);
  CHECK(q[0] == Approx(0.1).margin(1e-9));
}

TEST_CASE("inverse kinematics refuses floating joints, bad options, seeds and targets", "[robot][ik]") {
  // an arm carrying an object on a floating joint
  const robot::Model free_body = robot::loadUrdfString(
      "<robot name=\"carrier\"><link name=\"base\"/><link name=\"arm\"/><link name=\"object\"/>"
      "<joint name=\"shoulder\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/>"
      "<axis xyz=\"0 1 0\"/></joint><joint name=\"f\" type=\"floating\"><parent link=\"arm\"/>"
      "<child link=\"object\"/></joint></robot>");
  CHECK_THROWS_WITH(robot::InverseKinematics(free_body, free_body.findLink("object")),
                    Contains("joint 'f' is floating"));
  const robot::Model model = sevenDof();
  CHECK_THROWS_WITH(robot::InverseKinematics(model, 99), Contains("link index 99 out of range"));
  robot::IkOptions bad;
  bad.position_tolerance = 0;
  CHECK_THROWS_WITH(robot::InverseKinematics(model, 1, bad), Contains("tolerances must be > 0"));
  robot::InverseKinematics ik(model, tipOf(model));
  Eigen::VectorXd short_seed = Eigen::VectorXd::Zero(2);
  CHECK_THROWS_WITH(ik.solve(robot::Pose(), short_seed), Contains("expected a seed of 7 joint values, got 2"));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  robot::Pose nan;
  nan.p.x() = std::nan("");
  CHECK_THROWS_WITH(ik.solve(nan, q), Contains("not finite"));
}
