// The dynamics check of passive cases: Bullet's joint accelerations against the model's forward dynamics, in the
// case outcome, summary.json and the pass or fail of the case.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <functional>

#include "robot/math/pose.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"
#include "scene_test_util.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"

namespace {

const std::string kArm = std::string(ROBOSANDBOX_ASSETS_DIR) + "/seven_dof_arm.urdf";

scenes::SceneOutcome runPassive(const std::string& extra, scenes::SceneDef* out_scene = nullptr) {
  const scenes::SceneDef scene = scenes::loadSceneString(
      "robot:\n  urdf: " + kArm + "\ncases:\n  - {name: swing, passive: {q: [0, 0.3, 0, -1.2, 0, 1, 0], qvel: "
      "[1, 0, 0, 0.5, 0, 0, 1]}, duration: 0.5" + extra + "}\n",
      "scene.yaml", ".");
  const robot::Model model = robot::loadUrdfFile(kArm);
  scenes::PoseLog log;
  const scenes::SceneOutcome o = scenes::runScene(scene, model, log);
  if (out_scene) *out_scene = scene;
  return o;
}

}  // namespace

TEST_CASE("a passive case compares Bullet's joint accelerations with the model's forward dynamics at its steps",
          "[scenes][dynamics]") {
  scenes::SceneDef scene;
  const scenes::SceneOutcome o = runPassive("", &scene);
  REQUIRE(o.cases.size() == 1);
  const scenes::CaseOutcome& c = o.cases[0];
  CHECK(c.dynamics_steps > 60);  // of 120: the steps near a joint limit are left out
  CHECK(c.dynamics_error >= 0);
  CHECK(c.dynamics_error <= 1e-9);
  CHECK(c.passed(c.dynamics_tolerance));
  CHECK(o.passed);
  const nlohmann::json j = nlohmann::json::parse(scenes::summaryJson(scene, o, "x"));
  CHECK(j["cases"][0]["dynamics_error"].get<double>() == c.dynamics_error);
  CHECK(j["cases"][0]["dynamics_steps"].get<long>() == c.dynamics_steps);
  CHECK(j["cases"][0]["dynamics_tolerance"].get<double>() == 1e-6);
}

TEST_CASE("a passive case fails when the dynamics mismatch is over its dynamics_tolerance", "[scenes][dynamics]") {
  const scenes::SceneOutcome o = runPassive(", dynamics_tolerance: 1e-300");
  REQUIRE(o.cases.size() == 1);
  CHECK(o.cases[0].dynamics_error > 1e-300);
  CHECK_FALSE(o.cases[0].passed(o.cases[0].dynamics_tolerance));
  CHECK_FALSE(o.passed);
}

TEST_CASE("scene loader refuses dynamics_tolerance on a case that is not passive, at its line and column",
          "[scenes][dynamics][loader]") {
  const std::string body = "cases:\n  - {name: a, set: [0, 0, 0], dynamics_tolerance: 1e-6}\n";
  CHECK(scene_test::loadError(scene_test::withRobot(body)) ==
        "scene.yaml:4:51: dynamics_tolerance: applies to passive cases only");
}

namespace {

// runs a passive and a set case of `robot_spec` with one link's inertial replaced as `mistake` says
scenes::SceneOutcome runWithMistake(const std::string& robot_spec, const robot::Model& model, const std::string& link,
                                    const std::string& q, const std::string& qvel,
                                    const std::function<void(robot::Inertial&)>& mistake) {
  scenes::RunControl control;
  control.inertial_override.link = model.findLink(link);
  REQUIRE(control.inertial_override.link >= 0);
  const auto link_index = static_cast<std::size_t>(control.inertial_override.link);
  REQUIRE(model.links()[link_index].inertial);
  control.inertial_override.inertial = *model.links()[link_index].inertial;
  mistake(control.inertial_override.inertial);
  const scenes::SceneDef scene = scenes::loadSceneString(
      "robot:\n  urdf: " + robot_spec + "\ncases:\n  - {name: swing, passive: {q: " + q + ", qvel: " + qvel +
          "}, duration: 0.5}\n  - {name: hold, set: " + q + ", steps: 10}\n",
      "scene.yaml", ".");
  scenes::PoseLog log;
  return scenes::runScene(scene, model, log, control);
}

void requireCaughtAndNamed(const scenes::SceneOutcome& o, const std::string& link) {
  REQUIRE(o.cases.size() == 2);
  CHECK(o.cases[1].checked);
  CHECK(o.cases[1].position_error <= 1e-6);  // the kinematic check passes
  CHECK(o.cases[1].rotation_error <= 1e-6);
  const scenes::CaseOutcome& swing = o.cases[0];
  INFO("dynamics error " << swing.dynamics_error << " over " << swing.dynamics_steps << " steps");
  CHECK(swing.dynamics_error > swing.dynamics_tolerance);
  CHECK_FALSE(o.passed);
  CHECK(swing.dynamics_links == std::vector<std::string>{link});
  // where it first disagreed: a step, its time and the joint whose acceleration differs most there
  CHECK_THAT(swing.dynamics_first, Catch::Matches("step [0-9]+ \\([0-9.e-]+ s\\), joint '[a-z0-9_]+': mismatch .*"));
  CHECK(swing.speed_capped.empty());
}

}  // namespace

TEST_CASE("an inertia handed to Bullet at a wrong origin passes the kinematic check, fails the dynamics check "
          "and is named",
          "[scenes][dynamics]") {
  const robot::Model model = robot::loadUrdfFile(kArm);
  requireCaughtAndNamed(runWithMistake(kArm, model, "link4", "[0, 0.3, 0, -1.2, 0, 1, 0]", "[1, 0, 0, 0.5, 0, 0, 1]",
                                       [](robot::Inertial& in) { in.X_LI.p += Eigen::Vector3d(0.0, 0.02, 0.0); }),
                        "link4");
}

TEST_CASE("an inertia handed to Bullet in a wrongly rotated frame fails the dynamics check and is named",
          "[scenes][dynamics]") {
  const robot::Model model = robot::toyArmModel();
  requireCaughtAndNamed(runWithMistake("toy_arm", model, "link2", "[1.0, 0.5, 0.2]", "[1, -1, 0]",
                                       [](robot::Inertial& in) {
                                         in.X_LI.R = in.X_LI.R * robot::rotationFromRpy(Eigen::Vector3d(0.4, 0, 0.3));
                                       }),
                        "link2");
}

TEST_CASE("joints.csv logs the effort each joint got, a held prismatic joint carrying the weight below it",
          "[scenes][dynamics][log]") {
  const scenes::SceneDef scene = scenes::loadSceneString(
      scene_test::withRobot("cases:\n  - {name: hold, set: [0.3, 0.5, 0.1], steps: 48, log_every: 24}\n"), "s.yaml",
      ".");
  const robot::Model model = robot::toyArmModel();
  scenes::PoseLog log;
  scenes::runScene(scene, model, log);
  const std::string& csv = log.jointsCsv();
  CHECK(csv.rfind("scene,case,step,time,joint,position,velocity,target,effort\n", 0) == 0);
  // the last row of joint3 (prismatic along -z): it holds link3 and the end effector, 1.9 kg, against gravity
  const std::size_t joint3 = csv.find(",hold,48,0.2,joint3,");
  REQUIRE(joint3 != std::string::npos);
  const std::string line = csv.substr(joint3, csv.find('\n', joint3) - joint3);
  const double effort = std::stod(line.substr(line.rfind(',') + 1));
  CHECK(effort == Approx(-1.9 * 9.81).epsilon(1e-6));
  CHECK(csv.find(",hold,0,0,joint1,0.3,0,0.3,\n") != std::string::npos);  // no effort before the first step
}
