#include "scenes/scene_writer.h"

#include <cmath>
#include <Eigen/Geometry>
#include <filesystem>

#include "io/text_format.h"
#include "robot/builtin/builtin_robots.h"

namespace scenes {
namespace {

std::string num(double v) { return io::formatShortest(v); }

std::string list(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

// a YAML double-quoted string (names and paths may hold anything)
std::string quoted(const std::string& text) {
  std::string s;
  io::appendJsonString(s, text);  // JSON's escapes are YAML's
  return s;
}

std::string placement(const robot::Pose& X) {
  const Eigen::Quaterniond q(X.R);
  return "position: " + list(X.p) + ", quaternion: " + list(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
}

}  // namespace

std::string sceneYaml(const SceneDef& scene) {
  std::string s;
  if (!scene.name.empty()) s += "name: " + quoted(scene.name) + "\n";
  const bool builtin = robot::findBuiltinRobot(scene.robot) != nullptr;
  s += "robot:\n  urdf: " +
       quoted(builtin ? scene.robot : std::filesystem::absolute(scene.robot).lexically_normal().string()) + "\n";
  s += "  base: {" + placement(scene.X_WR) + "}\n";
  if (!scene.package_paths.empty()) {
    s += "  package_path: [";
    for (std::size_t i = 0; i < scene.package_paths.size(); ++i) s += (i ? ", " : "") + quoted(scene.package_paths[i]);
    s += "]\n";
  }
  if (scene.strict) s += "  strict: true\n";
  if (!scene.world.fixed_base) s += "  fixed_base: false\n";
  s += "  friction: " + num(scene.world.link_friction) + "\n";
  if (!scene.drives.empty()) s += "  drives:\n";
  for (const SceneDrive& d : scene.drives) {
    s += "    " + quoted(d.joint) + ": {stiffness: " + num(d.drive.stiffness) + ", damping: " + num(d.drive.damping);
    if (std::isfinite(d.drive.force_limit)) s += ", force_limit: " + num(d.drive.force_limit);
    s += std::string(", gravity_compensation: ") + (d.drive.gravity_compensation ? "true" : "false") + "}\n";
  }
  const world::WorldSettings& w = scene.world;
  s += "world:\n  gravity: " + list(w.gravity) + "\n  timestep: " + num(w.timestep) + "\n";
  if (w.solver_iterations > 0) s += "  solver_iterations: " + std::to_string(w.solver_iterations) + "\n";
  if (w.ground.enabled)
    s += "  ground: {height: " + num(w.ground.height) + ", friction: " + num(w.ground.friction) + "}\n";
  s += std::string("  feed_forward: ") + (w.feed_forward ? "true" : "false") + "\n";
  s += std::string("  drive: ") + (w.drive == world::Drive::ComputedTorque ? "computed_torque" : "motors") + "\n";
  s += "  drive_bandwidth: " + num(w.drive_bandwidth) + "\n";
  if (!scene.bodies.empty()) s += "bodies:\n";
  static const char* const kShape[] = {"box", "cylinder", "sphere", "capsule", "mesh"};
  for (const world::BodyDef& b : scene.bodies) {
    const robot::Geometry& g = b.geometry;
    s += "  - {name: " + quoted(b.name) + ", shape: " + kShape[static_cast<int>(g.type)];
    if (g.type == robot::GeometryType::Box) s += ", size: " + list(g.box_size);
    else s += ", radius: " + num(g.radius);
    if (g.type == robot::GeometryType::Cylinder || g.type == robot::GeometryType::Capsule)
      s += ", length: " + num(g.length);
    s += ", " + placement(b.X_WB);
    if (b.is_static) {
      s += ", static: true";
    } else {
      s += ", mass: " + num(b.mass) + ", velocity: " + list(b.v_WB) + ", angular_velocity: " + list(b.w_WB);
    }
    if (b.rolling_friction > 0) s += ", rolling_friction: " + num(b.rolling_friction);
    if (b.spinning_friction > 0) s += ", spinning_friction: " + num(b.spinning_friction);
    s += ", friction: " + num(b.friction) + ", restitution: " + num(b.restitution) + ", color: " + list(b.rgba) +
         "}\n";
  }
  if (!scene.cameras.empty()) s += "cameras:\n";
  for (const world::CameraDef& c : scene.cameras)
    s += "  - {name: " + quoted(c.name) + ", position: " + list(c.position) + ", look_at: " + list(c.look_at) +
         ", up: " + list(c.up) + ", fov: " + num(c.fov_y_deg) + ", width: " + std::to_string(c.width) +
         ", height: " + std::to_string(c.height) + "}\n";
  s += std::string("output: {joint_states: ") + (scene.output.joint_states ? "true" : "false") +
       ", contacts: " + (scene.output.contacts ? "true" : "false") + "}\n";
  s += "cases:\n";
  for (const CaseDef& c : scene.cases) {
    if (c.mode != CaseMode::Trajectory) continue;
    s += "  - name: " + quoted(c.name) + "\n    trajectory:\n      interpolation: " +
         interpolationName(c.interpolation) + "\n      waypoints:\n";
    for (const Waypoint& wp : c.waypoints) s += "        - {time: " + num(wp.time) + ", q: " + list(wp.q) + "}\n";
    s += "    steps: " + std::to_string(c.steps) + "\n";
    if (c.log_every > 0) s += "    log_every: " + std::to_string(c.log_every) + "\n";
    s += "    tolerance: " + num(c.tolerance) + "\n";
  }
  return s;
}

}  // namespace scenes
