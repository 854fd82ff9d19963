// Planning a batch: fingerprints of inputs, and what a resumed batch may skip.
#include <catch2/catch.hpp>

#include <fstream>

#include "io/checksum.h"
#include "scene_test_util.h"
#include "scenes/batch_plan.h"
#include "scenes/scene_loader.h"

using scene_test::ScratchDir;

TEST_CASE("an inputs fingerprint changes with the scene text, the robot text and the tolerance",
          "[scenes][batch]") {
  const std::string base = scenes::inputsFingerprint("scene", "robot", -1);
  CHECK(base.size() == 16);
  CHECK(base == scenes::inputsFingerprint("scene", "robot", -1));
  CHECK(base != scenes::inputsFingerprint("scene ", "robot", -1));
  CHECK(base != scenes::inputsFingerprint("scene", "robot ", -1));
  CHECK(base != scenes::inputsFingerprint("scene", "robot", 1e-6));
}

TEST_CASE("an earlier run is complete only with its summary's inputs, a pass and every log as recorded",
          "[scenes][batch]") {
  const ScratchDir dir("earlier");
  const std::string folder = dir.path().string();
  const scenes::SceneDef scene =
      scenes::loadSceneString(scene_test::withRobot("cases:\n  - {name: a, set: [0, 0, 0]}\n"), "s.yaml", ".");
  CHECK_FALSE(scenes::findEarlierRun(folder, scene, "abc", false).complete);  // nothing there
  dir.write("poses.csv", "");
  dir.write("poses.jsonl", "");
  dir.write("joints.csv", "");
  // the size and checksum of each empty log, as the runner records them
  const std::string empty = R"({"bytes": 0, "fnv1a64": ")" + io::hexDigest(io::fnv1a64("")) + R"("})";
  const std::string outputs =
      R"("outputs": {"poses.csv": )" + empty + R"(, "poses.jsonl": )" + empty + R"(, "joints.csv": )" + empty + "}";
  dir.write("summary.json",
            R"({"inputs": "abc", "steps": 480, "cases": [{"checked": true}], "passed": true, )" + outputs + "}");
  const scenes::EarlierRun run = scenes::findEarlierRun(folder, scene, "abc", false);
  CHECK(run.complete);
  CHECK(scenes::summaryNumber(run.summary, "steps") == 480);
  CHECK(scenes::summaryNumber(run.summary, "missing") == 0);
  CHECK(scenes::checkedCases(run.summary) == 1);
  CHECK_FALSE(scenes::findEarlierRun(folder, scene, "abd", false).complete);  // other inputs
  dir.write("summary.json", R"({"inputs": "abc", "passed": false})");
  CHECK_FALSE(scenes::findEarlierRun(folder, scene, "abc", false).complete);  // it failed
  dir.write("summary.json", R"({"inputs": "abc", "passed": tr)");
  CHECK_FALSE(scenes::findEarlierRun(folder, scene, "abc", false).complete);  // damaged
  CHECK(scenes::findEarlierRun(folder, scene, "abc", false).summary.is_null());
  dir.write("summary.json", R"({"inputs": "abc", "passed": true, )" + outputs + "}");
  dir.write("poses.csv", "x");
  CHECK_FALSE(scenes::findEarlierRun(folder, scene, "abc", false).complete);  // a log is not the one recorded
  // with the outputs emptied the summary vouches for no file: the run is not complete, whatever is there
  dir.write("summary.json", R"({"inputs": "abc", "passed": true, "outputs": {}})");
  CHECK_FALSE(scenes::findEarlierRun(folder, scene, "abc", false).complete);
  dir.write("summary.json", R"({"inputs": "abc", "passed": true})");
  CHECK_FALSE(scenes::findEarlierRun(folder, scene, "abc", false).complete);
  dir.write("poses.csv", "");
  dir.write("summary.json", R"({"inputs": "abc", "passed": true, )" + outputs + "}");
  CHECK(scenes::findEarlierRun(folder, scene, "abc", false).complete);
  std::filesystem::remove(dir.path() / "joints.csv");
  CHECK_FALSE(scenes::findEarlierRun(folder, scene, "abc", false).complete);  // a log is missing
}
