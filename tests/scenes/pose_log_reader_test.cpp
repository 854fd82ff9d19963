// Reading pose logs back: a case's names, steps and poses as logged, poses between logged times, and errors that
// name the file and line.
#include <catch2/catch.hpp>

#include <cmath>

#include "robot/math/rotation.h"
#include "scenes/pose_log.h"
#include "scenes/pose_log_reader.h"
#include "scene_test_util.h"

namespace {

// a log of two cases as the runner writes it: case a at steps 0 and 10 (links base and tip), case b at step 0
std::string twoCaseLog() {
  scenes::PoseLog log;
  const std::string scene = "s", a = "a", b = "b", base = "base", tip = "tip, with a comma";
  const robot::Pose I = robot::Pose::identity();
  const robot::Pose X0 = robot::Pose::translation({1, 2, 3});
  robot::Pose X1 = robot::Pose::translation({3, 2, 1});
  X1.R = robot::rotationAboutAxis(Eigen::Vector3d::UnitZ(), 1.0);
  log.addPose({&scene, &a, 0, 0.0, &base, &I, nullptr, 0, 0});
  log.addPose({&scene, &a, 0, 0.0, &tip, &X0, &X0, 0, 0});
  log.addPose({&scene, &a, 10, 0.5, &base, &I, nullptr, 0, 0});
  log.addPose({&scene, &a, 10, 0.5, &tip, &X1, nullptr, 0, 0});
  log.addPose({&scene, &b, 0, 0.0, &base, &I, nullptr, 0, 0});
  return log.posesCsv();
}

}  // namespace

TEST_CASE("a pose log reads back each case's names, steps, times and poses as logged", "[scenes][pose_log]") {
  io_test::ScratchDir dir("pose_log_reader");
  const std::string path = dir.write("poses.csv", twoCaseLog());
  CHECK(scenes::loggedCases(path) == std::vector<std::string>{"a", "b"});
  const scenes::CaseTrack a = scenes::readCaseTrack(path, "a");
  CHECK(a.names == std::vector<std::string>{"base", "tip, with a comma"});
  CHECK(a.steps == std::vector<long>{0, 10});
  CHECK(a.times == std::vector<double>{0.0, 0.5});
  CHECK((a.poses[1][1].p - Eigen::Vector3d(3, 2, 1)).norm() < 1e-15);
  CHECK(robot::rotationDistance(a.poses[1][1], robot::Pose{robot::rotationAboutAxis(Eigen::Vector3d::UnitZ(), 1.0), {}}) <
        1e-12);
}

TEST_CASE("a pose log gives the logged poses at logged times and interpolates between them", "[scenes][pose_log]") {
  io_test::ScratchDir dir("pose_log_reader");
  const scenes::CaseTrack a = scenes::readCaseTrack(dir.write("poses.csv", twoCaseLog()), "a");
  std::vector<robot::Pose> X;
  a.posesAt(0.5, X);
  CHECK((X[1].p - a.poses[1][1].p).norm() == 0.0);
  a.posesAt(0.25, X);  // halfway: the mean position, half the turn about z
  CHECK((X[1].p - Eigen::Vector3d(2, 2, 2)).norm() < 1e-12);
  CHECK(std::abs(robot::logSO3(X[1].R).z() - 0.5) < 1e-12);
  a.posesAt(-1.0, X);  // before the log: its first poses; after it: its last
  CHECK((X[1].p - Eigen::Vector3d(1, 2, 3)).norm() == 0.0);
  a.posesAt(9.0, X);
  CHECK((X[1].p - Eigen::Vector3d(3, 2, 1)).norm() == 0.0);
}

TEST_CASE("a pose log reader names the file and line of a bad row and the cases of a missing one",
          "[scenes][pose_log]") {
  io_test::ScratchDir dir("pose_log_reader");
  const std::string good = twoCaseLog();
  CHECK_THROWS_WITH(scenes::readCaseTrack(dir.write("p.csv", good), "c"),
                    Catch::Contains("no case 'c' in the log (it logs a, b)"));
  std::string bad = good;
  bad.replace(bad.find(",1,2,3,"), 7, ",1,x,3,");
  CHECK_THROWS_WITH(scenes::readCaseTrack(dir.write("bad.csv", bad), "a"),
                    Catch::Contains("bad.csv:3: expected a number, got 'x'"));
  CHECK_THROWS_WITH(scenes::readCaseTrack(dir.write("short.csv", good + "s,a,20,1\n"), "a"),
                    Catch::Contains("short.csv:7: expected 21 fields, got 4"));
  CHECK_THROWS_WITH(scenes::readCaseTrack(dir.write("head.csv", "x,y\n"), "a"), Catch::Contains("head.csv:1: not a pose log"));
  CHECK_THROWS_WITH(scenes::readCaseTrack((dir.path() / "none.csv").string(), "a"), Catch::Contains("none.csv: cannot be read"));
}
