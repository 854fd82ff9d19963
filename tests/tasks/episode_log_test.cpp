// A task episode's logs (tasks/episode_log.h) with the panda of ../shared/robots (where present): every link and
// body at the start, every `every` steps and at the end; the same bytes for the same seed; the outcome the same
// with logs as without; summary.json naming what a replay needs; a planned path followed step by step.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unistd.h>

#include "plan/motion_planner.h"
#include "tasks/arm_script.h"
#include "tasks/episode_log.h"
#include "tasks/task_report.h"
#include "tests/tasks/task_panda.h"

namespace fs = std::filesystem;

namespace {

using Folder = task_testing::TempFolder;
using task_testing::readFile;

}  // namespace

TEST_CASE("a logged episode writes every link and body like a scene case, the same bytes for the same seed",
          "[tasks][log]") {
  const task_testing::Panda* p = task_testing::panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  const tasks::TaskDef& task = *tasks::findTask("stack_cube");
  const tasks::TaskParams params = task.defaults();
  Folder a, b;
  tasks::EpisodeOutcome logged;
  for (const Folder* f : {&a, &b}) {
    tasks::EpisodeLog log(f->path.string(), task.name, 3, "panda.urdf", 24);
    logged = task.run(p->arm, params, 3, &log);
    log.finish(logged);
  }
  CHECK(tasks::outcomeJson(logged) == tasks::outcomeJson(task.run(p->arm, params, 3)));
  for (const char* name : {"poses.csv", "poses.jsonl", "joints.csv", "contacts.csv", "summary.json"}) {
    INFO(name);
    CHECK(!readFile((a.path / name).string()).empty());
    CHECK(readFile((a.path / name).string()) == readFile((b.path / name).string()));
  }
  // poses.csv: 13 links and 2 cubes at each logged step, steps 0, 24, 48, ... and the last
  std::ifstream csv(a.path / "poses.csv");
  std::string line;
  std::getline(csv, line);
  std::set<long> steps;
  std::set<std::string> names, scenes, cases;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string scene, case_name, step, time, name;
    std::getline(row, scene, ','), std::getline(row, case_name, ','), std::getline(row, step, ',');
    std::getline(row, time, ','), std::getline(row, name, ',');
    scenes.insert(scene);
    cases.insert(case_name);
    steps.insert(std::stol(step));
    names.insert(name);
  }
  CHECK(scenes == std::set<std::string>{"stack_cube"});
  CHECK(cases == std::set<std::string>{tasks::kEpisodeCase});
  CHECK(names.size() == p->model.links().size() + 2);
  CHECK(names.count("body/cube_a") == 1);
  CHECK(names.count("panda_hand_tcp") == 1);
  const nlohmann::json summary = nlohmann::json::parse(readFile((a.path / "summary.json").string()));
  const long last = summary["steps"].get<long>();
  CHECK(last == std::lround(logged.duration / params["timestep"]));
  CHECK(*steps.begin() == 0);
  CHECK(*steps.rbegin() == last);
  CHECK(steps.count(24) == 1);
  CHECK(steps.count(25) == 0);
  CHECK(summary["robot"] == "panda.urdf");
  CHECK(summary["task"] == "stack_cube");
  CHECK(summary["seed"] == 3);
  CHECK(summary["outcome"]["success"] == logged.success);
  CHECK(summary["bodies"].size() == 2);
  CHECK(summary["cameras"].size() == 1);
  CHECK(summary["ground"] == 0.0);
}

TEST_CASE("an episode log dropped before it is finished leaves no log behind", "[tasks][log]") {
  const task_testing::Panda* p = task_testing::panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  Folder f;
  {
    tasks::EpisodeLog log(f.path.string(), "pick_cube", 0, "panda.urdf", 8);
    tasks::findTask("pick_cube")->run(p->arm, tasks::findTask("pick_cube")->defaults(), 0, &log);
  }
  CHECK((!fs::exists(f.path) || fs::is_empty(f.path)));  // not a log, not a temporary file
}

TEST_CASE("the arm script follows a planned path to its end and offers every step to the log", "[tasks][plan]") {
  const task_testing::Panda* p = task_testing::panda();
  if (!p) {
    WARN("no panda under ../shared/robots: skipped");
    return;
  }
  const tasks::TaskParams params = tasks::findTask("pick_cube")->defaults();
  const std::unique_ptr<sim::World> world = tasks::episodeWorld(p->arm, params);
  Folder f;
  tasks::EpisodeLog log(f.path.string(), "pick_cube", 0, "panda.urdf", 1);
  long judged = 0;
  double duration = 0;
  {
    tasks::ArmScript arm(p->arm, *world, [&] { ++judged; }, &log);
    Eigen::VectorXd goal = arm.target();
    goal[0] += 0.5;
    goal[1] += 0.3;
    sim::CollisionCheckDef none;
    sim::CollisionChecker checker(*p->arm.model, none);
    const plan::PlanResult path = plan::planMotion(*p->arm.model, checker, arm.target(), goal);
    REQUIRE(path.solved);
    duration = path.timed.duration;
    arm.follow(path.timed, tasks::kFingerOpen);
    arm.hold(0.5, tasks::kFingerOpen);
    CHECK((world->jointPositions().head<7>() - goal.head<7>()).cwiseAbs().maxCoeff() < 1e-3);
    CHECK((arm.target() - goal).norm() == 0.0);
  }
  log.finish(tasks::EpisodeOutcome{});
  const double h = params["timestep"];
  const long steps = std::lround(world->time() / h);
  CHECK(judged == steps);
  CHECK(steps == static_cast<long>(std::ceil(duration / h - 1e-9)) + 120);  // the path's steps, then 0.5 s held
  const nlohmann::json summary = nlohmann::json::parse(readFile((f.path / "summary.json").string()));
  CHECK(summary["steps"] == steps);
}
