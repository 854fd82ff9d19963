// robosandbox render: what it writes, that the same render gives the same bytes, and its errors (exit 2, one
// line naming the problem, nothing written).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "../tools/cli_runner.h"
#include "image/png.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using tools_test::readFile;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

// The names of the files in a folder, sorted.
std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(e.path().lexically_relative(dir));
  std::sort(names.begin(), names.end());
  return names;
}

// Runs the CLI with LP_NUM_THREADS set to `threads` ("" leaves it unset).
tools_test::CliResult runWithThreads(const std::vector<std::string>& args, const char* threads) {
  const char* old = std::getenv("LP_NUM_THREADS");
  const std::string saved = old ? old : "";
  if (*threads)
    setenv("LP_NUM_THREADS", threads, 1);
  else
    unsetenv("LP_NUM_THREADS");
  tools_test::CliResult r = runCli(args);
  if (old)
    setenv("LP_NUM_THREADS", saved.c_str(), 1);
  else
    unsetenv("LP_NUM_THREADS");
  return r;
}

void requireRefused(const tools_test::CliResult& r, const std::string& what, const TempDir& dir,
                    const std::vector<std::string>& before = {}) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Contains(what));
  CHECK(filesIn(dir.path()) == before);
}

}  // namespace

TEST_CASE("render writes RGB, depth, labels, a label preview and the camera JSON, and prints their paths",
          "[render][cli]") {
  TempDir dir;
  const std::string out = dir.path() + "/shots/arm.png", depth = dir.path() + "/arm_depth.png",
                    seg = dir.path() + "/arm_labels.png";
  const auto r = runCli({"render", "--qpos", "pi/4,-pi/6,0.3", "--out", out, "--depth", depth, "--segmentation", seg,
                         "--width", "320", "--height", "240", "--samples", "1", "--no-shadows"});
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const std::string json = dir.path() + "/shots/arm.json", preview = dir.path() + "/arm_labels_preview.png";
  CHECK(r.out == "wrote " + out + "\nwrote " + depth + "\nwrote " + seg + "\nwrote " + preview + "\ncamera " + json +
                     "\n");
  const auto rgb = image::decodePng(readFile(out));
  CHECK((rgb.width == 320 && rgb.height == 240 && rgb.channels == 3 && rgb.bit_depth == 8));
  for (const std::string& p : {depth, seg}) {
    const auto g = image::decodePng(readFile(p));
    CHECK((g.width == 320 && g.height == 240 && g.channels == 1 && g.bit_depth == 16));
  }
  CHECK(image::decodePng(readFile(preview)).channels == 3);
  const nlohmann::json j = nlohmann::json::parse(readFile(json));
  CHECK(j["width"] == 320);
  CHECK(j["labels"]["1"] == "base");
}

TEST_CASE("the same render twice gives identical bytes, and so does one with another LP_NUM_THREADS",
          "[render][cli]") {
  TempDir dir;
  std::vector<std::string> args = {"render", "--qpos", "1.2,0.5,-0.4", "--width", "400", "--height", "300"};
  std::vector<std::vector<std::string>> bytes;
  for (const char* threads : {"", "", "1", "2", "0"}) {
    const std::string stem = dir.path() + "/run" + std::to_string(bytes.size());
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", stem + ".png", "--depth", stem + "_d.png", "--segmentation", stem + "_s.png"});
    const auto r = runWithThreads(a, threads);
    INFO("LP_NUM_THREADS=" << threads << " stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    bytes.push_back({readFile(stem + ".png"), readFile(stem + "_d.png"), readFile(stem + "_s.png")});
  }
  for (size_t i = 1; i < bytes.size(); ++i) {
    INFO("run " << i);
    CHECK(bytes[i][0] == bytes[0][0]);
    CHECK(bytes[i][1] == bytes[0][1]);
    CHECK(bytes[i][2] == bytes[0][2]);
  }
}

TEST_CASE("a render from cached programs gives the same bytes as one compiled from source", "[render][cli]") {
  TempDir dir;
  const std::vector<std::string> args = {"render", "--qpos", "0.4,0.9,0.2", "--width", "320", "--height", "240"};
  std::vector<std::string> bytes;
  // compiled from source (the caches off), then twice from the caches (the first of which may fill them)
  for (const char* cache_off : {"true", "", ""}) {
    const std::string stem = dir.path() + "/run" + std::to_string(bytes.size());
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", stem + ".png"});
    const char* old = std::getenv("MESA_SHADER_CACHE_DISABLE");
    const std::string saved = old ? old : "";
    if (*cache_off)
      setenv("MESA_SHADER_CACHE_DISABLE", cache_off, 1);
    else
      unsetenv("MESA_SHADER_CACHE_DISABLE");
    const auto r = runCli(a);
    if (old)
      setenv("MESA_SHADER_CACHE_DISABLE", saved.c_str(), 1);
    else
      unsetenv("MESA_SHADER_CACHE_DISABLE");
    INFO("MESA_SHADER_CACHE_DISABLE=" << cache_off << " stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    bytes.push_back(readFile(stem + ".png"));
  }
  CHECK(bytes[1] == bytes[0]);
  CHECK(bytes[2] == bytes[0]);
}

TEST_CASE("render refuses an unwritable output path with exit 2 and writes nothing", "[render][cli]") {
  TempDir dir;
  const std::string blocker = dir.write("blocker", "a file, not a folder");
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", blocker + "/x.png"}), blocker, dir, {"blocker"});
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", dir.path() + "/ok.png", "--depth", blocker + "/d.png"}),
                 blocker, dir, {"blocker"});
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", dir.path()}), "is a directory", dir, {"blocker"});
}

TEST_CASE("render refuses a zero or absurd resolution, a bad field of view or sample count with exit 2",
          "[render][cli]") {
  TempDir dir;
  const std::string out = dir.path() + "/x.png";
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", out, "--width", "0"}),
                 "--width: expected 1 to 8192 pixels, got 0", dir);
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", out, "--height", "100000"}),
                 "--height: expected 1 to 8192 pixels, got 100000", dir);
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", out, "--fov", "0"}), "--fov", dir);
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", out, "--samples", "2"}),
                 "--samples: expected 1 or 4, got 2", dir);
}

TEST_CASE("render refuses a camera whose look-at equals its position, or bad joint values, with exit 2",
          "[render][cli]") {
  TempDir dir;
  const std::string out = dir.path() + "/x.png";
  requireRefused(
      runCli({"render", "--qpos", "0,0,0", "--out", out, "--camera-position", "1,2,3", "--look-at", "1,2,3"}),
      "--look-at: expected a point other than --camera-position", dir);
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", out, "--camera-position", "1,2"}),
                 "--camera-position: expected 3 values", dir);
  requireRefused(runCli({"render", "--qpos", "0,0", "--out", out}), "expected 3 joint values, got 2", dir);
  requireRefused(runCli({"render", "--qpos", "0,0,0", "--out", out, "--camera-position", "0,0,8", "--look-at", "0,0,0"}),
                 "camera up", dir);
}

TEST_CASE("render draws a robot that has only collision shapes from them, with a warning", "[render][cli]") {
  TempDir dir;
  const std::string urdf = dir.write(
      "bare.urdf",
      "<robot name=\"bare\"><link name=\"block\"><collision><origin xyz=\"0 0 0.5\"/><geometry>"
      "<box size=\"1 1 1\"/></geometry></collision></link></robot>\n");
  const std::string out = dir.path() + "/bare.png", seg = dir.path() + "/bare_labels.png";
  const auto r = runCli({"render", "--robot", urdf, "--out", out, "--segmentation", seg, "--camera-position",
                         "3,3,2", "--look-at", "0,0,0.5"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err == "warning: robot 'bare' has no visuals; drawn from its collision shapes\n");
  const auto labels = image::decodePng(readFile(seg));
  int block = 0;
  for (int y = 0; y < labels.height; ++y)
    for (int x = 0; x < labels.width; ++x) block += labels.at(x, y) != 0;
  CHECK(block > labels.width * labels.height / 50);
}

TEST_CASE("render --base auto lifts a legged robot onto the ground so that its feet show, and --ground moves it",
          "[render][cli]") {
  TempDir dir;
  // a body at the root with two legs hanging 0.5 m below it, each ending in a foot link
  std::string urdf = "<robot name=\"legs\"><link name=\"body\"><visual><geometry><box size=\"0.6 0.3 0.1\"/>"
                     "</geometry></visual></link>";
  for (const char* side : {"left", "right"}) {
    const std::string y = std::string(side) == "left" ? "0.1" : "-0.1";
    urdf += std::string("<link name=\"") + side + "_leg\"><visual><origin xyz=\"0 0 -0.2\"/><geometry><cylinder " +
            "radius=\"0.03\" length=\"0.4\"/></geometry></visual></link><link name=\"" + side +
            "_foot\"><visual><geometry><sphere radius=\"0.05\"/></geometry></visual></link>" + "<joint name=\"" +
            side + "_hip\" type=\"revolute\"><parent link=\"body\"/><child link=\"" + side +
            "_leg\"/><origin xyz=\"0 " + y + " 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" " +
            "effort=\"1\" velocity=\"1\"/></joint><joint name=\"" + side + "_ankle\" type=\"fixed\"><parent link=\"" +
            side + "_leg\"/><child link=\"" + side + "_foot\"/><origin xyz=\"0 0 -0.45\"/></joint>";
  }
  const std::string file = dir.write("legs.urdf", urdf + "</robot>\n");
  const auto footPixels = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"render", "--robot", file, "--qpos", "0.3,-0.2", "--out", dir.path() + "/l.png",
                                     "--segmentation", dir.path() + "/l_seg.png", "--camera-position", "2,-2,0.3",
                                     "--look-at", "0,0,0"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runCli(args);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto labels = image::decodePng(readFile(dir.path() + "/l_seg.png"));
    int feet = 0;
    for (int y = 0; y < labels.height; ++y)
      for (int x = 0; x < labels.width; ++x) feet += labels.at(x, y) == 3 || labels.at(x, y) == 5;
    return feet;
  };
  // links in file order: body 1, left_leg 2, left_foot 3, right_leg 4, right_foot 5 (label = index + 1)
  CHECK(footPixels({}) == 0);  // under the ground at z = 0
  CHECK(footPixels({"--base", "auto"}) > 50);
  CHECK(footPixels({"--ground", "none"}) > 50);
  CHECK(footPixels({"--ground", "-1"}) > 50);
  CHECK(footPixels({"--base", "0,0,0.6"}) > 50);
  const auto bad = runCli({"render", "--robot", file, "--qpos", "0,0", "--base", "1,2", "--out", dir.path() + "/x.png"});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("--base: expected X,Y,Z or X,Y,Z,ROLL,PITCH,YAW or auto, got 2 values"));
}

TEST_CASE("render names the link a robot file places beyond any camera, instead of a camera error", "[render][cli]") {
  TempDir dir;
  const std::string urdf = dir.write(
      "far.urdf", "<robot name=\"far\"><link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual>"
                  "</link><link name=\"b\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual></link>"
                  "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
                  "<origin xyz=\"1e308 0 0\"/></joint></robot>");
  const tools_test::CliResult r = runCli({"render", "--robot", urdf, "--out", dir.path() + "/far.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err == "robosandbox: error: link 'b' is at 1e+308 m from the origin, beyond the 1e+12 m a camera can "
                 "frame: the robot's file places it there\n");
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/far.png"));
}

TEST_CASE("render whose depth image cannot be written keeps the earlier render and camera JSON as they were",
          "[render][cli]") {
  TempDir dir;
  const std::string png = dir.path() + "/r.png", json = dir.path() + "/r.json";
  REQUIRE(runCli({"render", "--qpos", "0,0,0", "--out", png, "--width", "64", "--height", "48"}).exit_code == 0);
  const std::string old_png = readFile(png), old_json = readFile(json);
  const auto r = runCli({"render", "--qpos", "0.5,0.2,0.1", "--out", png, "--depth", "/dev/full", "--width", "64",
                         "--height", "48"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("/dev/full: write failed"));
  CHECK(readFile(png) == old_png);
  CHECK(readFile(json) == old_json);
}
