// A scene's robot.drives: spring-damper drives on named joints, read with their marks, refused for a joint not in
// q where it is written, and applied to every case's world.
#include <catch2/catch.hpp>

#include <cmath>

#include "robot/builtin/toy_arm.h"
#include "scene_test_util.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"
#include "scenes/scene_writer.h"

namespace {

std::string drivenScene(const std::string& drive) {
  return "robot:\n  urdf: toy_arm\n  drives:\n    joint3: " + drive +
         "\ncases:\n  - {name: a, drive: [0.3, 0.2, 0.4], duration: 3}\n";
}

double finalError(const std::string& drive) {
  const scenes::SceneDef scene = scenes::loadSceneString(drivenScene(drive), "scene.yaml", ".");
  const robot::Model model = robot::toyArmModel();
  scenes::PoseLog log;
  const scenes::SceneOutcome o = scenes::runScene(scene, model, log);
  REQUIRE(o.cases.size() == 1);
  return std::abs(o.cases[0].final_q[2] - 0.4);
}

}  // namespace

TEST_CASE("a scene's drives give named joints a spring-damper, which sags under gravity unless compensated",
          "[scenes][drives]") {
  const scenes::SceneDef s = scenes::loadSceneString(
      drivenScene("{stiffness: 2000, damping: 200, force_limit: 500, gravity_compensation: true}"), "scene.yaml", ".");
  REQUIRE(s.drives.size() == 1);
  CHECK(s.drives[0].joint == "joint3");
  CHECK(s.drives[0].drive.stiffness == 2000.0);
  CHECK(s.drives[0].drive.force_limit == 500.0);
  CHECK(s.drives[0].drive.gravity_compensation);
  CHECK(s.drives[0].mark.line == 4);
  // a written scene (a plan's) keeps the drive
  CHECK_THAT(scenes::sceneYaml(s), Catch::Contains("  drives:\n    \"joint3\": {stiffness: 2000, damping: 200, "
                                                   "force_limit: 500, gravity_compensation: true}\n"));
  // the prismatic joint3 carries link3 and the end effector: a 2000 N/m spring sags by their weight over 2000
  CHECK(finalError("{stiffness: 2000, damping: 200}") > 1e-3);
  CHECK(finalError("{stiffness: 2000, damping: 200, gravity_compensation: true}") < 1e-9);
}

TEST_CASE("a scene's drive on a joint not in q or with a negative gain is refused where it is written",
          "[scenes][drives]") {
  const scenes::SceneDef s =
      scenes::loadSceneString("robot:\n  urdf: toy_arm\n  drives:\n    joint9: {stiffness: 1}\ncases:\n"
                              "  - {name: a, set: [0, 0, 0]}\n",
                              "scene.yaml", ".");
  CHECK_THROWS_WITH(scenes::checkSceneAgainstModel(s, robot::toyArmModel()),
                    "scene.yaml:4:5: drives: 'joint9' is not a joint of q (joint1, joint2, joint3)");
  CHECK_THROWS_WITH(scenes::loadSceneString(drivenScene("{stiffness: -1}"), "scene.yaml", "."),
                    Catch::StartsWith("scene.yaml:4:25: stiffness: "));
  CHECK_THROWS_WITH(scenes::loadSceneString(drivenScene("{stifness: 1}"), "scene.yaml", "."),
                    Catch::Contains("'stifness'") && Catch::Contains("stiffness"));
}
