// Log files written while a scene runs: chunks through a sink add up to the in-memory log, files are complete or
// absent, and stale temporaries of a killed run are swept.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "robot/builtin/toy_arm.h"
#include "scene_test_util.h"
#include "scenes/log_files.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"

namespace fs = std::filesystem;
using scene_test::ScratchDir;

namespace {

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// collects every chunk, counting them
struct CollectingSink : scenes::LogSink {
  std::string text[scenes::kLogStreams];
  int chunks = 0;
  void write(scenes::LogStream s, std::string_view t) noexcept override {
    text[static_cast<int>(s)] += t;
    ++chunks;
  }
};

const scenes::SceneDef& loggedScene() {
  static const scenes::SceneDef scene = scenes::loadSceneString(
      "robot: {urdf: toy_arm}\ncases:\n  - {name: a, drive: [1, 0.5, 0.2], steps: 480, log_every: 1}\n"
      "  - {name: b, set: [2, -0.5, -0.2], steps: 240, log_every: 2}\n",
      "logged.yaml", ".");
  return scene;
}

}  // namespace

TEST_CASE("a pose log handed to a sink in small chunks adds up to the log kept in memory", "[scenes][log]") {
  scenes::PoseLog whole;
  scenes::runScene(loggedScene(), robot::toyArmModel(), whole);
  CollectingSink sink;
  scenes::PoseLog chunked(sink, 4096);
  scenes::runScene(loggedScene(), robot::toyArmModel(), chunked);
  const std::size_t buffered = chunked.posesCsv().size();
  CHECK(buffered < 4096 + 1024);  // the buffer is handed over as it fills, never left to grow
  chunked.flush();
  CHECK(chunked.posesCsv().empty());
  CHECK(sink.chunks > 100);
  CHECK(sink.text[0] == whole.posesCsv());
  CHECK(sink.text[1] == whole.posesJsonl());
  CHECK(sink.text[2] == whole.jointsCsv());
}

TEST_CASE("log files appear only when committed and leave nothing when dropped", "[scenes][log]") {
  ScratchDir dir("log_files");
  const std::string folder = (dir.path() / "scene").string();
  {
    scenes::LogFiles files(folder, false);
    files.write(scenes::LogStream::PosesCsv, "a,b\n");
    files.write(scenes::LogStream::JointsCsv, "dropped: no joints.csv was asked for\n");
    CHECK_FALSE(fs::exists(folder + "/poses.csv"));
  }
  CHECK(fs::is_empty(folder));  // dropped before commit: the temporaries are gone
  scenes::LogFiles files(folder, true);
  files.write(scenes::LogStream::PosesCsv, "a,b\n");
  files.write(scenes::LogStream::PosesCsv, "1,2\n");
  files.write(scenes::LogStream::JointsCsv, "j\n");
  const std::vector<std::string> paths = files.commit();
  REQUIRE(paths.size() == 3);
  CHECK(readText(folder + "/poses.csv") == "a,b\n1,2\n");
  CHECK(readText(folder + "/poses.jsonl").empty());
  CHECK(readText(folder + "/joints.csv") == "j\n");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(folder)) entries += e.is_regular_file() ? 1 : 0;
  CHECK(entries == 3);
}

TEST_CASE("an atomic writer refuses a directory in its path's place, naming the path", "[scenes][log]") {
  ScratchDir dir("log_dir");
  fs::create_directories(dir.path() / "poses.csv");
  CHECK_THROWS_WITH(scenes::LogFiles(dir.path().string(), false),
                    (dir.path() / "poses.csv").string() + ": is a directory");
}

TEST_CASE("stale temporaries of a killed run are swept and nothing else is", "[scenes][log]") {
  ScratchDir dir("stale");
  const std::string stale = dir.write("poses.csv.tmp.Ab12Cd", "half a row");
  const std::string keep1 = dir.write("poses.csv", "complete");
  const std::string keep2 = dir.write("notes.tmp.txt", "a user's file");
  const std::string keep3 = dir.write("x.tmp.toolongname", "not mkstemp's");
  io::removeStaleTemporaries(dir.path().string());
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(keep1));
  CHECK(fs::exists(keep2));
  CHECK(fs::exists(keep3));
  CHECK_NOTHROW(io::removeStaleTemporaries((dir.path() / "missing").string()));
}

TEST_CASE("a scene run stops at the next logged step once its log sink has failed", "[scenes][log]") {
  // a sink that takes the first chunk and fails from the second on, as a disk that fills up
  struct FillingSink : scenes::LogSink {
    int writes = 0;
    void write(scenes::LogStream, std::string_view) noexcept override { ++writes; }
    bool failed() const noexcept override { return writes > 1; }
  } sink;
  scenes::PoseLog log(sink, 4096);
  const scenes::SceneOutcome o = scenes::runScene(loggedScene(), robot::toyArmModel(), log);
  CHECK(o.log_failed);
  CHECK_FALSE(o.passed);
  CHECK_FALSE(o.interrupted);
  // 4 KB hold a few logged steps of the first case (one per step): it stops within them, not after 720 steps
  CHECK(o.steps < 20);
  CHECK(o.cases.size() == 1);
}

TEST_CASE("a streaming pose log takes over the buffers of the thread's last one, headers in place", "[scenes][log]") {
  CollectingSink sink;
  const char* first_buffer = nullptr;
  {
    scenes::PoseLog log(sink, 8192);
    scenes::runScene(loggedScene(), robot::toyArmModel(), log);
    log.flush();
    first_buffer = log.posesCsv().data();
  }
  scenes::PoseLog next(sink, 8192);
  CHECK(next.posesCsv().data() == first_buffer);  // the same memory, no fresh pages
  CHECK(next.posesCsv() == scenes::kPoseLogCsvHeader);
  CHECK(next.jointsCsv() == scenes::kJointLogCsvHeader);
  CHECK(next.posesJsonl().empty());
}
