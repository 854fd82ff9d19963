// MuJoCo's renderer on the scene of render_bench.cpp: every visual of the toy arm as a mocap body's geom, a
// checkered ground, a gradient sky and a directional light like ours, from the same camera, at 640x480. MuJoCo
// needs a compatibility context; libmujoco (Debian's libmujoco-dev) is opened at run time (it finds OpenGL through
// OSMesaGetProcAddress, already in this process), so the benchmarks build without linking it and skip where it
// is not installed; without its header they are not built at all. Measured as MuJoCo is used: render and read RGB
// back (mjr_render + mjr_readPixels), and the same plus our PNG encoder for a like-for-like frame. Each reports
// "cpu_ms": the CPU time of every thread of the process per frame.
#if defined(ROBOSANDBOX_BENCH_MUJOCO)  // tools/bench/CMakeLists.txt: where MuJoCo is installed
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include "mujoco_api.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <type_traits>

#include "bench_common.h"
#include "robot/kinematics/kinematics.h"
#include "render/framing.h"
#include "image/png.h"
#include "render/renderer.h"

namespace {


// The camera of render_bench.cpp: the toy arm's workspace framed at 640x480. Its renderer (needed to find the
// workspace) is kept for the whole process: a GL context torn down among the static destructors crashes.
const render::Camera& toyArmCamera() {
  static const render::Camera* camera = [] {
    auto* renderer = new render::Renderer(bench::toyArm());
    render::FramingDef f;
    f.width = 640;
    f.height = 480;
    const render::Aabb workspace = render::workspaceBounds(bench::toyArm(), *renderer);
    return new render::Camera(render::Camera::create(render::frameBox(workspace, f)));
  }();
  return *camera;
}

using bench::MujocoApi;

// One MuJoCo scene per look, built on first use and kept (as the renderers of render_bench.cpp).
struct MujocoSetup {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> default_buffer = std::vector<std::uint8_t>(16 * 16 * 4);
  mjModel* model = nullptr;
  mjData* data = nullptr;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext gl;
  std::vector<std::pair<int, robot::Pose>> shapes;  // per mocap body: link, X_LG
  std::string error;
};

std::string mjcfScene(const robot::Model& model, std::vector<std::pair<int, robot::Pose>>& shapes, bool shadows,
                      int samples) {
  std::string x = "<mujoco><visual><quality offsamples=\"" + std::to_string(samples > 1 ? samples : 0) +
                  "\"/><global offwidth=\"640\" offheight=\"480\"/></visual><asset>"
                  "<texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.5 0.66 0.86\" "
                  "rgb2=\"0.86 0.89 0.93\" width=\"256\" height=\"256\"/>"
                  "<texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.8 0.81 0.83\" "
                  "rgb2=\"0.68 0.69 0.72\" width=\"256\" height=\"256\"/>"
                  "<material name=\"grid\" texture=\"grid\" texrepeat=\"60 60\"/></asset><worldbody>"
                  "<light directional=\"true\" castshadow=\"" + std::string(shadows ? "true" : "false") +
                  "\" pos=\"0 0 10\" dir=\"0.45 0.55 -1\"/>"
                  "<geom type=\"plane\" size=\"60 60 0.1\" material=\"grid\"/>";
  char buf[256];
  for (size_t l = 0; l < model.links().size(); ++l)
    for (const robot::Shape& v : model.links()[l].visuals) {
      const robot::Geometry& g = v.geometry;
      const Eigen::Vector3d c = v.rgba ? Eigen::Vector3d(v.rgba->head<3>()) : Eigen::Vector3d(0.6, 0.6, 0.62);
      if (g.type == robot::GeometryType::Box)
        std::snprintf(buf, sizeof buf, "type=\"box\" size=\"%g %g %g\"", g.box_size.x() / 2, g.box_size.y() / 2,
                      g.box_size.z() / 2);
      else if (g.type == robot::GeometryType::Sphere)
        std::snprintf(buf, sizeof buf, "type=\"sphere\" size=\"%g\"", g.radius);
      else if (g.type == robot::GeometryType::Cylinder || g.type == robot::GeometryType::Capsule)
        std::snprintf(buf, sizeof buf, "type=\"%s\" size=\"%g %g\"",
                      g.type == robot::GeometryType::Capsule ? "capsule" : "cylinder", g.radius, g.length / 2);
      else
        continue;  // meshes: the toy arm has none
      x += "<body mocap=\"true\"><geom " + std::string(buf);
      std::snprintf(buf, sizeof buf, " rgba=\"%g %g %g 1\"/></body>", c.x(), c.y(), c.z());
      x += buf;
      shapes.emplace_back(static_cast<int>(l), v.X_LG);
    }
  return x + "</worldbody></mujoco>";
}

MujocoSetup* mujocoSetup(bool shadows, int samples, std::string& error) {
  static MujocoSetup* cache[2][2] = {};
  MujocoSetup*& s = cache[shadows ? 1 : 0][samples > 1 ? 1 : 0];
  const MujocoApi* mj = MujocoApi::get();
  if (!mj) {
    error = "MuJoCo is not installed (Debian: libmujoco-dev)";
    return nullptr;
  }
  if (s) return s;
  s = new MujocoSetup;
  s->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);  // a compatibility context
  if (!s->context || !OSMesaMakeCurrent(s->context, s->default_buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    error = "OSMesa: cannot make a compatibility context for MuJoCo";
    return nullptr;
  }
  const std::string path = (std::filesystem::temp_directory_path() / "robosandbox_mujoco_bench.xml").string();
  std::ofstream(path) << mjcfScene(bench::toyArm(), s->shapes, shadows, samples);
  char message[1000] = "";
  s->model = mj->loadXML(path.c_str(), nullptr, message, sizeof message);
  std::filesystem::remove(path);
  if (!s->model) {
    error = std::string("MuJoCo: ") + message;
    return nullptr;
  }
  s->data = mj->makeData(s->model);
  mj->defaultScene(&s->scene);
  mj->defaultCamera(&s->camera);
  mj->defaultOption(&s->option);
  mj->defaultContext(&s->gl);
  mj->makeScene(s->model, &s->scene, 1000);
  mj->makeContext(s->model, &s->gl, mjFONTSCALE_100);
  mj->setBuffer(mjFB_OFFSCREEN, &s->gl);
  s->scene.flags[mjRND_SHADOW] = shadows ? 1 : 0;
  // our camera as MuJoCo's free camera: look-at, distance, azimuth and elevation of the viewing direction
  const render::CameraDef& def = toyArmCamera().def();
  const Eigen::Vector3d f = (def.look_at - def.position).normalized();
  s->camera.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) s->camera.lookat[k] = def.look_at[k];
  s->camera.distance = (def.look_at - def.position).norm();
  s->camera.azimuth = std::atan2(f.y(), f.x()) * 180.0 / M_PI;
  s->camera.elevation = std::asin(f.z()) * 180.0 / M_PI;
  s->model->vis.global.fovy = static_cast<float>(def.fov_y_deg);
  return s;
}

// Renders the toy arm through MuJoCo, a new configuration per iteration; `png` also encodes it (level 1, SUB).
void mujocoFrames(benchmark::State& state, bool shadows, int samples, bool png) {
  std::string error;
  MujocoSetup* s = mujocoSetup(shadows, samples, error);
  if (!s) {
    state.SkipWithError(error.c_str());
    return;
  }
  const MujocoApi& mj = *MujocoApi::get();
  OSMesaMakeCurrent(s->context, s->default_buffer.data(), GL_UNSIGNED_BYTE, 16, 16);
  const auto& qs = bench::toyArmConfigurations();
  robot::KinematicsData data(bench::toyArm());
  render::RgbImage image;
  image.resize(640, 480);
  const mjrRect viewport = {0, 0, 640, 480};
  size_t i = 0;
  auto frame = [&] {
    robot::forwardKinematics(bench::toyArm(), qs[i++ & 1023], data);
    for (size_t b = 0; b < s->shapes.size(); ++b) {
      const robot::Pose X = data.X_WL[static_cast<size_t>(s->shapes[b].first)] * s->shapes[b].second;
      const Eigen::Quaterniond q(X.R);
      for (int k = 0; k < 3; ++k) s->data->mocap_pos[3 * b + k] = X.p[k];
      const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
      for (int k = 0; k < 4; ++k) s->data->mocap_quat[4 * b + k] = wxyz[k];
    }
    mj.kinematics(s->model, s->data);
    mj.updateScene(s->model, s->data, &s->option, nullptr, &s->camera, mjCAT_ALL, &s->scene);
    mj.renderScene(viewport, &s->scene, &s->gl);
    mj.readPixels(image.pixels.data(), nullptr, viewport, &s->gl);  // bottom-up rows, as MuJoCo gives them
  };
  frame();  // compiles what this look needs
  std::string encoded;
  const double cpu_before = bench::processCpuMs();
  for (auto _ : state) {
    frame();
    if (png) {
      image::encodePng(image, encoded);
      benchmark::DoNotOptimize(encoded.data());
    }
    benchmark::ClobberMemory();
  }
  state.counters["cpu_ms"] = (bench::processCpuMs() - cpu_before) / static_cast<double>(state.iterations());
}

void BM_MujocoShadowsMsaa640x480(benchmark::State& state) { mujocoFrames(state, true, 4, false); }
BENCHMARK(BM_MujocoShadowsMsaa640x480)->UseRealTime();

void BM_MujocoPlain640x480(benchmark::State& state) { mujocoFrames(state, false, 1, false); }
BENCHMARK(BM_MujocoPlain640x480)->UseRealTime();

void BM_MujocoShadowsMsaa640x480Png(benchmark::State& state) { mujocoFrames(state, true, 4, true); }
BENCHMARK(BM_MujocoShadowsMsaa640x480Png)->UseRealTime();

void BM_MujocoPlain640x480Png(benchmark::State& state) { mujocoFrames(state, false, 1, true); }
BENCHMARK(BM_MujocoPlain640x480Png)->UseRealTime();

}  // namespace
#endif
