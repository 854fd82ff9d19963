// The reachable workspace: the toy arm's closed form against its samples, the hit-or-miss volume against the
// exact one, and the reachability test on points known to be in or out.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "robot/kinematics/point_reacher.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/analysis/workspace_closed_form.h"

namespace {

robot::WorkspaceDef toyArmDef(const robot::Model& model, int samples, int probes) {
  robot::WorkspaceDef def;
  def.link = model.findLink("end_effector");
  def.samples = samples;
  def.volume_probes = probes;
  return def;
}

// a SCARA arm with its second arm bent off the first at q2 = 0 and a second joint range that includes a fold
robot::Model bentScara() {
  robot::ModelDef d;
  d.name = "bent_scara";
  for (const char* n : {"base", "arm1", "arm2", "tool"}) d.links.push_back(robot::LinkDef{n, {}, {}, {}});
  robot::JointDef j1, j2, j3;
  j1.name = "j1";
  j1.type = robot::JointType::Continuous;
  j1.parent = "base";
  j1.child = "arm1";
  j1.X_PJ = robot::Pose::translation({0.2, -0.1, 0.5});
  j1.axis = {0, 0, 1};
  j2.name = "j2";
  j2.type = robot::JointType::Revolute;
  j2.parent = "arm1";
  j2.child = "arm2";
  j2.X_PJ = robot::Pose::fromRpy({0, 0, 0.7}, {1.0, 0.0, 0.1});
  j2.axis = {0, 0, -1};
  j2.lower = 0.5;
  j2.upper = 4.5;
  j3.name = "j3";
  j3.type = robot::JointType::Prismatic;
  j3.parent = "arm2";
  j3.child = "tool";
  j3.X_PJ = robot::Pose::translation({0.6, 0.3, 0.0});
  j3.axis = {0, 0, 1};
  j3.lower = -0.2;
  j3.upper = 0.4;
  d.joints = {j1, j2, j3};
  return robot::Model::create(d);
}

}  // namespace

TEST_CASE("the toy arm's workspace is the tube sqrt(6.56) <= r <= 3.6, -0.15 <= z <= 1.85 of volume 12.8 pi",
          "[robot][workspace]") {
  const robot::Model model = robot::toyArmModel();
  const auto w = robot::annularWorkspace(model, toyArmDef(model, 1, 0));
  REQUIRE(w.has_value());
  CHECK(w->l1 == Approx(1.6).epsilon(1e-14));
  CHECK(w->l2 == Approx(2.0).epsilon(1e-14));
  CHECK(w->radius_min == Approx(std::sqrt(6.56)).epsilon(1e-14));
  CHECK(w->radius_max == Approx(3.6).epsilon(1e-14));
  CHECK(w->height_min == Approx(-0.15).epsilon(1e-14));
  CHECK(w->height_max == Approx(1.85).epsilon(1e-14));
  CHECK(w->volume() == Approx(12.8 * M_PI).epsilon(1e-13));
  CHECK((w->axis.direction - Eigen::Vector3d::UnitZ()).norm() == 0.0);
  CHECK(w->axis.point.head<2>().norm() == 0.0);
}

TEST_CASE("every sampled end-effector position lies in the closed-form set, and the samples reach its bounds",
          "[robot][workspace]") {
  for (const robot::Model& model : {robot::toyArmModel(), bentScara()}) {
    INFO(model.name());
    robot::WorkspaceDef def = toyArmDef(model, 100000, 0);
    def.link = static_cast<int>(model.links().size()) - 1;
    if (model.name() == "toy_arm") def.link = model.findLink("end_effector");
    const auto w = robot::annularWorkspace(model, def);
    REQUIRE(w.has_value());
    const robot::WorkspaceSamples s = robot::sampleWorkspace(model, def);
    for (const Eigen::Vector3d& p : s.points) REQUIRE(w->contains(p, 1e-12));
    CHECK(s.radius_min == Approx(w->radius_min).margin(2e-3));
    CHECK(s.radius_max == Approx(w->radius_max).margin(2e-3));
    CHECK(s.height_min == Approx(w->height_min).margin(2e-3));
    CHECK(s.height_max == Approx(w->height_max).margin(2e-3));
  }
  // the bent arm's q2 range passes both the straight (q2 = phase) and the folded (q2 = phase + pi) arm, so
  // the radius spans [|l1 - l2|, l1 + l2]
  const robot::Model bent = bentScara();
  robot::WorkspaceDef def;
  def.link = bent.findLink("tool");
  const auto w = robot::annularWorkspace(bent, def);
  REQUIRE(w.has_value());
  CHECK(w->radius_min == Approx(std::abs(w->l1 - w->l2)).margin(1e-12));
  CHECK(w->radius_max == Approx(w->l1 + w->l2).margin(1e-12));
  CHECK(w->phase == Approx(0.7 + std::atan2(0.3, 0.6)).margin(1e-12));
}

TEST_CASE("the hit-or-miss volume of the toy arm's workspace agrees with 12.8 pi within its uncertainty",
          "[robot][workspace]") {
  const robot::Model model = robot::toyArmModel();
  const robot::WorkspaceSamples s = robot::sampleWorkspace(model, toyArmDef(model, 100000, 20000));
  INFO("volume " << s.volume << " +- " << s.volume_std << " (hits " << s.hits << " of " << s.probes << ")");
  CHECK(std::abs(s.volume - 12.8 * M_PI) < 4 * s.volume_std);
  CHECK(s.volume_std < 0.02 * 12.8 * M_PI);
}

TEST_CASE("the reachability test reaches points inside the toy arm's workspace and no point outside it",
          "[robot][workspace]") {
  const robot::Model model = robot::toyArmModel();
  const robot::WorkspaceDef def = toyArmDef(model, 1, 0);
  const auto w = robot::annularWorkspace(model, def);
  REQUIRE(w.has_value());
  robot::PointReacher reacher(model, def.link, def.p_LP, robot::jointLimitRanges(model));
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  int inside = 0, outside = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d x(4 * u(rng), 4 * u(rng), 0.85 + 1.2 * u(rng));
    // start from configurations of the right height and heading, the elbow bent half way either side
    double miss = 1e9;
    for (double q2 : {0.8, -0.8}) {
      const double heading = std::atan2(x.x(), x.y()) - std::atan2(2 * std::sin(q2), 1.6 + 2 * std::cos(q2));
      Eigen::VectorXd q(3);
      q << std::fmod(heading + 4 * M_PI, 2 * M_PI), q2, std::clamp(0.85 - x.z(), -1.0, 1.0);
      miss = std::min(miss, reacher.solve(x, q, 1e-10, 200));
    }
    if (w->contains(x, -1e-3)) {  // clearly inside
      ++inside;
      REQUIRE(miss < 1e-7);
    } else if (!w->contains(x, 1e-3)) {  // clearly outside
      ++outside;
      REQUIRE(miss > 1e-4);
    }
  }
  CHECK(inside > 100);
  CHECK(outside > 100);
}

TEST_CASE("there is no closed form for the 7-DoF arm, nor for the toy arm with less than a full turn of joint1",
          "[robot][workspace]") {
  const robot::Model arm = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  robot::WorkspaceDef def;
  def.link = arm.findLink("end_effector");
  CHECK_FALSE(robot::annularWorkspace(arm, def).has_value());
  const robot::Model toy = robot::toyArmModel();
  robot::WorkspaceDef half = toyArmDef(toy, 1, 0);
  half.ranges = robot::jointLimitRanges(toy);
  half.ranges.upper[0] = M_PI;
  CHECK_FALSE(robot::annularWorkspace(toy, half).has_value());
  half.ranges.upper[0] = -1;  // below the lower bound
  CHECK_THROWS_AS(robot::sampleWorkspace(toy, half), robot::ModelError);
}

TEST_CASE("sampling the workspace is deterministic for a seed and the radius is measured about joint1's axis",
          "[robot][workspace]") {
  const robot::Model model = robot::toyArmModel();
  robot::WorkspaceDef def = toyArmDef(model, 500, 50);
  const robot::WorkspaceSamples a = robot::sampleWorkspace(model, def), b = robot::sampleWorkspace(model, def);
  CHECK(a.points == b.points);
  CHECK(a.hits == b.hits);
  def.seed = 2;
  CHECK(robot::sampleWorkspace(model, def).points != a.points);
  for (const Eigen::Vector3d& p : a.points) REQUIRE(a.axis.radius(p) == Approx(p.head<2>().norm()).margin(1e-12));
}
