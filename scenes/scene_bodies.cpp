// Reading the placement of the robot's base and of free bodies, the free bodies and the cameras.
#include <algorithm>
#include <cmath>
#include <set>

#include "io/text_format.h"
#include "scenes/scene_sections.h"

namespace scenes::sections {

using yaml_fields::Field;
using yaml_fields::Mapping;

robot::Pose readPlacement(const Mapping& m) {
  const Eigen::Vector3d p =
      m.has("position") ? yaml_fields::readVector3(m.require("position")) : Eigen::Vector3d::Zero();
  const std::optional<Field> rpy = m.get("rpy");
  const std::optional<Field> quaternion = m.get("quaternion");
  if (rpy && quaternion) quaternion->fail("give rpy or quaternion, not both");
  if (quaternion) {
    const Eigen::VectorXd wxyz = yaml_fields::readFixedNumbers(*quaternion, 4);
    const double norm = wxyz.norm();
    if (std::abs(norm - 1.0) > 1e-3)
      quaternion->fail("expected a unit quaternion [w, x, y, z], got one of length " +
                       io::formatShortest(norm));
    return robot::Pose::fromQuaternion(Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized(), p);
  }
  if (rpy) return robot::Pose::fromRpy(yaml_fields::readVector3(*rpy), p);
  return robot::Pose::translation(p);
}

namespace {

const std::vector<std::string> kBodyKeys = {
    "name", "shape",      "size",     "radius",           "length",   "mass",        "position",
    "rpy",  "quaternion", "velocity", "angular_velocity", "friction", "restitution", "color",
    "static", "rolling_friction", "spinning_friction"};
const std::vector<std::string> kShapes = {"box", "sphere", "cylinder", "capsule"};

// the shape and its size keys; keys that belong to other shapes are refused
robot::Geometry readGeometry(const Mapping& m) {
  const Field shape_field = m.require("shape");
  const int shape = yaml_fields::readChoice(shape_field, kShapes);
  const std::string& name = kShapes[static_cast<std::size_t>(shape)];
  const std::vector<std::string> wanted = shape == 0   ? std::vector<std::string>{"size"}
                                          : shape == 1 ? std::vector<std::string>{"radius"}
                                                       : std::vector<std::string>{"radius", "length"};
  for (const char* key : {"size", "radius", "length"}) {
    const std::optional<Field> f = m.get(key);
    if (f && std::find(wanted.begin(), wanted.end(), key) == wanted.end())
      f->fail("a " + name + " has no " + key + " (it takes " + yaml_fields::joinNames(wanted) + ")");
  }
  switch (shape) {
    case 0: {
      const Field size = m.require("size");
      const Eigen::Vector3d edges = yaml_fields::readVector3(size);
      if (!(edges.minCoeff() > 0.0)) size.fail("every edge must be positive");
      return robot::Geometry::box(edges);
    }
    case 1:
      return robot::Geometry::sphere(yaml_fields::readPositive(m.require("radius")));
    case 2:
      return robot::Geometry::cylinder(yaml_fields::readPositive(m.require("radius")),
                                       yaml_fields::readPositive(m.require("length")));
    default:
      return robot::Geometry::capsule(yaml_fields::readPositive(m.require("radius")),
                                      yaml_fields::readPositive(m.require("length")));
  }
}

Eigen::Vector4d readColor(const Field& f) {
  const Eigen::VectorXd c = yaml_fields::readNumbers(f);
  if (c.size() != 3 && c.size() != 4) f.fail("expected 3 or 4 numbers (r, g, b[, a]), got " + std::to_string(c.size()));
  if (c.minCoeff() < 0.0 || c.maxCoeff() > 1.0) f.fail("every channel must be in [0, 1]");
  return c.size() == 4 ? Eigen::Vector4d(c) : Eigen::Vector4d(c[0], c[1], c[2], 1.0);
}

}  // namespace

void readBodies(const Mapping& top, SceneDef& scene) {
  const std::optional<Field> bodies = top.get("bodies");
  if (!bodies || bodies->isNull()) return;
  std::set<std::string> names;
  const std::vector<Field> items = yaml_fields::readSequence(*bodies);
  if (items.size() > static_cast<std::size_t>(world::kMaxBodies))
    bodies->fail("expected at most " + std::to_string(world::kMaxBodies) + " bodies, got " +
                 std::to_string(items.size()) + " (a step's cost grows with the square of the bodies in contact)");
  for (const Field& item : items) {
    const Mapping m(item, "a body", kBodyKeys);
    world::BodyDef body;
    const Field name = m.require("name");
    body.name = yaml_fields::readName(name);
    if (!names.insert(body.name).second) name.failPlain("duplicate body name '" + body.name + "'");
    body.geometry = readGeometry(m);
    if (const auto f = m.get("mass")) body.mass = yaml_fields::readPositive(*f);
    body.X_WB = readPlacement(m);
    if (const auto f = m.get("velocity")) body.v_WB = yaml_fields::readVector3(*f);
    if (const auto f = m.get("angular_velocity")) body.w_WB = yaml_fields::readVector3(*f);
    if (const auto f = m.get("friction")) body.friction = yaml_fields::readNonNegative(*f);
    if (const auto f = m.get("rolling_friction")) body.rolling_friction = yaml_fields::readNonNegative(*f);
    if (const auto f = m.get("spinning_friction")) body.spinning_friction = yaml_fields::readNonNegative(*f);
    if (const auto f = m.get("restitution")) body.restitution = yaml_fields::readInRange(*f, 0.0, 1.0);
    if (const auto f = m.get("color")) body.rgba = readColor(*f);
    if (const auto f = m.get("static")) {
      body.is_static = yaml_fields::readBool(*f);
      for (const char* moving : {"mass", "velocity", "angular_velocity"})
        if (body.is_static && m.has(moving))
          m.get(moving)->fail("a static body never moves and has no mass; leave it out");
    }
    scene.bodies.push_back(body);
  }
  int overlaps = 0;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      overlaps += robot::boundsOverlap(scene.bodies[i].geometry, scene.bodies[i].X_WB.p, scene.bodies[j].geometry,
                                       scene.bodies[j].X_WB.p)
                      ? 1
                      : 0;
  if (overlaps > world::kMaxBodyOverlaps)
    bodies->fail(std::to_string(overlaps) + " pairs of bodies overlap where they start, at most " +
                 std::to_string(world::kMaxBodyOverlaps) + " may (each costs the first step a contact manifold)");
}

void readCameras(const Mapping& top, SceneDef& scene) {
  const std::optional<Field> cameras = top.get("cameras");
  if (!cameras || cameras->isNull()) return;
  static const std::vector<std::string> keys = {"name", "position", "look_at", "up", "fov", "width", "height"};
  const std::vector<Field> items = yaml_fields::readSequence(*cameras);
  if (items.size() > static_cast<std::size_t>(kMaxSceneCameras))
    cameras->fail("expected at most " + std::to_string(kMaxSceneCameras) + " cameras, got " +
                  std::to_string(items.size()));
  long pixels = 0;
  for (const Field& item : items) {
    const Mapping m(item, "a camera", keys);
    world::CameraDef camera;
    const std::size_t index = scene.cameras.size();
    camera.name = index == 0 ? "camera" : "camera" + std::to_string(index + 1);
    if (const auto f = m.get("name")) {
      camera.name = yaml_fields::readName(*f);
    }
    for (const world::CameraDef& other : scene.cameras)  // a few cameras: the quadratic search is cheap
      if (other.name == camera.name)
        m.get("name").value_or(item).failPlain("duplicate camera name '" + camera.name + "'");
    if (const auto f = m.get("position")) camera.position = yaml_fields::readVector3(*f);
    if (const auto f = m.get("look_at")) camera.look_at = yaml_fields::readVector3(*f);
    if (const auto f = m.get("up")) camera.up = yaml_fields::readVector3(*f);
    if (const auto f = m.get("fov")) {
      camera.fov_y_deg = yaml_fields::readNumber(*f);
      if (!(camera.fov_y_deg > 0.0 && camera.fov_y_deg < 180.0))
        f->fail("must be in (0, 180) degrees, got " + io::formatShortest(camera.fov_y_deg));
    }
    // the renderer's limit, so that a size it would refuse at run time is refused here, at its line and column
    if (const auto f = m.get("width"))
      camera.width = static_cast<int>(yaml_fields::readCount(*f, 1, world::kMaxImageSide, "pixels"));
    if (const auto f = m.get("height"))
      camera.height = static_cast<int>(yaml_fields::readCount(*f, 1, world::kMaxImageSide, "pixels"));
    pixels += static_cast<long>(camera.width) * camera.height;
    if (pixels > kMaxSnapshotPixels)
      m.self().failPlain("the cameras so far render " + std::to_string(pixels) + " pixels a snapshot step; at most " +
                    std::to_string(kMaxSnapshotPixels) + " (a 4096 x 4096 image) over all cameras");
    const Eigen::Vector3d view = camera.look_at - camera.position;
    if (!view.allFinite() || view.cwiseAbs().maxCoeff() > 1e12)
      m.get("position").value_or(m.self()).fail("the camera and its target must be within 1e12 m of each other");
    if (view.norm() < 1e-9) m.get("look_at").value_or(m.self()).fail("must differ from the camera's position");
    if (camera.up.norm() < 1e-9 || view.normalized().cross(camera.up.normalized()).norm() < 1e-6)
      m.get("up").value_or(m.self()).fail("must not be zero or parallel to the view direction");
    scene.cameras.push_back(camera);
  }
}

}  // namespace scenes::sections
