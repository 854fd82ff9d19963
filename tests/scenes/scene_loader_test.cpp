#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "robot/builtin/toy_arm.h"
#include "scene_test_util.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"
#include "render/camera.h"  // the renderer's image size limit only, which the loader must match

using scene_test::loadError;
using scene_test::withRobot;

namespace {

// a scene with every key of the schema; the line numbers matter to the tests below
const char* const kFullScene = R"(name: toy_arm_fig2
robot:
  urdf: toy_arm
  base: {position: [0.5, -1, 0.25], rpy: [0, 0, pi/2]}
world:
  gravity: [0, 0, -9.81]
  timestep: 0.004166666666666667
  solver_iterations: 50
  ground: {height: -0.5, friction: 0.8}
bodies:
  - name: box1
    shape: box
    size: [0.2, 0.3, 0.4]
    mass: 1.5
    position: [1, 0, 2]
    rpy: [0, 0, 0]
    velocity: [0.1, 0, 0]
    angular_velocity: [0, 0, 1]
    friction: 0.5
    restitution: 0.25
    color: [0.8, 0.2, 0.2, 1]
  - {name: ball, shape: sphere, radius: 0.1, position: [2, 0, 1], quaternion: [0, 0, 0, 1]}
  - {name: can, shape: cylinder, radius: 0.1, length: 0.3}
  - {name: pill, shape: capsule, radius: 0.05, length: 0.2, color: [0.1, 0.2, 0.3]}
cases:
  - name: home
    set: [0, 0, 0]
    steps: 1
  - name: reach
    drive: [0, pi/4, 0.7]
    start: [0, 0, 0]
    duration: 2.0
  - name: sweep
    trajectory:
      interpolation: linear
      waypoints:
        - {time: 0, q: [0, 0, 0]}
        - {time: 1.5, q: [pi, pi/4, 0.5]}
    duration: 2.0
    log_every: 12
    snapshots: {times: [0.5, 1.0], every: 6, at_end: true}
  - name: fall
    passive: {q: [0, 0, 0], qvel: [1, 0, 0]}
    duration: 1.0
    check: false
    tolerance: 1e-6
cameras:
  - {name: front, position: [6.5, -6.5, 5], look_at: [0, 1.2, 1], up: [0, 0, 1], fov: 45, width: 640, height: 480}
output:
  links: [base, link1, link2, link3, end_effector, left_pad, right_pad]
  joint_states: false
  analytic: false
  images: false
  print_poses: true
)";

// one valid case, for scenes whose other sections are under test
const char* const kOneCase = "cases:\n  - {name: a, set: [0, 0, 0]}\n";

bool sameMark(scenes::SourceMark m, int line, int column) { return m.line == line && m.column == column; }

}  // namespace

TEST_CASE("scene loader reads every key of a full scene with exact values", "[scenes][loader]") {
  const scenes::SceneDef s = scenes::loadSceneString(kFullScene, "scene.yaml", ".");
  CHECK(s.name == "toy_arm_fig2");
  CHECK(s.source == "scene.yaml");
  CHECK(s.robot == "toy_arm");
  CHECK(sameMark(s.robot_mark, 3, 9));
  CHECK(s.X_WR.p == Eigen::Vector3d(0.5, -1, 0.25));
  CHECK(s.X_WR.R.isApprox(robot::rotationFromRpy(Eigen::Vector3d(0, 0, M_PI / 2)), 1e-15));
  CHECK(scenes::worldConfigOf(s).X_WR.p == s.X_WR.p);
  CHECK(s.world.gravity == Eigen::Vector3d(0, 0, -9.81));
  CHECK(s.world.timestep == 0.004166666666666667);
  CHECK(s.world.solver_iterations == 50);
  CHECK(s.world.ground.enabled);
  CHECK(s.world.ground.height == -0.5);
  CHECK(s.world.ground.friction == 0.8);

  REQUIRE(s.bodies.size() == 4);
  const world::BodyDef& box = s.bodies[0];
  CHECK(box.name == "box1");
  CHECK(box.geometry.type == robot::GeometryType::Box);
  CHECK(box.geometry.box_size == Eigen::Vector3d(0.2, 0.3, 0.4));
  CHECK(box.mass == 1.5);
  CHECK(box.X_WB.p == Eigen::Vector3d(1, 0, 2));
  CHECK(box.X_WB.R == Eigen::Matrix3d::Identity());
  CHECK(box.v_WB == Eigen::Vector3d(0.1, 0, 0));
  CHECK(box.w_WB == Eigen::Vector3d(0, 0, 1));
  CHECK(box.friction == 0.5);
  CHECK(box.restitution == 0.25);
  CHECK(box.rgba == Eigen::Vector4d(0.8, 0.2, 0.2, 1));
  CHECK(s.bodies[1].geometry.type == robot::GeometryType::Sphere);
  CHECK(s.bodies[1].geometry.radius == 0.1);
  CHECK(s.bodies[1].mass == 1.0);  // the default
  CHECK(s.bodies[1].X_WB.R.isApprox(robot::rotationAboutAxis(Eigen::Vector3d::UnitZ(), M_PI), 1e-15));
  CHECK(s.bodies[2].geometry.type == robot::GeometryType::Cylinder);
  CHECK(s.bodies[2].geometry.radius == 0.1);
  CHECK(s.bodies[2].geometry.length == 0.3);
  CHECK(s.bodies[3].geometry.type == robot::GeometryType::Capsule);
  CHECK(s.bodies[3].geometry.radius == 0.05);
  CHECK(s.bodies[3].geometry.length == 0.2);
  CHECK(s.bodies[3].rgba == Eigen::Vector4d(0.1, 0.2, 0.3, 1));

  REQUIRE(s.cases.size() == 4);
  const scenes::CaseDef& home = s.cases[0];
  CHECK(home.name == "home");
  CHECK(home.mode == scenes::CaseMode::Set);
  CHECK(home.q == Eigen::Vector3d(0, 0, 0));
  CHECK(home.steps == 1);
  CHECK(home.check);
  CHECK(sameMark(home.mark, 26, 5));
  CHECK(sameMark(home.q_mark, 27, 10));
  REQUIRE(home.q_value_marks.size() == 3);
  CHECK(sameMark(home.q_value_marks[2], 27, 17));

  const scenes::CaseDef& reach = s.cases[1];
  CHECK(reach.mode == scenes::CaseMode::Drive);
  CHECK(reach.q == Eigen::Vector3d(0, M_PI / 4, 0.7));
  CHECK(reach.start == Eigen::Vector3d(0, 0, 0));
  CHECK(sameMark(reach.start_mark, 31, 12));
  CHECK(reach.steps == 480);
  CHECK(reach.log_every == 0);
  CHECK(reach.tolerance == 1e-6);

  const scenes::CaseDef& sweep = s.cases[2];
  CHECK(sweep.mode == scenes::CaseMode::Trajectory);
  CHECK(sweep.interpolation == scenes::Interpolation::Linear);
  REQUIRE(sweep.waypoints.size() == 2);
  CHECK(sweep.waypoints[0].time == 0.0);
  CHECK(sweep.waypoints[1].time == 1.5);
  CHECK(sweep.waypoints[1].q == Eigen::Vector3d(M_PI, M_PI / 4, 0.5));
  CHECK(sameMark(sweep.waypoints[1].mark, 38, 11));
  CHECK(sweep.steps == 480);
  CHECK(sweep.log_every == 12);
  CHECK(sweep.snapshot_times == std::vector<double>{0.5, 1.0});
  CHECK(sweep.snapshot_every == 6);
  CHECK(sweep.snapshot_at_end);

  const scenes::CaseDef& fall = s.cases[3];
  CHECK(fall.mode == scenes::CaseMode::Passive);
  CHECK(fall.q == Eigen::Vector3d(0, 0, 0));
  CHECK(fall.qvel == Eigen::Vector3d(1, 0, 0));
  CHECK(fall.steps == 240);
  CHECK_FALSE(fall.check);
  CHECK(fall.tolerance == 1e-6);

  REQUIRE(s.cameras.size() == 1);
  const world::CameraDef& cam = s.cameras[0];
  CHECK(cam.name == "front");
  CHECK(cam.position == Eigen::Vector3d(6.5, -6.5, 5));
  CHECK(cam.look_at == Eigen::Vector3d(0, 1.2, 1));
  CHECK(cam.up == Eigen::Vector3d(0, 0, 1));
  CHECK(cam.fov_y_deg == 45.0);
  CHECK(cam.width == 640);
  CHECK(cam.height == 480);

  CHECK(s.output.links == std::vector<std::string>(robot::kToyArmFigureLinks.begin(), robot::kToyArmFigureLinks.end()));
  REQUIRE(s.output.link_marks.size() == 7);
  CHECK(sameMark(s.output.link_marks[0], 50, 11));
  CHECK_FALSE(s.output.joint_states);
  CHECK_FALSE(s.output.analytic);
  CHECK_FALSE(s.output.images);
  CHECK(s.output.print_poses);
}

TEST_CASE("scene loader fills the documented defaults for a minimal scene", "[scenes][loader]") {
  const scenes::SceneDef s = scenes::loadSceneString(
      "robot: {urdf: toy_arm}\ncases:\n  - {name: only, drive: [0, 0, 0]}\n", "some/dir/minimal.yaml", ".");
  CHECK(s.name == "minimal");
  CHECK(s.X_WR.p == Eigen::Vector3d::Zero());
  CHECK(s.X_WR.R == Eigen::Matrix3d::Identity());
  CHECK(s.world.timestep == 1.0 / 240.0);
  CHECK(s.world.gravity == Eigen::Vector3d(0, 0, -9.81));
  CHECK(s.world.solver_iterations == 0);  // the robot's default, filled in by prepareRun
  CHECK_FALSE(s.world.ground.enabled);
  CHECK(s.bodies.empty());
  CHECK(s.cameras.empty());
  CHECK(s.output.links.empty());
  CHECK(s.output.joint_states);
  CHECK(s.output.analytic);
  CHECK(s.output.images);
  CHECK_FALSE(s.output.print_poses);
  REQUIRE(s.cases.size() == 1);
  const scenes::CaseDef& c = s.cases[0];
  CHECK(c.mode == scenes::CaseMode::Drive);
  CHECK(c.start.size() == 0);
  CHECK(c.steps == 480);
  CHECK(c.log_every == 0);
  CHECK(c.tolerance == 1e-6);
  CHECK(c.check);
  CHECK(c.snapshot_times.empty());
  CHECK(c.snapshot_every == 0);
  CHECK_FALSE(c.snapshot_at_end);
}

TEST_CASE("scene loader runs a trajectory to its last waypoint and checks no passive case by default",
          "[scenes][loader]") {
  const scenes::SceneDef s = scenes::loadSceneString(withRobot(R"(cases:
  - name: t
    trajectory: {waypoints: [{time: 0, q: [0, 0, 0]}, {time: 1.5, q: [1, 0, 0]}]}
  - {name: p, passive: {q: [0, 0, 0]}}
  - {name: g, passive: {q: [0, 0, 0]}, check: true}
)"),
                                                     "scene.yaml", ".");
  CHECK(s.cases[0].steps == 360);
  CHECK(s.cases[0].interpolation == scenes::Interpolation::Cubic);
  CHECK(s.cases[1].steps == 480);
  CHECK(s.cases[1].qvel.size() == 0);
  CHECK_FALSE(s.cases[1].check);
  CHECK(s.cases[2].check);
}

TEST_CASE("a scene error holds the file, line, column and key at fault as fields", "[scenes][loader]") {
  try {
    scenes::loadSceneString(withRobot("world:\n  timestep: -1\n") + kOneCase, "scene.yaml", ".");
    FAIL("a negative timestep loaded");
  } catch (const scenes::SceneError& e) {
    CHECK(e.location().file == "scene.yaml");
    CHECK(e.location().line == 4);
    CHECK(e.location().column > 0);
    CHECK(e.location().element == "timestep");
    CHECK(std::string(e.what()).rfind("scene.yaml:4:", 0) == 0);
    CHECK(std::string(e.what()).find(": timestep: " + e.message()) != std::string::npos);
  }
}

TEST_CASE("scene loader names the line and column of an unknown key and suggests the closest one", "[scenes][loader]") {
  CHECK(loadError(withRobot("world:\n  timestpe: 0.01\n") + kOneCase) ==
        "scene.yaml:4:3: unknown key 'timestpe' (did you mean 'timestep'?)");
  CHECK(loadError(withRobot("cases:\n  - name: a\n    drvie: [0, 0, 0]\n")) ==
        "scene.yaml:5:5: unknown key 'drvie' (did you mean 'drive'?)");
  CHECK(loadError("robto: {urdf: toy_arm}\n") == "scene.yaml:1:1: unknown key 'robto' (did you mean 'robot'?)");
  CHECK(loadError(withRobot("output:\n  Links: []\n") + kOneCase) ==
        "scene.yaml:4:3: unknown key 'Links' (did you mean 'links'?)");
}

TEST_CASE("scene loader lists the known keys when an unknown key is close to none", "[scenes][loader]") {
  CHECK(loadError(withRobot("world:\n  colour: red\n") + kOneCase) ==
        "scene.yaml:4:3: unknown key 'colour' in world (known keys: gravity, timestep, solver_iterations, ground, feed_forward, drive, "
        "drive_bandwidth)");
}

TEST_CASE("scene loader reports malformed YAML at its line and column", "[scenes][loader]") {
  CHECK(loadError("robot:\n  urdf: [toy_arm\ncases: []\n") ==
        "scene.yaml:3:6: malformed YAML: end of sequence flow not found");
  CHECK(loadError("robot: {urdf: toy_arm}\ncases:\n  - {name: a, set: [0, 0, 0]\n") ==
        "scene.yaml:4:1: malformed YAML: end of map flow not found");
  CHECK(loadError("robot: {urdf: toy_arm}\ncases: *nothing\n") ==
        "scene.yaml:2:8: malformed YAML: the referenced anchor is not defined");
}

TEST_CASE("scene loader refuses a value of the wrong type naming what it found", "[scenes][loader]") {
  CHECK(loadError(withRobot("world:\n  timestep: abc\n") + kOneCase) ==
        "scene.yaml:4:13: timestep: expected a number, got 'abc'");
  CHECK(loadError(withRobot("world:\n  timestep: pi/\n") + kOneCase) ==
        "scene.yaml:4:13: timestep: expected a number, got 'pi/' (a number is missing at the end)");
  CHECK(loadError(withRobot("world:\n  timestep: [1]\n") + kOneCase) ==
        "scene.yaml:4:13: timestep: expected a number, got a sequence");
  CHECK(loadError(withRobot("world:\n  timestep:\n") + kOneCase) ==
        "scene.yaml:4:3: timestep: expected a number, got nothing");
  CHECK(loadError(withRobot("world:\n  solver_iterations: 2.5\n") + kOneCase) ==
        "scene.yaml:4:22: solver_iterations: expected a whole number, got '2.5'");
  CHECK(loadError(withRobot("world: 5\n") + kOneCase) == "scene.yaml:3:8: world: expected a mapping, got '5'");
  CHECK(loadError(withRobot("output: {print_poses: maybe}\n") + kOneCase) ==
        "scene.yaml:3:23: print_poses: expected true or false, got 'maybe'");
  CHECK(loadError(withRobot("cases:\n  - {name: a, set: {q: 1}}\n")) ==
        "scene.yaml:4:20: set: expected a sequence of numbers, got a mapping");
  CHECK(loadError(withRobot("cases:\n  - {name: [a], set: [0, 0, 0]}\n")) ==
        "scene.yaml:4:12: name: expected a name, got a sequence");
}

TEST_CASE("scene loader refuses a sequence of the wrong length", "[scenes][loader]") {
  CHECK(loadError(withRobot("world:\n  gravity: [0, -9.81]\n") + kOneCase) ==
        "scene.yaml:4:12: gravity: expected 3 numbers, got 2");
  CHECK(loadError(withRobot("bodies:\n  - {name: b, shape: sphere, radius: 1, color: [1, 1, 1, 1, 1]}\n") + kOneCase) ==
        "scene.yaml:4:48: color: expected 3 or 4 numbers (r, g, b[, a]), got 5");
  CHECK(loadError("robot:\n  urdf: toy_arm\n  base: {quaternion: [1, 0, 0]}\n" + std::string(kOneCase)) ==
        "scene.yaml:3:22: quaternion: expected 4 numbers, got 3");
}

TEST_CASE("scene loader refuses NaN and infinite numbers", "[scenes][loader]") {
  CHECK(loadError(withRobot("world:\n  timestep: .nan\n") + kOneCase) ==
        "scene.yaml:4:13: timestep: expected a finite number, got '.nan'");
  CHECK(loadError(withRobot("world:\n  gravity: [0, 0, -.inf]\n") + kOneCase) ==
        "scene.yaml:4:19: gravity: expected a finite number, got '-.inf'");
  CHECK(loadError(withRobot("cases:\n  - {name: a, drive: [1e999, 0, 0]}\n")) ==
        "scene.yaml:4:23: drive: expected a finite number, got '1e999'");
}

TEST_CASE("scene loader refuses a non-positive timestep, mass or size and a negative friction", "[scenes][loader]") {
  CHECK(loadError(withRobot("world:\n  timestep: 0\n") + kOneCase) ==
        "scene.yaml:4:13: timestep: must be positive, got 0");
  CHECK(loadError(withRobot("world:\n  timestep: -0.01\n") + kOneCase) ==
        "scene.yaml:4:13: timestep: must be positive, got -0.01");
  const std::string body = withRobot("bodies:\n  - {name: b, shape: ");
  CHECK(loadError(body + "sphere, radius: 0.1, mass: 0}\n" + kOneCase) ==
        "scene.yaml:4:49: mass: must be positive, got 0");
  CHECK(loadError(body + "sphere, radius: -0.1}\n" + kOneCase) ==
        "scene.yaml:4:38: radius: must be positive, got -0.1");
  CHECK(loadError(body + "capsule, radius: 0.1, length: 0}\n" + kOneCase) ==
        "scene.yaml:4:52: length: must be positive, got 0");
  CHECK(loadError(body + "box, size: [0.2, 0, 0.2]}\n" + kOneCase) ==
        "scene.yaml:4:33: size: every edge must be positive");
  CHECK(loadError(body + "box, size: [1, 1, 1], friction: -0.5}\n" + kOneCase) ==
        "scene.yaml:4:54: friction: must not be negative, got -0.5");
  CHECK(loadError(body + "box, size: [1, 1, 1], restitution: 1.5}\n" + kOneCase) ==
        "scene.yaml:4:57: restitution: must be in [0, 1], got 1.5");
  CHECK(loadError(withRobot("world:\n  ground: {friction: -1}\n") + kOneCase) ==
        "scene.yaml:4:22: friction: must not be negative, got -1");
  CHECK(loadError(withRobot("cases:\n  - {name: a, set: [0, 0, 0], tolerance: 0}\n")) ==
        "scene.yaml:4:42: tolerance: must be positive, got 0");
}

TEST_CASE("scene loader refuses a scene missing a required key", "[scenes][loader]") {
  CHECK(loadError(withRobot("")) == "scene.yaml:1:1: missing required key 'cases' in the scene");
  CHECK(loadError(kOneCase) == "scene.yaml:1:1: missing required key 'robot' in the scene");
  CHECK(loadError("robot:\n  base: {}\n" + std::string(kOneCase)) ==
        "scene.yaml:2:3: missing required key 'urdf' in robot");
  CHECK(loadError(withRobot("cases:\n  - drive: [0, 0, 0]\n")) ==
        "scene.yaml:4:5: missing required key 'name' in a case");
  CHECK(loadError(withRobot("bodies:\n  - {name: b, radius: 1}\n") + kOneCase) ==
        "scene.yaml:4:5: missing required key 'shape' in a body");
  CHECK(loadError(withRobot("bodies:\n  - {name: b, shape: box}\n") + kOneCase) ==
        "scene.yaml:4:5: missing required key 'size' in a body");
  CHECK(loadError(withRobot("cases:\n  - {name: t, trajectory: {interpolation: cubic}}\n")) ==
        "scene.yaml:4:27: missing required key 'waypoints' in a trajectory");
  CHECK(loadError(withRobot("cases:\n  - {name: p, passive: {qvel: [0, 0, 0]}}\n")) ==
        "scene.yaml:4:24: missing required key 'q' in passive");
  CHECK(loadError(withRobot("cases: []\n")) == "scene.yaml:3:8: cases: expected at least one case");
}

TEST_CASE("scene loader refuses duplicate case, body and camera names and duplicate keys", "[scenes][loader]") {
  CHECK(loadError(withRobot("cases:\n  - {name: a, set: [0, 0, 0]}\n  - {name: a, set: [0, 0, 0]}\n")) ==
        "scene.yaml:5:12: duplicate case name 'a' (first at line 4)");
  CHECK(loadError(
            withRobot("bodies:\n  - {name: b, shape: sphere, radius: 1}\n  - {name: b, shape: sphere, radius: 1}\n") +
            kOneCase) == "scene.yaml:5:12: duplicate body name 'b'");
  CHECK(loadError(withRobot(kOneCase) + "cameras:\n  - {name: c}\n  - {name: c}\n") ==
        "scene.yaml:7:12: duplicate camera name 'c'");
  CHECK(loadError(withRobot(kOneCase) + "cameras:\n  - {}\n  - {name: camera}\n") ==
        "scene.yaml:7:12: duplicate camera name 'camera'");
  CHECK(loadError(withRobot("world:\n  timestep: 0.01\n  timestep: 0.02\n") + kOneCase) ==
        "scene.yaml:5:3: duplicate key 'timestep' in world");
  CHECK(loadError(withRobot(kOneCase) + "output: {links: [base, base]}\n") ==
        "scene.yaml:5:24: links: link 'base' is listed twice");
}

TEST_CASE("scene loader refuses a case with no mode or with two modes", "[scenes][loader]") {
  CHECK(loadError(withRobot("cases:\n  - name: idle\n    steps: 10\n")) ==
        "scene.yaml:4:5: case 'idle' has no mode: give one of set, drive, trajectory, passive or velocity");
  CHECK(loadError(withRobot("cases:\n  - name: both\n    drive: [0, 0, 0]\n    set: [0, 0, 0]\n")) ==
        "scene.yaml:6:5: case 'both' has two modes, 'drive' and 'set': give one");
  CHECK(loadError(withRobot("cases:\n  - {name: a, set: [0, 0, 0], start: [0, 0, 0]}\n")) ==
        "scene.yaml:4:38: start: applies to drive, trajectory and velocity cases only (a set case starts at its own q)");
}

TEST_CASE("scene loader refuses waypoint times that do not increase strictly", "[scenes][loader]") {
  const std::string head = withRobot("cases:\n  - name: t\n    trajectory:\n      waypoints:\n");
  CHECK(loadError(head + "        - {time: 0, q: [0, 0, 0]}\n        - {time: 1, q: [0, 0, 0]}\n"
                         "        - {time: 1, q: [0, 0, 0]}\n") ==
        "scene.yaml:9:18: time: waypoint times must increase strictly: 1 s comes after 1 s");
  CHECK(loadError(head + "        - {time: 2, q: [0, 0, 0]}\n        - {time: 0.5, q: [0, 0, 0]}\n") ==
        "scene.yaml:8:18: time: waypoint times must increase strictly: 0.5 s comes after 2 s");
  CHECK(loadError(head + "        - {time: -1, q: [0, 0, 0]}\n") ==
        "scene.yaml:7:18: time: must not be negative, got -1");
  CHECK(loadError(head + "        []\n") == "scene.yaml:7:9: waypoints: expected at least one waypoint");
}

TEST_CASE("scene loader refuses a trajectory waypoint later than the case's duration, at the waypoint's time",
          "[scenes][loader]") {
  const std::string head = withRobot("cases:\n  - name: t\n    trajectory:\n      waypoints:\n"
                                     "        - {time: 0, q: [0, 0, 0]}\n        - {time: 1, q: [0.5, 0, 0]}\n"
                                     "        - {time: 3, q: [1, 0, 0]}\n");
  CHECK(loadError(head + "    duration: 2\n") ==
        "scene.yaml:9:18: time: waypoint time 3 s is later than the case's duration of 2 s, so the case would end "
        "before reaching it");
  CHECK(loadError(head + "    steps: 360\n") ==
        "scene.yaml:9:18: time: waypoint time 3 s is later than the case's duration of 1.5 s (360 steps), so the case "
        "would end before reaching it");
  CHECK(loadError(head + "    duration: 0.75\n") ==
        "scene.yaml:8:18: time: waypoint time 1 s is later than the case's duration of 0.75 s, so the case would end "
        "before reaching it");
  // the default duration ends at the last waypoint, and a duration that does, or runs past it, is fine
  CHECK(scenes::loadSceneString(head, "scene.yaml", ".").cases[0].steps == 720);
  CHECK(scenes::loadSceneString(head + "    duration: 3\n", "scene.yaml", ".").cases[0].steps == 720);
  CHECK(scenes::loadSceneString(head + "    duration: 4\n", "scene.yaml", ".").cases[0].steps == 960);
}

TEST_CASE("scene loader refuses unknown shapes and interpolations and suggests the closest", "[scenes][loader]") {
  const std::string body = withRobot("bodies:\n  - {name: b, shape: ");
  CHECK(loadError(body + "cube, size: [1, 1, 1]}\n" + kOneCase) ==
        "scene.yaml:4:22: unknown shape 'cube'; expected one of box, sphere, cylinder, capsule");
  CHECK(loadError(body + "spere, radius: 1}\n" + kOneCase) ==
        "scene.yaml:4:22: unknown shape 'spere' (did you mean 'sphere'?); expected one of box, sphere, cylinder, "
        "capsule");
  CHECK(loadError(body + "box, size: [1, 1, 1], radius: 1}\n" + kOneCase) ==
        "scene.yaml:4:52: radius: a box has no radius (it takes size)");
  CHECK(loadError(
            withRobot("cases:\n  - {name: t, trajectory: {interpolation: cubc, waypoints: [{time: 0, q: [0]}]}}\n")) ==
        "scene.yaml:4:43: unknown interpolation 'cubc' (did you mean 'cubic'?); expected one of linear, cubic");
  CHECK(loadError(withRobot("world: {ground: yes}\n") + kOneCase) ==
        "scene.yaml:3:17: ground: expected a mapping {height, friction} or none, got 'yes'");
}

TEST_CASE("scene loader turns a duration into steps at the scene's timestep and refuses both at once",
          "[scenes][loader]") {
  const std::string world = withRobot("world: {timestep: 0.01}\ncases:\n  - {name: a, set: [0, 0, 0], ");
  CHECK(scenes::loadSceneString(world + "duration: 1.0}\n", "s.yaml", ".").cases[0].steps == 100);
  CHECK(scenes::loadSceneString(world + "duration: 0.0125}\n", "s.yaml", ".").cases[0].steps == 1);
  CHECK(scenes::loadSceneString(world + "steps: 7}\n", "s.yaml", ".").cases[0].steps == 7);
  CHECK(loadError(world + "steps: 10, duration: 1}\n") ==
        "scene.yaml:5:52: duration: give steps or duration, not both");
  CHECK(loadError(world + "duration: 0.001}\n") ==
        "scene.yaml:5:41: duration: 0.001 s is shorter than one timestep (0.01 s)");
  CHECK(loadError(world + "duration: 1e12}\n") == "scene.yaml:5:41: duration: 1e+12 s is more than 1000000000 steps");
  CHECK(loadError(world + "steps: 0}\n") == "scene.yaml:5:38: steps: must be in [1, 1000000000], got 0");
  CHECK(loadError(world + "steps: 99999999999999999999}\n") ==
        "scene.yaml:5:38: steps: must be in [1, 1000000000], got '99999999999999999999'");
}

TEST_CASE("scene loader evaluates pi expressions in joint values and angles exactly", "[scenes][loader]") {
  const scenes::SceneDef s = scenes::loadSceneString(
      withRobot("cases:\n  - {name: a, drive: [0.1pi, \"pi/4\", 1/sqrt2], start: ['2*pi/3', -pi/6, 0]}\n"), "s.yaml",
      ".");
  CHECK(s.cases[0].q == Eigen::Vector3d(0.1 * M_PI, M_PI / 4, 1 / std::sqrt(2.0)));
  CHECK(s.cases[0].start == Eigen::Vector3d(2 * M_PI / 3, -M_PI / 6, 0));
}

TEST_CASE("scene loader reads rpy or a unit quaternion for a pose, not both", "[scenes][loader]") {
  const std::string head = "robot:\n  urdf: toy_arm\n  base: ";
  const scenes::SceneDef s = scenes::loadSceneString(
      head + "{quaternion: [0.7071067811865476, 0, 0, 0.7071067811865476]}\n" + kOneCase, "s.yaml", ".");
  CHECK(s.X_WR.R.isApprox(robot::rotationFromRpy(Eigen::Vector3d(0, 0, M_PI / 2)), 1e-15));
  CHECK(loadError(head + "{rpy: [0, 0, 1], quaternion: [1, 0, 0, 0]}\n" + kOneCase) ==
        "scene.yaml:3:38: quaternion: give rpy or quaternion, not both");
  CHECK(loadError(head + "{quaternion: [1, 1, 0, 0]}\n" + kOneCase) ==
        "scene.yaml:3:22: quaternion: expected a unit quaternion [w, x, y, z], got one of length 1.4142135623730951");
}

TEST_CASE("scene loader refuses names that are not safe in file names", "[scenes][loader]") {
  CHECK(loadError(withRobot("cases:\n  - {name: ../up, set: [0, 0, 0]}\n")) ==
        "scene.yaml:4:12: name: '../up' is not a valid name: it must not start with '.'");
  CHECK(loadError(withRobot("cases:\n  - {name: a b, set: [0, 0, 0]}\n")) ==
        "scene.yaml:4:12: name: 'a b' is not a valid name: use letters, digits, '_', '-' and '.'");
  CHECK(loadError("name: x/y\n" + withRobot(kOneCase)) ==
        "scene.yaml:1:7: name: 'x/y' is not a valid name: use letters, digits, '_', '-' and '.'");
}

TEST_CASE("scene loader refuses an empty scene, a scene that is not a mapping and a second document",
          "[scenes][loader]") {
  CHECK(loadError("") == "scene.yaml:1:1: the scene is empty: expected a mapping with at least robot and cases");
  CHECK(loadError("# only a comment\n") ==
        "scene.yaml:1:1: the scene is empty: expected a mapping with at least robot and cases");
  CHECK(loadError("- a\n- b\n") == "scene.yaml:1:1: expected a mapping, got a sequence");
  CHECK(loadError(withRobot(kOneCase) + "---\nname: second\n") ==
        "scene.yaml:5:1: a scene file holds one YAML document; a second one starts here");
}

TEST_CASE("scene loader refuses YAML tags of its own and takes YAML's standard ones", "[scenes][loader]") {
  CHECK(loadError("robot: !weird {urdf: toy_arm}\ncases: [{name: a, set: [0, 0, 0]}]\n") ==
        "scene.yaml:1:8: unknown YAML tag '!weird': scene files hold plain YAML values, without tags");
  CHECK(loadError(withRobot("cases:\n  - {name: !x a, set: [0, 0, 0]}\n")).find("unknown YAML tag '!x'") !=
        std::string::npos);
  CHECK(loadError(withRobot("cases:\n  - {name: !!str a, set: [0, 0, 0]}\n")) == "loaded");
  CHECK(loadError(withRobot("cases:\n  - {name: 'a', set: [0, 0, 0]}\n")) == "loaded");
}

TEST_CASE("scene loader refuses snapshot times outside the case and adds a default camera when snapshots need one",
          "[scenes][loader]") {
  const std::string head = withRobot("cases:\n  - {name: a, set: [0, 0, 0], duration: 2, snapshots: ");
  CHECK(loadError(head + "{times: [1, 3]}}\n") ==
        "scene.yaml:4:67: times: snapshot time 3 s is outside the case (0 to 2 s)");
  CHECK(loadError(head + "{times: [1, 0.5]}}\n") ==
        "scene.yaml:4:67: times: snapshot times must increase strictly: 0.5 s comes after 1 s");
  const scenes::SceneDef s = scenes::loadSceneString(head + "{at_end: true}}\n", "s.yaml", ".");
  REQUIRE(s.cameras.size() == 1);
  CHECK(s.cameras[0].name == "camera");
  CHECK(s.cameras[0].position == world::CameraDef{}.position);
  CHECK(scenes::loadSceneString(head + "{at_end: false}}\n", "s.yaml", ".").cameras.empty());
}

TEST_CASE("scene loader refuses cameras that cannot see", "[scenes][loader]") {
  const std::string head = withRobot(kOneCase) + "cameras:\n  - ";
  CHECK(loadError(head + "{position: [1, 1, 1], look_at: [1, 1, 1]}\n") ==
        "scene.yaml:6:36: look_at: must differ from the camera's position");
  CHECK(loadError(head + "{position: [0, 0, 5], look_at: [0, 0, 0], up: [0, 0, 1]}\n") ==
        "scene.yaml:6:51: up: must not be zero or parallel to the view direction");
  CHECK(loadError(head + "{fov: 180}\n") == "scene.yaml:6:11: fov: must be in (0, 180) degrees, got 180");
  CHECK(loadError(head + "{width: 0}\n") == "scene.yaml:6:13: width: expected 1 to 8192 pixels, got 0");
}

TEST_CASE("scene loader refuses a camera larger than the renderer draws, at its line and column", "[scenes][loader]") {
  // the loader's limit is the renderer's (world::kMaxImageSide): a size the renderer would refuse only when the
  // scene runs fails here
  const std::string head = withRobot(kOneCase) + "cameras:\n  - ";
  const scenes::SceneDef s = scenes::loadSceneString(head + "{width: 8192, height: 2048}\n", "scene.yaml", ".");
  REQUIRE(s.cameras.size() == 1);
  CHECK(s.cameras[0].width == 8192);
  CHECK(s.cameras[0].height == 2048);
  CHECK(loadError(head + "{width: 8193}\n") == "scene.yaml:6:13: width: expected 1 to 8192 pixels, got 8193");
  CHECK(loadError(head + "{width: 640, height: 16384}\n") ==
        "scene.yaml:6:26: height: expected 1 to 8192 pixels, got 16384");
  CHECK(loadError(head + "{height: 99999999999999999999}\n") ==
        "scene.yaml:6:14: height: expected 1 to 8192 pixels, got '99999999999999999999'");
  CHECK(loadError(head + "{width: 640.0}\n") == "scene.yaml:6:13: width: expected a whole number, got '640.0'");
}

TEST_CASE("a scene's world leaves the solver iterations to the robot, 50 per joint of its longest chain",
          "[scenes][loader]") {
  const sim::WorldConfig from_scene = scenes::worldConfigOf(scenes::SceneDef{});
  CHECK(from_scene.solver_iterations == 0);
  const robot::Model toy = robot::toyArmModel();
  CHECK(sim::World(toy, from_scene).config().solver_iterations == 150);
  CHECK(sim::defaultSolverIterations(toy) == 150);
  sim::WorldConfig given = from_scene;
  given.solver_iterations = 20;
  CHECK(sim::World(toy, given).config().solver_iterations == 20);
}

TEST_CASE("scene loader reads the drive and refuses an unknown one or a bandwidth too high for the timestep",
          "[scenes][loader]") {
  const scenes::SceneDef s = scenes::loadSceneString(
      withRobot("world:\n  drive: computed_torque\n  drive_bandwidth: 20\n") + kOneCase, "scene.yaml", ".");
  CHECK(s.world.drive == world::Drive::ComputedTorque);
  CHECK(s.world.drive_bandwidth == 20.0);
  CHECK(scenes::worldConfigOf(s).drive == sim::WorldConfig::Drive::ComputedTorque);
  CHECK_THAT(loadError(withRobot("world:\n  drive: torque\n") + kOneCase),
             Catch::StartsWith("scene.yaml:4:10: "));
  CHECK(loadError(withRobot("world:\n  drive: computed_torque\n  drive_bandwidth: 200\n") + kOneCase) ==
        "scene.yaml:5:20: drive_bandwidth: expected at most 0.5 / timestep = 120 rad/s, got 200");
  // the motors take no bandwidth: a long timestep with the default one is no error of an option never set
  CHECK(scenes::loadSceneString(withRobot("world:\n  timestep: 0.05\n") + kOneCase, "scene.yaml", ".")
            .world.timestep == 0.05);
  CHECK(loadError(withRobot("world:\n  timestep: 0.05\n  drive: computed_torque\n") + kOneCase) ==
        "scene.yaml:5:10: drive: the computed-torque drive's default bandwidth, 40 rad/s, is above 0.5 / timestep = "
        "10 rad/s: give a drive_bandwidth of at most that, or a shorter timestep");
}

TEST_CASE("scene loader refuses a timestep outside the simulation's limits where the file gives it",
          "[scenes][loader]") {
  CHECK(loadError(withRobot("world:\n  timestep: 1e-16\n") + kOneCase) ==
        "scene.yaml:4:13: timestep: expected a timestep in [1e-06, 1] s, got 1e-16");
  CHECK(loadError(withRobot("world:\n  timestep: 2\n") + kOneCase) ==
        "scene.yaml:4:13: timestep: expected a timestep in [1e-06, 1] s, got 2");
}

TEST_CASE("scene loader refuses more free bodies than a world holds, at the bodies key", "[scenes][loader]") {
  std::string many = "bodies:\n";
  for (int i = 0; i <= sim::kMaxRigidBodies; ++i)
    many += "  - {name: b" + std::to_string(i) + ", shape: sphere, radius: 0.1, position: [0, 0, 1]}\n";
  CHECK_THAT(loadError(withRobot(many) + kOneCase),
             Catch::StartsWith("scene.yaml:4:3: bodies: expected at most 1000 bodies, got 1001"));
}

TEST_CASE("scene loader refuses bodies that start in more overlapping pairs than a world takes, at the bodies key",
          "[scenes][loader]") {
  std::string pile = "bodies:\n";
  for (int i = 0; i < 201; ++i)
    pile += "  - {name: b" + std::to_string(i) + ", shape: sphere, radius: 0.1, position: [0, 2, 1]}\n";
  CHECK(loadError(withRobot(pile) + kOneCase) ==
        "scene.yaml:4:3: bodies: 20100 pairs of bodies overlap where they start, at most 20000 may (each costs the "
        "first step a contact manifold)");
}

TEST_CASE("scene loader names a robot file one way however the scene's folder is spelled, and a symlink loop as such",
          "[scenes][loader]") {
  namespace fs = std::filesystem;
  const scene_test::ScratchDir dir("robot_spelling");
  const fs::path folder = dir.path();
  std::ofstream(folder / "arm.urdf") << "<robot name=\"r\"><link name=\"a\"/></robot>\n";
  const std::string text = "robot:\n  urdf: arm.urdf\n" + std::string(kOneCase);
  const scenes::SceneDef absolute = scenes::loadSceneString(text, "s.yaml", folder.string());
  const scenes::SceneDef dotted = scenes::loadSceneString(text, "s.yaml", (folder / "." / "sub" / "..").string());
  CHECK(absolute.robot == dotted.robot);
  CHECK(absolute.robot == fs::canonical(folder / "arm.urdf").string());
  fs::create_symlink(folder / "loop_b.urdf", folder / "loop_a.urdf");
  fs::create_symlink(folder / "loop_a.urdf", folder / "loop_b.urdf");
  CHECK_THAT(scene_test::loadError("robot:\n  urdf: loop_a.urdf\n" + std::string(kOneCase), folder.string()),
             Catch::Contains("robot file 'loop_a.urdf' cannot be opened ("));
}

TEST_CASE("scene loader bounds the cameras: their number, their pixels per snapshot step and their distance",
          "[scenes][loader]") {
  std::string many = "cameras:\n";
  for (int i = 0; i < 33; ++i) many += "  - {name: c" + std::to_string(i) + "}\n";
  CHECK(loadError(withRobot(many) + kOneCase) == "scene.yaml:4:3: cameras: expected at most 32 cameras, got 33");
  // aliases of one camera count as the cameras they stand for
  std::string aliased = "cameras:\n  - &c {width: 64, height: 64}\n";
  for (int i = 0; i < 40; ++i) aliased += "  - *c\n";
  CHECK_THAT(loadError(withRobot(aliased) + kOneCase), Catch::Contains("expected at most 32 cameras, got 41"));
  CHECK(loadError(withRobot("cameras:\n  - {width: 4096, height: 4096}\n  - {name: b, width: 2, height: 1}\n") +
                  kOneCase) ==
        "scene.yaml:5:5: the cameras so far render 16777218 pixels a snapshot step; at most 16777216 (a 4096 x 4096 "
        "image) over all cameras");
  CHECK(loadError(withRobot("cameras:\n  - {position: [1e300, 0, 0]}\n") + kOneCase) ==
        "scene.yaml:4:16: position: the camera and its target must be within 1e12 m of each other");
}

TEST_CASE("a static body is read without mass or velocity, and refuses them", "[scenes][loader]") {
  const std::string head = withRobot("bodies:\n  - {name: table, shape: box, size: [1, 1, 0.1], static: true");
  const scenes::SceneDef s = scenes::loadSceneString(head + "}\n" + kOneCase, "scene.yaml", ".");
  REQUIRE(s.bodies.size() == 1);
  CHECK(s.bodies[0].is_static);
  CHECK(loadError(head + ", mass: 2}\n" + kOneCase) ==
        "scene.yaml:4:70: mass: a static body never moves and has no mass; leave it out");
  CHECK_THAT(loadError(head + ", velocity: [1, 0, 0]}\n" + kOneCase),
             Catch::Matchers::Contains("velocity: a static body never moves"));
}
