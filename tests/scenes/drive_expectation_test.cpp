// The runner's defaults and verdicts for drive cases, which `robosandbox sim` shares: solver iterations scaled with
// the chain, a drive as long as its joints need, and a reason for every joint that did not settle.
#include <catch2/catch.hpp>

#include "robot/urdf/urdf_loader.h"
#include "scenes/batch_loading.h"
#include "scenes/scene_runner.h"

using Catch::Matchers::Contains;

namespace {

// a chain of `joints` revolute joints about y; the last link carries the mass, with the given velocity limit
robot::Model chain(int joints, const char* velocity) {
  std::string xml = "<robot name=\"chain\"><link name=\"l0\"/>";
  for (int i = 1; i <= joints; ++i) {
    xml += "<link name=\"l" + std::to_string(i) + "\"><inertial><origin xyz=\"0.5 0 0\"/><mass value=\"2\"/>" +
           "<inertia ixx=\"0.01\" iyy=\"0.05\" izz=\"0.05\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>" +
           "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" + std::to_string(i - 1) +
           "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0 0 1\"/><axis xyz=\"0 1 0\"/>" +
           "<limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"" + velocity + "\"/></joint>";
  }
  return robot::loadUrdfString(xml + "</robot>");
}

scenes::SceneDef driveScene(const Eigen::VectorXd& q) {
  scenes::SceneDef scene;
  scene.name = "drive";
  scenes::CaseDef c;
  c.name = "reach";
  c.q = q;
  scene.cases.push_back(c);
  return scene;
}

}  // namespace

TEST_CASE("a scene without solver_iterations takes 50 per joint of the robot's longest chain", "[scenes][runner]") {
  for (const auto& [joints, expected] : {std::pair{1, 50}, std::pair{3, 150}, std::pair{7, 350}}) {
    scenes::SceneDef scene = driveScene(Eigen::VectorXd::Zero(joints));
    scenes::prepareRun(scene, chain(joints, "2"), {});
    CHECK(scene.world.solver_iterations == expected);
  }
  scenes::SceneDef given = driveScene(Eigen::VectorXd::Zero(3));
  given.world.solver_iterations = 20;
  scenes::prepareRun(given, chain(3, "2"), {});
  CHECK(given.world.solver_iterations == 20);
}

TEST_CASE("a drive case without a length lasts as long as its slowest joint needs, at least 2 s", "[scenes][runner]") {
  const robot::Model slow = chain(1, "0.5");
  scenes::SceneDef scene = driveScene(Eigen::VectorXd::Constant(1, -1.5));
  scenes::prepareRun(scene, slow, {});
  const scenes::CaseDef& c = scene.cases.front();
  // 1.5 rad at 0.5 rad/s, plus the braking and 1 s to settle: just over 4 s
  CHECK(c.drive_time == Approx(4.0).epsilon(0.01));
  CHECK(c.steps == static_cast<int>(std::ceil(c.drive_time * 240)));
  scenes::PoseLog log;
  const scenes::SceneOutcome out = scenes::runScene(scene, slow, log);
  REQUIRE(out.cases.front().joints.size() == 1);
  CHECK(out.cases.front().joints.front().settled);
  CHECK(out.passed);

  scenes::SceneDef small = driveScene(Eigen::VectorXd::Constant(1, 0.1));
  scenes::prepareRun(small, chain(1, "2"), {});
  CHECK(small.cases.front().steps == 480);
}

TEST_CASE("a drive case cut short names the velocity limit of the joint that did not arrive", "[scenes][runner]") {
  const robot::Model slow = chain(1, "0.5");
  scenes::SceneDef scene = driveScene(Eigen::VectorXd::Constant(1, -1.5));
  scene.cases.front().steps = 240;
  scene.cases.front().length_given = true;
  scenes::prepareRun(scene, slow, {});
  CHECK(scene.cases.front().steps == 240);
  scenes::PoseLog log;
  const scenes::SceneOutcome out = scenes::runScene(scene, slow, log);
  const scenes::CaseOutcome& c = out.cases.front();
  REQUIRE(c.joints.size() == 1);
  CHECK_FALSE(c.joints.front().settled);
  CHECK(c.joints.front().final == Approx(-0.5).margin(0.05));  // 1 s at 0.5 rad/s
  CHECK_THAT(c.joints.front().why, Contains("velocity limit: 1.5 rad at 0.5 a second needs 3 s"));
  CHECK_FALSE(out.passed);
}
