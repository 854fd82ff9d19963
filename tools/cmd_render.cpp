// robosandbox render [--robot toy_arm|FILE.urdf] --qpos A,B,C [--out FILE.png] [--depth FILE.png]
//   [--segmentation FILE.png] [--width W --height H] [--camera-position X,Y,Z --look-at X,Y,Z --fov DEG]
//   [--no-shadows] [--samples 1|4]
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "robot/model/collision_visuals.h"
#include "robot/builtin/builtin_robots.h"
#include "io/atomic_file.h"
#include "render/camera.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/render_module_loader.h"

namespace tools {
namespace {

namespace fs = std::filesystem;

std::optional<Eigen::Vector3d> parsePoint(const std::string& text, const char* flag) {
  if (text.empty()) return std::nullopt;
  const Eigen::VectorXd v = parseValueList(text, flag);
  if (v.size() != 3)
    throw UsageError(std::string(flag) + ": expected 3 values X,Y,Z in metres, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v);
}

// "dir/name.png" -> "dir/name" + suffix
std::string besides(const std::string& path, const std::string& suffix) {
  fs::path p(path);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

// Refuses before anything is rendered an output that can certainly not be written: a folder, or a path below
// a file or in a folder that cannot be written.
void checkOutputPath(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw io::OutputError(path + ": is a directory");
  fs::path parent = fs::absolute(path, ec).parent_path();
  while (!parent.empty() && !fs::exists(parent, ec) && parent != parent.parent_path()) parent = parent.parent_path();
  if (!fs::is_directory(parent, ec))
    throw io::OutputError(path + ": cannot create folder: " + parent.string() + " is not a directory");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw io::OutputError(path + ": cannot write in " + parent.string());
}

}  // namespace

CommandAction addRenderCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string qpos;
    std::string out = "out/render.png";
    std::string depth, segmentation;
    int width = 640, height = 480;
    std::string camera_position, look_at;
    double fov = 40.0;
    bool no_shadows = false;
    int samples = 4;
    std::string base, ground = "0";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a robot off-screen (OSMesa or EGL): RGB, depth and segmentation PNGs plus the camera as JSON");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file (meshes resolved against its folder)");
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)");
  addGlOption(cmd);
  cmd->add_option("--out", o->out, "RGB PNG to write; the camera JSON goes beside it as .json")
      ->capture_default_str()
      ->check(nonEmpty("a file name"));
  cmd->add_option("--depth", o->depth, "16-bit depth PNG to write, millimetres along the optical axis, 0 = none")
      ->check(nonEmpty("a file name"));
  cmd->add_option("--segmentation", o->segmentation,
                  "16-bit label PNG to write (link index + 1, 0 = background), with a coloured _preview.png")
      ->check(nonEmpty("a file name"));
  cmd->add_option("--width", o->width, "Image width, pixels")->capture_default_str();
  cmd->add_option("--height", o->height, "Image height, pixels")->capture_default_str();
  cmd->add_option("--camera-position", o->camera_position, "Camera position X,Y,Z in metres (default: framed)");
  cmd->add_option("--look-at", o->look_at, "Point looked at X,Y,Z in metres (default: the robot's centre)");
  cmd->add_option("--fov", o->fov, "Vertical field of view, degrees")->capture_default_str();
  cmd->add_flag("--no-shadows", o->no_shadows, "Draw without the shadow map");
  cmd->add_option("--samples", o->samples, "Multisampling of the RGB image: 1 or 4")->capture_default_str();
  cmd->add_option("--base", o->base,
                  "The root link in the world: X,Y,Z[,ROLL,PITCH,YAW] (m, rad), or auto: lifted so that the "
                  "robot's lowest collision point at q (visual, without collision geometry) touches the ground "
                  "(default: the origin)");
  cmd->add_option("--ground", o->ground, "The ground plane's height z in metres, or none")->capture_default_str();
  return [o] {
    // every argument checked before anything is loaded, rendered or written
    for (auto [value, flag] : {std::pair{o->width, "--width"}, std::pair{o->height, "--height"}})
      if (value < 1 || value > render::kMaxImageSide)
        throw UsageError(std::string(flag) + ": expected 1 to " + std::to_string(render::kMaxImageSide) +
                         " pixels, got " + std::to_string(value));
    if (!(o->fov > 0.0 && o->fov < 180.0))
      throw UsageError("--fov: expected a vertical field of view in (0, 180) degrees, got " + std::to_string(o->fov));
    if (o->samples != 1 && o->samples != 4)
      throw UsageError("--samples: expected 1 or 4, got " + std::to_string(o->samples));
    const std::optional<Eigen::Vector3d> position = parsePoint(o->camera_position, "--camera-position");
    const std::optional<Eigen::Vector3d> look_at = parsePoint(o->look_at, "--look-at");
    if (position && look_at && (*position - *look_at).norm() < 1e-9)
      throw UsageError("--look-at: expected a point other than --camera-position, got " + o->look_at);
    if (o->out.empty()) throw UsageError("--out: expected a file name");
    const BaseSpec base = parseBase(o->base);
    const bool ground = o->ground != "none";
    const double ground_height = ground ? parseValue(o->ground, "--ground") : 0.0;
    if (!std::isfinite(ground_height) || std::abs(ground_height) > 1e6)
      throw UsageError("--ground: expected a height within 1e6 m or none, got " + o->ground);
    // the camera JSON and the label preview go beside their images: a device or FIFO has no such place (and
    // /dev/null.json would be a file among the devices)
    for (const auto& [flag, p] : {std::pair{"--out", o->out}, std::pair{"--segmentation", o->segmentation}}) {
      struct stat st {};
      if (!p.empty() && ::stat(p.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
        throw UsageError(std::string(flag) + ": expected a file, got '" + p +
                         "', a device or FIFO, which has no folder for the files written beside it");
    }
    const std::string json_path = besides(o->out, ".json");
    const std::string preview_path = o->segmentation.empty() ? "" : besides(o->segmentation, "_preview.png");
    std::vector<std::string> paths = {o->out, json_path};
    for (const std::string& p : {o->depth, o->segmentation, preview_path})
      if (!p.empty()) paths.push_back(p);
    for (size_t i = 0; i < paths.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (fs::absolute(paths[i]).lexically_normal() == fs::absolute(paths[j]).lexically_normal())
          throw UsageError("output files: expected distinct paths, got " + paths[i] + " twice");
    for (const std::string& p : paths) checkOutputPath(p);

    const robot::Model loaded = loadRobot(o->robot);
    const bool from_collisions = robot::hasOnlyCollisions(loaded);
    if (from_collisions)
      std::cerr << "warning: robot '" << loaded.name() << "' has no visuals; drawn from its collision shapes\n";
    const robot::Model model = from_collisions ? robot::withCollisionsAsVisuals(loaded) : loaded;
    drawing::RenderJob job;
    job.model = &model;
    job.q = parseQpos(o->qpos, model);
    model.checkConfiguration(job.q);
    if (!robot::findBuiltinRobot(o->robot.robot)) job.robot_folder = fs::absolute(o->robot.robot).parent_path().string();
    job.width = o->width;
    job.height = o->height;
    job.fov_y_deg = o->fov;
    job.position = position;
    job.look_at = look_at;
    job.shadows = !o->no_shadows;
    job.samples = o->samples;
    job.out = o->out;
    job.json = json_path;
    job.depth = o->depth;
    job.segmentation = o->segmentation;
    job.preview = preview_path;
    job.X_WR = base.X_WR;
    job.base_auto = base.automatic;
    job.ground = ground;
    job.ground_height = ground_height;
    const std::vector<std::string> written = renderModule().render(job);
    for (const std::string& p : written)
      std::cout << (p == json_path ? "camera " : "wrote ") << p << "\n";
    return 0;
  };
}

}  // namespace tools
