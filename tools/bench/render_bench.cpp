// Off-screen rendering of the toy arm at 640x480: frames with and without shadows and multisampling, with and
// without the PNG, the label and depth pass, and the `robosandbox render` process from start to PNG on disk. Each
// also reports "cpu_ms": the CPU time of every thread of the process (llvmpipe's, the PNG encoder's) per frame,
// which a machine shared with other work inflates far less than the real time. MuJoCo's renderer on the same
// scene is in mujoco_bench.cpp.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "bench_common.h"
#include "robot/kinematics/kinematics.h"
#include "render/framing.h"
#include "image/png.h"
#include "render/renderer.h"

extern char** environ;

namespace {


// One renderer per look, built on first use, with the camera that frames the toy arm's workspace.
struct Setup {
  std::unique_ptr<render::Renderer> renderer;
  render::Camera camera;
  std::vector<render::Camera> orbit;  // the same camera turned about the vertical through its look-at point
  robot::KinematicsData data{bench::toyArm()};
};

// Kept for the whole process and never destroyed: a GL context torn down among the static destructors, after
// Mesa's own, crashes.
Setup& setup(bool shadows, int samples) {
  static Setup* cache[2][2] = {};
  Setup*& s = cache[shadows ? 1 : 0][samples > 1 ? 1 : 0];
  if (!s) {
    s = new Setup;
    render::RenderOptions o;
    o.shadows = shadows;
    o.samples = samples;
    s->renderer = std::make_unique<render::Renderer>(bench::toyArm(), o);
    render::FramingDef f;
    f.width = 640;
    f.height = 480;
    s->camera = render::Camera::create(render::frameBox(render::workspaceBounds(bench::toyArm(), *s->renderer), f));
    for (int k = 0; k < 64; ++k) {
      render::CameraDef d = s->camera.def();
      const Eigen::Vector3d r = d.position - d.look_at;
      d.position = d.look_at + Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ()) * r;
      s->orbit.push_back(render::Camera::create(d));
    }
  }
  return *s;
}

// Renders a new configuration per iteration; with `png` also encodes the RGB image (the default options) and
// reports the encoding's share of the real time as "png_ms".
// With `moving`, each frame's camera is another of the orbit's, so that nothing drawn for the last one holds.
void renderFrames(benchmark::State& state, bool shadows, int samples, bool png, render::RenderOutputs outputs = {},
                  bool moving = false) {
  Setup& s = setup(shadows, samples);
  const auto& qs = bench::toyArmConfigurations();
  render::Frame frame;
  size_t i = 0, bytes = 0;
  double png_ns = 0;
  std::string encoded;  // reused, as a program writing frame after frame would
  robot::forwardKinematics(bench::toyArm(), qs[0], s.data);
  s.renderer->render(s.data.X_WL, s.camera, outputs, frame);  // compiles what this look needs
  const double cpu_before = bench::processCpuMs();
  for (auto _ : state) {
    robot::forwardKinematics(bench::toyArm(), qs[i & 1023], s.data);
    s.renderer->render(s.data.X_WL, moving ? s.orbit[i & 63] : s.camera, outputs, frame);
    ++i;
    if (png) {
      const auto t0 = std::chrono::steady_clock::now();
      image::encodePng(frame.colour, encoded);
      png_ns += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
      bytes += encoded.size();
      benchmark::DoNotOptimize(encoded.data());
    }
    benchmark::ClobberMemory();
  }
  state.counters["cpu_ms"] = (bench::processCpuMs() - cpu_before) / static_cast<double>(state.iterations());
  state.counters["triangles"] = static_cast<double>(s.renderer->triangleCount());
  if (png) state.counters["png_ms"] = png_ns / 1e6 / static_cast<double>(state.iterations());
  if (png) state.counters["png_bytes"] = static_cast<double>(bytes) / static_cast<double>(state.iterations());
}

void BM_RenderShadowsMsaa640x480Png(benchmark::State& state) { renderFrames(state, true, 4, true); }
BENCHMARK(BM_RenderShadowsMsaa640x480Png)->UseRealTime();

void BM_RenderPlain640x480Png(benchmark::State& state) { renderFrames(state, false, 1, true); }
BENCHMARK(BM_RenderPlain640x480Png)->UseRealTime();

// the camera moving every frame: the sky and ground drawn anew each time
void BM_RenderPlainMovingCamera640x480Png(benchmark::State& state) { renderFrames(state, false, 1, true, {}, true); }
BENCHMARK(BM_RenderPlainMovingCamera640x480Png)->UseRealTime();

void BM_RenderPlainMovingCamera640x480(benchmark::State& state) { renderFrames(state, false, 1, false, {}, true); }
BENCHMARK(BM_RenderPlainMovingCamera640x480)->UseRealTime();

void BM_RenderShadowsMsaaMovingCamera640x480Png(benchmark::State& state) {
  renderFrames(state, true, 4, true, {}, true);
}
BENCHMARK(BM_RenderShadowsMsaaMovingCamera640x480Png)->UseRealTime();

void BM_RenderShadowsMsaa640x480(benchmark::State& state) { renderFrames(state, true, 4, false); }
BENCHMARK(BM_RenderShadowsMsaa640x480)->UseRealTime();

void BM_RenderPlain640x480(benchmark::State& state) { renderFrames(state, false, 1, false); }
BENCHMARK(BM_RenderPlain640x480)->UseRealTime();

void BM_RenderDepthAndLabels640x480(benchmark::State& state) {
  renderFrames(state, false, 1, false, render::RenderOutputs{false, true, true});
}
BENCHMARK(BM_RenderDepthAndLabels640x480)->UseRealTime();

// One rendered frame (shadows, 4x MSAA) encoded again and again through `options`; counters: the process's CPU
// time per image (cpu_ms) and the file's size (png_bytes).
void encodeFrame(benchmark::State& state, const image::PngOptions& options) {
  Setup& s = setup(true, 4);
  robot::forwardKinematics(bench::toyArm(), bench::toyArmConfigurations()[0], s.data);
  const render::Frame frame = s.renderer->render(s.data.X_WL, s.camera);
  std::string encoded;
  const double cpu_before = bench::processCpuMs();
  for (auto _ : state) {
    image::encodePng(frame.colour, encoded, options);
    benchmark::DoNotOptimize(encoded.data());
  }
  state.counters["cpu_ms"] = (bench::processCpuMs() - cpu_before) / static_cast<double>(state.iterations());
  state.counters["png_bytes"] = static_cast<double>(encoded.size());
}

// the default: libdeflate level 1
void BM_PngEncodeRgb640x480(benchmark::State& state) { encodeFrame(state, {}); }
BENCHMARK(BM_PngEncodeRgb640x480)->UseRealTime();

// the same through libpng's zlib stream, level 1, rows likewise unfiltered: the reference for the chunk framed
// by hand in image/png.cpp
void BM_PngEncodeRgb640x480Zlib(benchmark::State& state) {
  encodeFrame(state, {1, image::PngOptions::Deflater::zlib});
}
BENCHMARK(BM_PngEncodeRgb640x480Zlib)->UseRealTime();

// The whole `robosandbox render` process at its defaults (640x480, shadows, 4x MSAA): start, load the toy arm,
// render, encode, write the PNG and the camera JSON, exit.
void BM_RenderCommandProcess(benchmark::State& state) {
  const std::string dir = (std::filesystem::temp_directory_path() / "robosandbox_render_bench").string();
  const std::string out = dir + "/arm.png";
  std::vector<std::string> args = {ROBOSANDBOX_CLI, "render", "--qpos", "0.7,-0.4,0.3", "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  double child_cpu_ms = 0;
  for (auto _ : state) {
    pid_t pid = 0;
    if (posix_spawn(&pid, ROBOSANDBOX_CLI, &actions, nullptr, argv.data(), environ) != 0) {
      state.SkipWithError("cannot start " ROBOSANDBOX_CLI);
      break;
    }
    int status = 0;
    rusage usage{};
    while (wait4(pid, &status, 0, &usage) < 0) {
    }
    child_cpu_ms += (static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
                     static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-3);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("robosandbox render failed");
      break;
    }
  }
  posix_spawn_file_actions_destroy(&actions);
  if (state.iterations() > 0) state.counters["cpu_ms"] = child_cpu_ms / static_cast<double>(state.iterations());
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}
BENCHMARK(BM_RenderCommandProcess)->UseRealTime()->Unit(benchmark::kNanosecond);

}  // namespace
