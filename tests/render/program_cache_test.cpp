// The disk cache of linked programs: filled by a first renderer, used by the next, and a damaged file only means
// compiling again.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../tools/cli_runner.h"
#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "render/renderer.h"

namespace fs = std::filesystem;

namespace {

// Sets an environment variable for the scope, restoring it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_)
      setenv(name_, old_.c_str(), 1);
    else
      unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

std::vector<std::string> cacheFiles(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) files.push_back(e.path().string());
  return files;
}

render::RgbImage renderArm() {
  const robot::Model model = robot::toyArmModel();
  render::Renderer renderer(model);
  render::CameraDef def;
  def.width = 200;
  def.height = 150;
  return renderer.render(robot::computeLinkPoses(model, Eigen::Vector3d(0.3, 0.5, -0.2)), render::Camera::create(def))
      .colour;
}

}  // namespace

TEST_CASE("linked programs are cached on disk, and a damaged cache file is compiled again, not an error",
          "[render]") {
  tools_test::TempDir dir;
  ScopedEnv cache_home("XDG_CACHE_HOME", dir.path());
  ScopedEnv mesa_on("MESA_SHADER_CACHE_DISABLE", "false");
  const std::string folder = dir.path() + "/robosandbox";
  const render::RgbImage first = renderArm();
  const std::vector<std::string> files = cacheFiles(folder);
  CHECK(files.size() >= 3);  // shadow, scene, ground, sky, resolve
  CHECK(renderArm().pixels == first.pixels);
  for (const std::string& f : files) std::ofstream(f, std::ios::binary | std::ios::trunc) << "not a program";
  CHECK(renderArm().pixels == first.pixels);
  for (const std::string& f : files) CHECK(fs::file_size(f) > 100);  // stored again after the compile
}

TEST_CASE("the program cache is off when Mesa's shader cache is", "[render]") {
  tools_test::TempDir dir;
  ScopedEnv cache_home("XDG_CACHE_HOME", dir.path());
  ScopedEnv mesa_off("MESA_SHADER_CACHE_DISABLE", "true");
  renderArm();
  CHECK(cacheFiles(dir.path() + "/robosandbox").empty());
}
