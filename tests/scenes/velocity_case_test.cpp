// Velocity cases and floating bases in scene files: what the loader reads, what the check refuses, how they run.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

#include "robot/urdf/urdf_loader.h"
#include "scene_test_util.h"
#include "scenes/pose_log.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"

using scene_test::loadError;

namespace {

const std::string kCarHeader = "robot:\n  urdf: " ROBOSANDBOX_ASSETS_DIR "/toy_car.urdf\n  fixed_base: false\n";

const robot::Model& toyCar() {
  static const robot::Model car = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/toy_car.urdf");
  return car;
}

// the message of the SceneError the check against the toy car throws, "passed" if none
std::string carCheckError(const std::string& cases) {
  const scenes::SceneDef scene = scenes::loadSceneString(kCarHeader + cases, "car.yaml", ".");
  try {
    scenes::checkSceneAgainstModel(scene, toyCar());
    return "passed";
  } catch (const scenes::SceneError& e) {
    return e.what();
  }
}

}  // namespace

TEST_CASE("scene loader reads a velocity case's driven, held and free joints and a floating base", "[scenes][loader]") {
  const scenes::SceneDef scene = scenes::loadSceneString(kCarHeader + R"(  friction: 0.9
cases:
  - name: turn
    velocity:
      qvel: {rear_left_wheel_joint: 8, rear_right_wheel_joint: 2*pi}
      q: {front_steering_joint: 0.25}
      free: [front_left_wheel_joint, front_right_wheel_joint]
    duration: 1
)",
                                                         "car.yaml", ".");
  CHECK_FALSE(scene.world.fixed_base);
  CHECK(scene.world.link_friction == 0.9);
  REQUIRE(scene.cases.size() == 1);
  const scenes::CaseDef& c = scene.cases[0];
  CHECK(c.mode == scenes::CaseMode::Velocity);
  REQUIRE(c.velocities.size() == 2);
  CHECK(c.velocities[1].joint == "rear_right_wheel_joint");
  CHECK(c.velocities[1].value == 2 * M_PI);
  CHECK(c.velocities[1].mark.line == 8);
  REQUIRE(c.holds.size() == 1);
  CHECK(c.holds[0].value == 0.25);
  REQUIRE(c.free.size() == 2);
  CHECK(c.free[0].joint == "front_left_wheel_joint");
  CHECK(c.check);
  CHECK(scenes::loadSceneString("robot: {urdf: toy_arm}\ncases: [{name: a, set: [0, 0, 0]}]\n", "a.yaml", ".")
            .world.fixed_base);
}

TEST_CASE("scene loader refuses a velocity case without driven joints and a fixed_base that is not a boolean",
          "[scenes][loader]") {
  CHECK(loadError(kCarHeader + "cases:\n  - {name: v, velocity: {q: {front_steering_joint: 0}}}\n") ==
        "scene.yaml:5:25: missing required key 'qvel' in velocity");
  CHECK(loadError(kCarHeader + "cases:\n  - {name: v, velocity: {qvel: {}}}\n") ==
        "scene.yaml:5:32: qvel: expected at least one joint and its velocity");
  CHECK(loadError(kCarHeader + "cases:\n  - {name: v, velocity: {qvel: [1, 2]}}\n") ==
        "scene.yaml:5:32: qvel: expected a mapping of names to values, got a sequence");
  CHECK(loadError(kCarHeader + "cases:\n  - {name: v, velocity: {qvel: {a: 1, a: 2}}}\n") ==
        "scene.yaml:5:39: qvel: 'a' is given twice (first at line 5)");
  CHECK(loadError(kCarHeader + "cases:\n  - {name: v, velocity: {qvel: {a: fast}}}\n") ==
        "scene.yaml:5:36: qvel.a: expected a number, got 'fast'");
  CHECK(loadError("robot: {urdf: toy_arm, fixed_base: maybe}\ncases: [{name: a, set: [0, 0, 0]}]\n")
            .find("scene.yaml:1:36: fixed_base: ") == 0);
}

TEST_CASE("scene check names an unknown joint of a velocity case and suggests the closest", "[scenes][loader]") {
  CHECK(carCheckError("cases:\n  - {name: v, velocity: {qvel: {rear_left_wheel_jiont: 5}}}\n") ==
        "car.yaml:5:33: case 'v': velocity.qvel: no movable joint 'rear_left_wheel_jiont' in toy_car (did you mean "
        "'rear_left_wheel_joint'?)");
  CHECK(carCheckError("cases:\n  - {name: v, velocity: {qvel: {rear_left_wheel_joint: 5}, free: [axle]}}\n") ==
        "car.yaml:5:67: case 'v': velocity.free: no movable joint 'axle' in toy_car (movable joints: "
        "front_steering_joint, front_left_wheel_joint, front_right_wheel_joint, rear_left_wheel_joint, "
        "rear_right_wheel_joint)");
}

TEST_CASE("scene check refuses a joint given two commands and a held position outside its limits",
          "[scenes][loader]") {
  CHECK(carCheckError("cases:\n  - name: v\n    velocity:\n      qvel: {rear_left_wheel_joint: 5}\n"
                      "      free: [rear_left_wheel_joint]\n") ==
        "car.yaml:8:14: case 'v': velocity.free: joint 'rear_left_wheel_joint' is already given a command at line "
        "7; give each joint one of qvel, q or free");
  CHECK(carCheckError("cases:\n  - {name: v, velocity: {qvel: {rear_left_wheel_joint: 5}, q: {front_steering_joint: "
                      "0.8}}}\n") ==
        "car.yaml:5:86: case 'v': velocity.q: joint 'front_steering_joint' value 0.8 is outside its limits [-0.6, "
        "0.6]");
  CHECK(carCheckError("cases:\n  - {name: v, velocity: {qvel: {rear_left_wheel_joint: 50}}}\n") == "passed");
}

TEST_CASE("scene check refuses a floating base without mass at its fixed_base key", "[scenes][loader]") {
  const robot::Model ghost = robot::loadUrdfString(
      R"(<robot name="g"><link name="root"/><link name="arm"><inertial><mass value="1"/><inertia ixx="1" iyy="1"
      izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link><joint name="j" type="revolute"><parent link="root"/>
      <child link="arm"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)");
  const scenes::SceneDef scene = scenes::loadSceneString(
      "robot:\n  urdf: toy_arm\n  fixed_base: false\ncases: [{name: a, set: [0]}]\n", "g.yaml", ".");
  CHECK_THROWS_WITH(scenes::checkSceneAgainstModel(scene, ghost),
                    "g.yaml:3:15: fixed_base: false needs a root with mass, and g's root link 'root' and the links "
                    "fixed to it have none");
}

TEST_CASE("a velocity case drives its wheels, holds its steering and checks the car against FK from its base",
          "[scenes][runner]") {
  scenes::SceneDef scene = scenes::loadSceneString(kCarHeader + R"(  base: {position: [0, 0, 0.41]}
world: {ground: {height: 0, friction: 1.0}}
cases:
  - name: roll
    velocity:
      qvel: {rear_left_wheel_joint: 10, rear_right_wheel_joint: 10}
      q: {front_steering_joint: 0.2}
      free: [front_left_wheel_joint, front_right_wheel_joint]
    duration: 2
    log_every: 48
)",
                                                   "car.yaml", ".");
  scenes::checkSceneAgainstModel(scene, toyCar());
  scenes::PoseLog log;
  const scenes::SceneOutcome out = scenes::runScene(scene, toyCar(), log, {});
  REQUIRE(out.cases.size() == 1);
  const scenes::CaseOutcome& c = out.cases[0];
  CHECK(c.passed(1e-6));
  CHECK(c.checked);
  CHECK(c.position_error < 1e-6);
  CHECK(c.consistency_error < 1e-6);
  // the held steering is the target; the driven and free wheels have none
  CHECK(c.target[0] == 0.2);
  for (int k = 1; k < 5; ++k) CHECK(std::isnan(c.target[k]));
  // it drove forward and to the left, on its wheels
  const robot::Pose& X_WB = c.final_X_WL[toyCar().rootLink()];
  CHECK(X_WB.p.x() > 2.0);
  CHECK(X_WB.p.y() > 0.1);
  CHECK(X_WB.p.z() == Approx(0.41).margin(0.02));
  const nlohmann::json target = nlohmann::json::parse(scenes::summaryJson(scene, out, "x"))["cases"][0]["target"];
  CHECK(target == nlohmann::json::parse("[0.2, null, null, null, null]"));
}
