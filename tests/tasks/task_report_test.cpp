// A task batch's numbers: the Wilson interval of its success rate, its parameters and its seed ranges.
#include <catch2/catch.hpp>

#include "tasks/task_registry.h"
#include "tasks/task_report.h"

TEST_CASE("the 95% Wilson interval of a success rate stays in [0, 1] and narrows with more episodes", "[tasks]") {
  const auto all20 = tasks::wilsonInterval(20, 20);
  CHECK(all20.first == Approx(0.8388748).epsilon(1e-6));
  CHECK(all20.second == 1.0);
  const auto half = tasks::wilsonInterval(50, 100);
  CHECK(half.first == Approx(0.4038315).epsilon(1e-6));
  CHECK(half.second == Approx(0.5961685).epsilon(1e-6));
  const auto none = tasks::wilsonInterval(0, 10);
  CHECK(none.first == 0.0);
  CHECK(none.second == Approx(0.2775328).epsilon(1e-6));
  CHECK(tasks::wilsonInterval(980, 1000).first > tasks::wilsonInterval(98, 100).first);
}

TEST_CASE("a task parameter is set as KEY=VALUE and a bad one is refused naming the argument", "[tasks]") {
  tasks::TaskParams p = tasks::pickCubeParams();
  p.set("cube_mass=0.2");
  CHECK(p["cube_mass"] == 0.2);
  CHECK_THROWS_WITH(p.set("cube_mass=-1"), "--param cube_mass=-1: expected 0.001 to 2 kg, got -1");
  CHECK_THROWS_WITH(p.set("cube_mass=heavy"), "--param cube_mass=heavy: expected a number, got 'heavy'");
  CHECK_THROWS_WITH(p.set("mass"), "--param mass: expected KEY=VALUE");
  CHECK_THROWS_WITH(p.set("colour=1"), Catch::StartsWith("--param colour=1: no parameter 'colour' (the task has "
                                                         "cube_half_size, cube_mass,"));
}

TEST_CASE("a seed range is A:B with A below B, and anything else is refused", "[tasks]") {
  const tasks::SeedRange r = tasks::parseSeedRange("10:1000");
  CHECK(r.begin == 10);
  CHECK(r.end == 1000);
  CHECK(tasks::parseSeedRange("4294967000:4294967296").end == 4294967296UL);
  for (const char* bad : {"5:3", "3:3", "-1:4", "0:4294967297", "1:x", "7", ":"})
    CHECK_THROWS_AS(tasks::parseSeedRange(bad), tasks::TaskError);
  CHECK_THROWS_WITH(tasks::parseSeedRange("0:20000000"), "--seeds: at most 10000000 seeds, got 20000000");
}

TEST_CASE("an episode's outcome reads back as written, a failure and a missing time as null", "[tasks]") {
  tasks::EpisodeOutcome o;
  o.seed = 7;
  o.failure = "dropped";
  o.goal = Eigen::Vector3d(0.1, 0.2, 0.3);
  const std::string text = tasks::outcomeJson(o);
  CHECK(text.find("\"time_to_success\": null") != std::string::npos);
  const tasks::EpisodeOutcome back = tasks::readOutcomeJson(text, "x.json");
  CHECK(back.seed == 7);
  CHECK(back.failure == "dropped");
  CHECK(back.goal == o.goal);
  CHECK(tasks::outcomeJson(back) == text);
  CHECK_THROWS_WITH(tasks::readOutcomeJson("{}", "x.json"), Catch::StartsWith("x.json: not an episode outcome"));
}
