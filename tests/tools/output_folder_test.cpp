// Nothing outside --out: a symbolic link planted where an output goes is replaced, never written through; a scene
// folder that is a link is refused; names and numbers read back from logs are checked as the scene file's are; a
// FIFO or device where a log or summary is read is refused, never opened.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::readFile;
using tools_test::runCli;
using tools_test::runProgram;
using tools_test::TempDir;

namespace fs = std::filesystem;

namespace {

const char* kScene =
    "name: probe\nrobot: {urdf: toy_arm}\n"
    "cases:\n  - {name: reach, drive: [0.6, 0.2, 0.1], duration: 0.5, log_every: 24}\n";

// the CLI under `timeout`: a call that would block on a FIFO ends with exit 124 instead of hanging the test
tools_test::CliResult runBounded(const std::vector<std::string>& args) {
  std::vector<std::string> all{"10", ROBOSANDBOX_CLI};
  all.insert(all.end(), args.begin(), args.end());
  return runProgram("/usr/bin/timeout", all);
}

}  // namespace

TEST_CASE("run replaces a symbolic link planted where a log goes and leaves its target alone", "[tools][outputs]") {
  TempDir dir;
  const std::string scene = dir.write("probe.yaml", kScene);
  const std::string victim = dir.write("victim.txt", "the user's file\n");
  fs::create_directories(dir.path() + "/out/probe");
  for (const char* name : {"poses.csv", "poses.jsonl", "joints.csv", "summary.json"})
    fs::create_symlink(victim, dir.path() + "/out/probe/" + name);
  const auto r = runCli({"run", scene, "--out", dir.path() + "/out"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(readFile(victim) == "the user's file\n");
  for (const char* name : {"poses.csv", "poses.jsonl", "summary.json"}) {
    INFO(name);
    CHECK(fs::is_regular_file(fs::symlink_status(dir.path() + "/out/probe/" + name)));
  }
}

TEST_CASE("run refuses a scene folder that is a symbolic link and writes nothing through it", "[tools][outputs]") {
  TempDir dir;
  const std::string scene = dir.write("probe.yaml", kScene);
  fs::create_directories(dir.path() + "/elsewhere");
  fs::create_directories(dir.path() + "/out");
  fs::create_directory_symlink(dir.path() + "/elsewhere", dir.path() + "/out/probe");
  const auto r = runCli({"run", scene, "--out", dir.path() + "/out"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("out/probe: is a symbolic link; a scene's outputs go only into a real folder inside --out"));
  CHECK(fs::is_empty(dir.path() + "/elsewhere"));
}

TEST_CASE("view replaces a planted link to the page and refuses a case name that climbs out of the folder",
          "[tools][outputs]") {
  TempDir dir;
  const std::string scene = dir.write("probe.yaml", kScene);
  REQUIRE(runCli({"run", scene, "--out", dir.path() + "/out"}).exit_code == 0);
  const std::string folder = dir.path() + "/out/probe";
  const std::string victim = dir.write("victim.html", "kept\n");
  fs::create_symlink(victim, folder + "/reach.html");
  const auto ok = runCli({"view", folder});
  if (ok.exit_code == 0) {  // where the viewer's three.js modules are installed
    CHECK(readFile(victim) == "kept\n");
    CHECK(fs::is_regular_file(fs::symlink_status(folder + "/reach.html")));
  }
  // a crafted log: its case is named to climb three folders up
  std::string log = readFile(folder + "/poses.csv");
  for (std::size_t at = log.find(",reach,"); at != std::string::npos; at = log.find(",reach,", at))
    log.replace(at, 7, ",../../../pwnview,");
  std::ofstream(folder + "/poses.csv", std::ios::trunc) << log;
  const auto r = runCli({"view", folder});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("poses.csv:2: case name: '../../../pwnview' is not a valid name"));
  CHECK_FALSE(fs::exists(dir.path() + "/../pwnview.html"));
  CHECK_FALSE(fs::exists(fs::path(folder) / "../../../pwnview.html"));
}

TEST_CASE("view, gltf and replay refuse a log or summary that is a FIFO or a link to /dev/zero, without blocking",
          "[tools][outputs]") {
  TempDir dir;
  const std::string scene = dir.write("probe.yaml", kScene);
  REQUIRE(runCli({"run", scene, "--out", dir.path() + "/out"}).exit_code == 0);
  const std::string folder = dir.path() + "/out/probe";
  const std::string glb = dir.path() + "/probe.glb", mp4 = dir.path() + "/probe.mp4";
  for (const char* file : {"poses.csv", "summary.json"}) {
    const std::string kept = folder + "/kept";
    fs::rename(folder + "/" + file, kept);
    for (int special = 0; special < 2; ++special) {
      if (special == 0)
        REQUIRE(::mkfifo((folder + "/" + file).c_str(), 0600) == 0);
      else
        fs::create_symlink("/dev/zero", folder + "/" + file);
      for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
               {"view", folder}, {"gltf", folder, "-o", glb}, {"replay", folder, "--video", mp4}}) {
        const auto r = runBounded(args);
        INFO(args.front() << " with " << file << (special ? " -> /dev/zero" : " a FIFO") << ": " << r.err);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(file));
      }
      fs::remove(folder + "/" + file);
    }
    fs::rename(kept, folder + "/" + file);
  }
}

TEST_CASE("a pose log holding a non-finite number is refused where it is read back", "[tools][outputs]") {
  TempDir dir;
  const std::string scene = dir.write("probe.yaml", kScene);
  REQUIRE(runCli({"run", scene, "--out", dir.path() + "/out"}).exit_code == 0);
  const std::string folder = dir.path() + "/out/probe";
  std::string log = readFile(folder + "/poses.csv");
  const std::size_t row = log.find('\n') + 1;
  std::size_t field = row;
  for (int k = 0; k < 5; ++k) field = log.find(',', field) + 1;  // x, after scene, case, step, time, link
  log.replace(field, log.find(',', field) - field, "inf");
  std::ofstream(folder + "/poses.csv", std::ios::trunc) << log;
  const auto r = runCli({"gltf", folder, "-o", dir.path() + "/x.glb"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("poses.csv:2: expected a finite number, got 'inf'"));
  CHECK_FALSE(fs::exists(dir.path() + "/x.glb"));
}

TEST_CASE("a package:// mesh name that climbs out of its package names no file, and strict rules refuse it",
          "[tools][outputs]") {
  TempDir dir;
  fs::create_directories(dir.path() + "/pkg/meshes");
  dir.write("pkg/package.xml", "<package><name>pkg</name></package>\n");
  const std::string urdf = dir.write(
      "pkg/robot.urdf",
      "<robot name=\"r\"><link name=\"a\"><visual><geometry><mesh filename=\"package://pkg/../../../../../etc/passwd\"/>"
      "</geometry></visual></link></robot>\n");
  const auto r = runCli({"check", urdf, "--package-path", dir.path()});
  CHECK(r.exit_code == 0);  // a mesh found nowhere: a warning, and the robot drawn without it
  CHECK_THAT(r.out, Contains("climbs out of package 'pkg'"));
  CHECK_THAT(r.out, Contains("mesh files: 1, 0 found and readable, 1 found nowhere"));
  const auto strict = runCli({"check", "--strict", urdf, "--package-path", dir.path()});
  CHECK(strict.exit_code == 2);
  CHECK_THAT(strict.err, Contains("climbs out of package 'pkg'"));
}

namespace {

// every regular file under `folder` with its bytes, and every folder, by relative path
std::map<std::string, std::string> snapshotTree(const std::string& folder) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    out[fs::relative(e.path(), folder).string()] = e.is_regular_file() ? readFile(e.path().string()) : "<folder>";
  return out;
}

}  // namespace

TEST_CASE("a rerun that fails on a full disk leaves the earlier results as they were", "[tools][outputs]") {
  TempDir dir;
  const std::string scene = dir.write(
      "plotted.yaml", "name: plotted\nrobot: {urdf: toy_arm}\ncases:\n  - {name: reach, drive: [0.6, 0.2, 0.1], "
                      "duration: 1.0, log_every: 6}\noutput: {joint_states: true}\n");
  REQUIRE(runCli({"run", scene, "--out", dir.path() + "/out"}).exit_code == 0);
  const std::string folder = dir.path() + "/out/plotted";
  const auto before = snapshotTree(folder);
  REQUIRE(before.count("summary.json") == 1);
  REQUIRE(before.count("reach_deviation.png") == 1);
  // files may grow to 4 kB only: the logs of the rerun cannot be written
  const auto r = tools_test::runCliWithFileLimit({"run", scene, "--out", dir.path() + "/out"}, 4096);
  CHECK(r.exit_code == 2);
  CHECK(snapshotTree(folder) == before);
}
