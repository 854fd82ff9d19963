// The two GL paths of the drawing: OSMesa and EGL (Mesa's surfaceless platform here). On llvmpipe both give the
// same images within 1/255, from the command line (`--gl`) and from a scene (`output.gl`); a bad choice is refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "../tools/cli_runner.h"
#include "image/png.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using tools_test::readFile;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

// the EGL drawing module is built where EGL and glvnd's libOpenGL are installed (render/CMakeLists.txt)
bool haveEglModule() {
  if (fs::exists(fs::path(ROBOSANDBOX_CLI).parent_path() / "librobosandbox_render_module_egl.so")) return true;
  WARN("skipped: no EGL drawing module beside " ROBOSANDBOX_CLI " (needs libegl-dev and libopengl-dev)");
  return false;
}

// the largest difference of two decoded PNGs of the same size and format, in units of their sample range
double largestDifference(const std::string& a_file, const std::string& b_file) {
  const image::DecodedPng a = image::decodePng(readFile(a_file)), b = image::decodePng(readFile(b_file));
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  REQUIRE(a.channels == b.channels);
  REQUIRE(a.bit_depth == b.bit_depth);
  REQUIRE(a.samples.size() == b.samples.size());
  REQUIRE(!a.samples.empty());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(a.samples[i]) - static_cast<double>(b.samples[i])));
  return worst / ((1 << a.bit_depth) - 1);
}

}  // namespace

TEST_CASE("render through EGL gives the RGB, depth and label images OSMesa gives, within 1/255", "[render][gl]") {
  if (!haveEglModule()) return;
  TempDir dir;
  for (const char* gl : {"osmesa", "egl"}) {
    const std::string stem = dir.path() + "/" + gl;
    const auto r = runCli({"render", "--gl", gl, "--qpos", "1.2,0.5,-0.4", "--width", "400", "--height", "300", "--out",
                           stem + ".png", "--depth", stem + "_d.png", "--segmentation", stem + "_s.png"});
    INFO(gl << ": " << r.err);
    REQUIRE(r.exit_code == 0);
  }
  for (const char* suffix : {".png", "_d.png", "_s.png"}) {
    INFO("image " << suffix);
    CHECK(largestDifference(dir.path() + "/osmesa" + suffix, dir.path() + "/egl" + suffix) <= 1.0 / 255.0);
  }
}

TEST_CASE("a scene's snapshots through output.gl egl match those through osmesa within 1/255", "[render][gl]") {
  if (!haveEglModule()) return;
  TempDir dir;
  for (const char* gl : {"osmesa", "egl"}) {
    const std::string scene = dir.write(std::string(gl) + ".yaml",
                                        "name: shot\nrobot: {urdf: toy_arm}\n"
                                        "cameras: [{name: cam, width: 320, height: 240}]\n"
                                        "cases:\n  - {name: a, set: [0.3, 0.4, 0.1], steps: 2, "
                                        "snapshots: {at_end: true}}\n"
                                        "output: {gl: " + std::string(gl) + "}\n");
    const auto r = runCli({"run", scene, "--out", dir.path() + "/" + gl});
    INFO(gl << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    REQUIRE(fs::exists(dir.path() + "/" + gl + "/shot/a_2_cam.png"));
  }
  CHECK(largestDifference(dir.path() + "/osmesa/shot/a_2_cam.png", dir.path() + "/egl/shot/a_2_cam.png") <=
        1.0 / 255.0);
}

TEST_CASE("a GL other than auto, osmesa or egl is refused by --gl and by output.gl, with exit 2 and nothing written",
          "[render][gl]") {
  TempDir dir;
  const auto r = runCli({"render", "--gl", "vulkan", "--qpos", "0,0,0", "--out", dir.path() + "/x.png"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("--gl: expected auto, osmesa or egl, got 'vulkan'"));
  CHECK(!fs::exists(dir.path() + "/x.png"));
  const std::string scene = dir.write("bad.yaml",
                                      "robot: {urdf: toy_arm}\ncases:\n  - {name: a, set: [0, 0, 0], steps: 1}\n"
                                      "output: {gl: vulkan}\n");
  const auto s = runCli({"run", scene, "--out", dir.path() + "/out"});
  CHECK(s.exit_code == 2);
  CHECK_THAT(s.err, Contains("bad.yaml:4:14: gl: expected auto, osmesa or egl, got 'vulkan'"));
  CHECK(!fs::exists(dir.path() + "/out/bad"));
}

TEST_CASE("with OSMesa's module missing, --gl auto draws through EGL and --gl osmesa names the file not found",
          "[render][gl]") {
  if (!haveEglModule()) return;
  TempDir dir;
  // the executable beside the EGL module alone, as on a machine whose Mesa has no OSMesa
  const fs::path cli = fs::path(ROBOSANDBOX_CLI), bin = dir.path() + "/bin";
  fs::create_directories(bin);
  fs::copy_file(cli, bin / "robosandbox");
  fs::copy_file(cli.parent_path() / "librobosandbox_render_module_egl.so", bin / "librobosandbox_render_module_egl.so");
  const std::string exe = (bin / "robosandbox").string();
  const auto a = tools_test::runProgram(exe, {"render", "--qpos", "0.3,0.4,0.1", "--out", dir.path() + "/auto.png"});
  INFO(a.err);
  REQUIRE(a.exit_code == 0);
  const auto e = runCli({"render", "--gl", "egl", "--qpos", "0.3,0.4,0.1", "--out", dir.path() + "/egl.png"});
  INFO(e.err);
  REQUIRE(e.exit_code == 0);
  CHECK(readFile(dir.path() + "/auto.png") == readFile(dir.path() + "/egl.png"));
  const auto o =
      tools_test::runProgram(exe, {"render", "--gl", "osmesa", "--qpos", "0,0,0", "--out", dir.path() + "/o.png"});
  CHECK(o.exit_code == 2);
  CHECK_THAT(o.err, Contains("cannot find the render module") && Contains("librobosandbox_render_module.so"));
  CHECK(!fs::exists(dir.path() + "/o.png"));
}
