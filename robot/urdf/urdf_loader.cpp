// The URDF loader: urdfdom parses, a scan of the same text (robot/urdf/urdf_scan.h) supplies what urdfdom hides (file
// order, line numbers, elements it dropped or ignored), and every silent acceptance is turned into an error naming
// the element.
#include "robot/urdf/urdf_loader.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

#include "robot/model/assumed_inertials.h"
#include "robot/urdf/urdf_scan.h"
#include "robot/urdf/xml_guard.h"

namespace robot {
namespace {

// ---- urdfdom, with its console output captured ------------------------------------------------------------

// Collects urdfdom's error messages while a sink is set. It is never destroyed: after restorePreviousOutputHandler()
// console_bridge keeps a pointer to it in its single "previous handler" slot, so a caller's own later
// restorePreviousOutputHandler() installs this (then silent) handler rather than a dangling pointer.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (sink && level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) sink->push_back(text);
  }
  std::vector<std::string>* sink = nullptr;  // set and cleared under runUrdfdom's mutex
};

struct UrdfdomResult {
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;  // error messages urdfdom logged, and any exception it threw
  bool failed() const { return !model || !errors.empty(); }
};

// urdf::parseURDF with console_bridge's output diverted into the result instead of stdout/stderr.
UrdfdomResult runUrdfdom(const std::string& xml) {
  static std::mutex mutex;  // console_bridge's handler is process-wide
  static CapturedLog* const capture = new CapturedLog;
  const std::lock_guard<std::mutex> lock(mutex);
  UrdfdomResult r;
  struct Divert {
    CapturedLog& log;
    const console_bridge::LogLevel level = console_bridge::getLogLevel();
    Divert(CapturedLog& l, std::vector<std::string>& sink) : log(l) {
      log.sink = &sink;
      console_bridge::useOutputHandler(&log);
      console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);  // errors even if the level is NONE
    }
    ~Divert() {
      console_bridge::setLogLevel(level);
      console_bridge::restorePreviousOutputHandler();
      log.sink = nullptr;
    }
  };
  const Divert divert(*capture, r.errors);
  try {
    r.model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    r.errors.push_back(e.what());
  }
  return r;
}

// urdfdom's messages joined, without the generic ones that only say that some element failed
std::string explain(const std::vector<std::string>& errors) {
  std::string all, specific;
  for (const std::string& e : errors) {
    all += (all.empty() ? "" : "; ") + e;
    if (e.rfind("Could not parse ", 0) == 0 || e.find("xml is not initialized correctly") != std::string::npos)
      continue;
    specific += (specific.empty() ? "" : "; ") + e;
  }
  if (!specific.empty()) return specific;
  return all.empty() ? "urdfdom gave no reason" : all;
}

// Parses a small robot holding one part of the file alone (see UrdfScan::urdfdomText); returns urdfdom's
// explanation if it fails.
std::optional<std::string> failsAlone(const UrdfScan& scan, UrdfPart part, size_t index, size_t shape = 0) {
  const UrdfdomResult r = runUrdfdom(scan.urdfdomText(part, index, shape));
  if (!r.failed()) return std::nullopt;
  return scan.restore(explain(r.errors));
}

// urdfdom refused the robot or complained: find the first element that fails on its own and name it.
[[noreturn]] void diagnose(const UrdfScan& scan, const UrdfdomResult& whole, const UrdfErrors& err) {
  for (size_t mi = 0; mi < scan.materials().size(); ++mi) {
    const ScannedMaterial& m = scan.materials()[mi];
    if (auto why = failsAlone(scan, UrdfPart::Material, mi)) {
      const std::string what = m.name ? "material " + robot::quoted(*m.name) : std::string("a material");
      err.fail(m.line, what + " failed to parse (" + *why + ")");
    }
  }
  for (size_t li = 0; li < scan.links().size(); ++li) {
    const ScannedLink& l = scan.links()[li];
    const std::string where = "link " + robot::quoted(l.name) + ": ";
    const auto part = [&](UrdfPart kind, size_t i, int line, const std::string& what) {
      if (auto why = failsAlone(scan, kind, li, i)) err.fail(line, where + what + " failed to parse (" + *why + ")");
    };
    if (l.inertial_line) part(UrdfPart::Inertial, 0, *l.inertial_line, "inertial");
    for (size_t i = 0; i < l.visuals.size(); ++i)
      part(UrdfPart::Visual, i, l.visuals[i].line, "visual " + std::to_string(i));
    for (size_t i = 0; i < l.collisions.size(); ++i)
      part(UrdfPart::Collision, i, l.collisions[i].line, "collision " + std::to_string(i));
    if (auto why = failsAlone(scan, UrdfPart::Link, li)) err.fail(l.line, where + "failed to parse (" + *why + ")");
  }
  for (size_t ji = 0; ji < scan.joints().size(); ++ji) {
    const ScannedJoint& j = scan.joints()[ji];
    if (auto why = failsAlone(scan, UrdfPart::Joint, ji))
      err.fail(j.line, "joint " + robot::quoted(j.name) + ": failed to parse (" + *why + ")");
  }
  err.fail(scan.robotLine(), "urdfdom refused the robot (" + scan.restore(explain(whole.errors)) + ")");
}

// ---- conversion to a ModelDef ------------------------------------------------------------------------------

// Source lines of a link's parts, in ModelDef order (after capsules are fused), for Model::create's errors.
struct LinkLines {
  int link = 0, inertial = 0;
  std::vector<int> visuals, collisions;
};

struct Lines {
  std::map<std::string, LinkLines> links;
  std::map<std::string, int> joints;
};

Pose poseOf(const urdf::Pose& X) {
  const urdf::Rotation& q = X.rotation;  // urdfdom's quaternion order is x, y, z, w; Eigen's is w, x, y, z
  return Pose::fromQuaternion(Eigen::Quaterniond(q.w, q.x, q.y, q.z),
                              Eigen::Vector3d(X.position.x, X.position.y, X.position.z));
}

Geometry geometryOf(const urdf::GeometrySharedPtr& g, int line, const std::string& label, const UrdfScan& scan,
                    const UrdfErrors& err) {
  if (!g) err.fail(line, label + ": geometry did not parse");
  switch (g->type) {
    case urdf::Geometry::SPHERE: return Geometry::sphere(static_cast<const urdf::Sphere&>(*g).radius);
    case urdf::Geometry::BOX: {
      const urdf::Vector3& d = static_cast<const urdf::Box&>(*g).dim;
      return Geometry::box({d.x, d.y, d.z});
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      return Geometry::cylinder(c.radius, c.length);
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      Geometry out;
      out.type = GeometryType::Mesh;
      out.mesh_filename = scan.restore(m.filename);
      out.mesh_scale = {m.scale.x, m.scale.y, m.scale.z};
      return out;
    }
  }
  err.fail(line, label + ": unknown geometry type");
}

bool sameLook(const Shape& a, const Shape& b) {
  return a.name == b.name && a.material == b.material && a.rgba.has_value() == b.rgba.has_value() &&
         (!a.rgba || *a.rgba == *b.rgba) && a.texture_filename == b.texture_filename;
}

// The URDF writer's encoding of a capsule: a cylinder, then spheres of its radius centred on the two ends of its
// axis, with the same name and colour. Positions agree to rounding of the written text.
bool isCapsule(const Shape& c, const Shape& a, const Shape& b) {
  if (c.geometry.type != GeometryType::Cylinder || a.geometry.type != GeometryType::Sphere ||
      b.geometry.type != GeometryType::Sphere)
    return false;
  const double r = c.geometry.radius, h = c.geometry.length / 2;
  if (a.geometry.radius != r || b.geometry.radius != r || !sameLook(c, a) || !sameLook(c, b)) return false;
  const Eigen::Vector3d top = c.X_LG * Eigen::Vector3d(0, 0, h), bottom = c.X_LG * Eigen::Vector3d(0, 0, -h);
  const double tol = 1e-9 * (1.0 + c.X_LG.p.norm() + h);
  const auto near = [tol](const Eigen::Vector3d& x, const Eigen::Vector3d& y) { return (x - y).norm() <= tol; };
  return (near(a.X_LG.p, top) && near(b.X_LG.p, bottom)) || (near(a.X_LG.p, bottom) && near(b.X_LG.p, top));
}

void fuseCapsules(std::vector<Shape>& shapes, std::vector<int>& lines) {
  std::vector<Shape> out;
  std::vector<int> out_lines;
  for (size_t i = 0; i < shapes.size();) {
    out.push_back(shapes[i]);
    out_lines.push_back(lines[i]);
    if (i + 2 < shapes.size() && isCapsule(shapes[i], shapes[i + 1], shapes[i + 2])) {
      out.back().geometry = Geometry::capsule(shapes[i].geometry.radius, shapes[i].geometry.length);
      i += 3;
    } else {
      ++i;
    }
  }
  shapes = std::move(out);
  lines = std::move(out_lines);
}

template <class Element>
std::vector<Shape> shapesOf(const std::vector<std::shared_ptr<Element>>& parsed,
                            const std::vector<ScannedShape>& scanned, const UrdfScan& scan, const UrdfErrors& err) {
  std::vector<Shape> shapes;
  for (size_t i = 0; i < scanned.size(); ++i) {
    const int line = scanned[i].line;
    if (i >= parsed.size() || !parsed[i]) err.fail(line, scanned[i].label + " failed to parse");
    const Element& e = *parsed[i];
    Shape s;
    s.name = scan.restore(e.name);
    s.X_LG = poseOf(e.origin);
    s.geometry = geometryOf(e.geometry, line, scanned[i].label, scan, err);
    if (scanned[i].capsule) s.geometry = Geometry::capsule(s.geometry.radius, s.geometry.length);
    if constexpr (std::is_same_v<Element, urdf::Visual>) {
      if (!e.material_name.empty() && !e.material)
        err.fail(line, scanned[i].label + ": material " + robot::quoted(scan.restore(e.material_name)) + " is not defined");
      s.material = scan.restore(e.material_name);
      s.rgba = scanned[i].rgba;
      if (e.material) s.texture_filename = scan.restore(e.material->texture_filename);
    }
    shapes.push_back(std::move(s));
  }
  if (parsed.size() > scanned.size())
    err.fail(scanned.empty() ? 0 : scanned.back().line, "urdfdom found more shapes than the file has");
  return shapes;
}

// An inertia tensor with a negative principal moment (rounding in an exporter, or a tiny part) has its negative
// moments raised to 1e-6 of the largest, and the smallest further as far as the triangle inequality needs, for
// simulation; a tensor with no positive moment at all is left for Model::create to refuse.
void clampInertia(Inertial& in, const std::string& where, int line, const UrdfErrors& err) {
  if (!in.I_I.allFinite() || (in.I_I - in.I_I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + in.I_I.cwiseAbs().maxCoeff()))
    return;  // Model::create names these
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(in.I_I);
  const Eigen::Vector3d moments = eig.eigenvalues();
  const double largest = moments.maxCoeff(), smallest = moments.minCoeff();
  if (smallest >= -1e-9 * (1.0 + in.I_I.cwiseAbs().maxCoeff()) || largest <= 0) return;
  Eigen::Vector3d clamped = moments.cwiseMax(1e-6 * largest);  // ascending
  clamped[0] = std::max(clamped[0], clamped[2] - clamped[1]);    // a rigid body's: the largest <= the others' sum
  err.warn(line, where + ": inertia tensor has a negative principal moment (" + formatNumber(smallest) + " kg m^2)",
           "raised to " + formatShort(clamped[0]) + " kg m^2 (at least 1e-6 of the largest, and as the triangle " +
               "inequality needs) for simulation",
           true);
  in.I_I = eig.eigenvectors() * clamped.asDiagonal() * eig.eigenvectors().transpose();
  in.I_I = 0.5 * (in.I_I + in.I_I.transpose()).eval();
}

// An inertia no rigid body can have (a principal moment above the sum of the other two), as exporters' estimates
// and placeholder frames have (PR2's sensor_mount_link, the Allegro hand's fingers): balanced for simulation as
// MuJoCo's balanceinertia does, its three principal moments set to their mean (the inertial frame kept), with a
// warning that strict loading makes an error.
void checkTriangleInequality(Inertial& in, const std::string& where, int line, const UrdfErrors& err) {
  const std::optional<Eigen::Vector3d> m = triangleInequalityViolation(in.I_I);
  if (!m) return;
  const Eigen::Vector3d& v = *m;
  const double mean = v.sum() / 3.0;
  err.warn(line,
           where + ": inertia tensor violates the triangle inequality (principal moments " + formatShort(v[0]) + ", " +
               formatShort(v[1]) + ", " + formatShort(v[2]) +
               " kg m^2: the largest exceeds the sum of the others), which no rigid body does",
           "its moments set to their mean, " + formatShort(mean) + " kg m^2, as MuJoCo's balanceinertia does", true);
  in.I_I = mean * Eigen::Matrix3d::Identity();
}

// "package:///PKG/PATH" (three slashes, as some exporters write) names no package: read as package://PKG/PATH,
// as PyBullet finds it, with a warning
void warnTripleSlash(const std::string& name, const std::string& what, int line, const UrdfErrors& err) {
  if (name.rfind("package:///", 0) != 0) return;
  const std::size_t start = name.find_first_not_of('/', 10);
  err.warn(line, what + " " + robot::quoted(name) + ": three slashes after package: name no package",
           "read as " + robot::quoted("package://" + (start == std::string::npos ? "" : name.substr(start))));
}

// Resolves the mesh and texture file names of a link's shapes; a name that resolves to no file is a warning (the robot still
// has its kinematics; drawing or simulating that shape reports it).
void resolveMeshes(std::vector<Shape>& shapes, bool visuals, const std::string& what, const std::vector<int>& lines,
                   const UrdfLoadOptions& options, const UrdfErrors& err) {
  for (size_t i = 0; i < shapes.size(); ++i) {
    const int line = i < lines.size() ? lines[i] : 0;
    const std::string part = what + " " + std::to_string(i);
    warnTripleSlash(shapes[i].texture_filename, part + ": texture", line, err);
    if (shapes[i].geometry.type == GeometryType::Mesh)
      warnTripleSlash(shapes[i].geometry.mesh_filename, part + ": mesh", line, err);
    if (!shapes[i].texture_filename.empty()) {
      const ResolvedResource t = resolveResource(shapes[i].texture_filename, options.folder, options.packages);
      shapes[i].texture_path = t.path;
      if (t.path.empty())
        err.warn(line,
                 what + " " + std::to_string(i) + ": texture " + robot::quoted(shapes[i].texture_filename) + ": " +
                     describeMissing(t),
                 "drawn without it");
    }
    Geometry& g = shapes[i].geometry;
    if (g.type != GeometryType::Mesh) continue;
    const ResolvedResource r = resolveResource(g.mesh_filename, options.folder, options.packages);
    g.mesh_path = r.path;
    if (!r.path.empty()) continue;
    g.mesh_missing = describeMissing(r);
    err.warn(line,
             what + " " + std::to_string(i) + ": mesh " + robot::quoted(g.mesh_filename) + ": " + g.mesh_missing,
             visuals ? "the robot is drawn without it, as RViz draws it"
                     : "left out of collision, as PyBullet leaves it out (the simulation names it)");
  }
}

LinkDef linkOf(const ScannedLink& sl, const urdf::ModelInterface& m, LinkLines& lines, const UrdfScan& scan,
               const UrdfLoadOptions& options, const UrdfErrors& err) {
  const std::string where = "link " + robot::quoted(sl.name);
  const urdf::LinkConstSharedPtr l = m.getLink(scan.hide(sl.name));
  if (!l) err.fail(sl.line, where + " failed to parse");
  LinkDef def;
  def.name = sl.name;
  lines.link = sl.line;
  if (sl.inertial_line) {
    lines.inertial = *sl.inertial_line;
    if (!l->inertial) err.fail(lines.inertial, where + ": inertial failed to parse");
    const urdf::Inertial& u = *l->inertial;
    Inertial in;
    in.mass = u.mass;
    in.X_LI = poseOf(u.origin);
    in.I_I << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
    clampInertia(in, where, lines.inertial, err);
    checkTriangleInequality(in, where, lines.inertial, err);
    def.inertial = in;
  } else if (l->inertial) {
    err.fail(lines.link, where + ": urdfdom found an inertial the file does not have");
  }
  def.visuals = shapesOf(l->visual_array, sl.visuals, scan, err);
  def.collisions = shapesOf(l->collision_array, sl.collisions, scan, err);
  for (const ScannedShape& s : sl.visuals) lines.visuals.push_back(s.line);
  for (const ScannedShape& s : sl.collisions) lines.collisions.push_back(s.line);
  fuseCapsules(def.visuals, lines.visuals);
  fuseCapsules(def.collisions, lines.collisions);
  resolveMeshes(def.visuals, true, where + " visual", lines.visuals, options, err);
  resolveMeshes(def.collisions, false, where + " collision", lines.collisions, options, err);
  return def;
}

// `planar` is set for a planar joint, returned as a fixed joint with its axis (the plane's normal) for
// expandPlanarJoints.
JointDef jointOf(const ScannedJoint& sj, const urdf::ModelInterface& m, const UrdfScan& scan, const UrdfErrors& err,
                 bool& planar) {
  planar = false;
  const int line = sj.line;
  const std::string where = "joint " + robot::quoted(sj.name);
  const urdf::JointConstSharedPtr j = m.getJoint(scan.hide(sj.name));
  if (!j) err.fail(line, where + " failed to parse");
  JointDef def;
  def.name = sj.name;
  switch (j->type) {
    case urdf::Joint::REVOLUTE: def.type = JointType::Revolute; break;
    case urdf::Joint::CONTINUOUS: def.type = JointType::Continuous; break;
    case urdf::Joint::PRISMATIC: def.type = JointType::Prismatic; break;
    case urdf::Joint::FIXED: def.type = JointType::Fixed; break;
    case urdf::Joint::PLANAR: def.type = JointType::Fixed, planar = true; break;
    case urdf::Joint::FLOATING: def.type = JointType::Floating; break;
    default: err.fail(line, where + ": type is not supported");
  }
  def.parent = sj.parent;
  def.child = sj.child;
  def.X_PJ = poseOf(j->parent_to_joint_origin_transform);
  def.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
  // urdfdom leaves a fixed joint's axis at zero; a fixed joint keeps the default axis
  if (def.type == JointType::Fixed && !planar && def.axis.isZero(0.0)) def.axis = Eigen::Vector3d::UnitX();
  if (j->limits) {
    def.lower = j->limits->lower;
    def.upper = j->limits->upper;
    def.effort = j->limits->effort;
    def.velocity = j->limits->velocity;
  }
  if (j->dynamics) def.damping = j->dynamics->damping;
  // a mimic joint follows its leader (Model::create resolves the name)
  if (j->mimic) def.mimic = Mimic{scan.restore(j->mimic->joint_name), j->mimic->multiplier, j->mimic->offset};
  return def;
}

// Each planar joint J (motion in the plane normal to its axis, 3 values: x, y, yaw) becomes three joints with
// massless frames between them: J_x and J_y, prismatic along the plane's axes e1 and e2 (e1 the joint frame's x
// axis made normal to the axis, else its y axis; e2 = axis x e1) within +-1e6 m, then J_yaw, continuous about
// the axis. The links J_x_frame and J_y_frame are added. The three joints are marked as the parts of J
// (JointDef::planar), which the URDF writer writes back as one planar joint.
void expandPlanarJoints(ModelDef& def, const std::vector<size_t>& planar, Lines& lines, const UrdfErrors& err) {
  for (auto it = planar.rbegin(); it != planar.rend(); ++it) {
    const JointDef p = def.joints[*it];
    const int line = lines.joints[p.name];
    const std::string where = "joint " + robot::quoted(p.name);
    if (!p.axis.allFinite() || p.axis.stableNorm() < 1e-12) err.fail(line, where + ": axis is zero");
    const Eigen::Vector3d n = p.axis / p.axis.stableNorm();  // no overflow near the largest double
    Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - n.x() * n;
    if (e1.norm() < 0.5) e1 = Eigen::Vector3d::UnitY() - n.y() * n;
    e1.normalize();
    const Eigen::Vector3d e2 = n.cross(e1);
    const std::string xf = p.name + "_x_frame", yf = p.name + "_y_frame";
    for (const std::string& name : {xf, yf})
      for (const LinkDef& l : def.links)
        if (l.name == name) err.fail(line, where + ": planar, but link " + robot::quoted(name) + " exists already");
    for (const std::string& name : {p.name + "_x", p.name + "_y", p.name + "_yaw"})
      for (const JointDef& j : def.joints)
        if (j.name == name) err.fail(line, where + ": planar, but joint " + robot::quoted(name) + " exists already");
    const auto part = [&](const std::string& suffix, JointType type, const std::string& parent,
                          const std::string& child, const Eigen::Vector3d& axis, PlanarPart which) {
      JointDef j = p;
      j.name = p.name + suffix;
      j.planar = PlanarOf{p.name, which};
      j.type = type;
      j.parent = parent;
      j.child = child;
      j.axis = axis;
      j.lower = type == JointType::Prismatic ? -kPlanarTravel : 0.0;  // the plane's extent: a planar joint has no limit
      j.upper = type == JointType::Prismatic ? kPlanarTravel : 0.0;
      if (suffix != "_x") j.X_PJ = Pose::identity();
      lines.joints[j.name] = line;
      return j;
    };
    def.joints[*it] = part("_x", JointType::Prismatic, p.parent, xf, e1, PlanarPart::X);
    def.joints.insert(def.joints.begin() + static_cast<std::ptrdiff_t>(*it) + 1,
                      {part("_y", JointType::Prismatic, xf, yf, e2, PlanarPart::Y),
                       part("_yaw", JointType::Continuous, yf, p.child, n, PlanarPart::Yaw)});
    for (const std::string& name : {xf, yf}) {
      LinkDef l;
      l.name = name;
      def.links.push_back(l);
      lines.links[name].link = line;
    }
  }
}

// The line of the element a Model::create message names ("link 'a' visual 1: ...", "joint 'j': ..."), or 0.
int lineOf(const std::string& message, const Lines& lines) {
  const auto named = [&](const std::string& kind, const auto& map) {
    auto best = map.end();
    size_t best_size = 0;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string prefix = kind + " " + robot::quoted(it->first);
      if (message.rfind(prefix, 0) == 0 && prefix.size() > best_size) {
        best = it;
        best_size = prefix.size();
      }
    }
    return std::make_pair(best, best_size);
  };
  if (const auto [j, size] = named("joint", lines.joints); j != lines.joints.end()) return j->second;
  const auto [l, size] = named("link", lines.links);
  if (l == lines.links.end()) return 0;
  const std::string rest = message.substr(size);
  const LinkLines& ll = l->second;
  for (const auto& [tag, shape_lines] : {std::make_pair(std::string(" visual "), &ll.visuals),
                                         std::make_pair(std::string(" collision "), &ll.collisions)}) {
    if (rest.rfind(tag, 0) != 0) continue;
    const size_t i = std::strtoul(rest.c_str() + tag.size(), nullptr, 10);
    return i < shape_lines->size() ? (*shape_lines)[i] : ll.link;
  }
  if (ll.inertial > 0 && (rest.find("inertia") != std::string::npos || rest.find("mass") != std::string::npos))
    return ll.inertial;
  return ll.link;
}

}  // namespace

std::string formatWarning(const std::string& source, const UrdfWarning& w) {
  return source + (w.line > 0 ? ":" + std::to_string(w.line) : std::string()) + ": warning: " + w.message;
}

Model loadUrdfString(const std::string& xml, const std::string& source, const UrdfLoadOptions& options,
                     std::vector<UrdfWarning>* warnings) {
  std::vector<UrdfWarning> found;
  const UrdfErrors err{source, options.strict, &found};
  if (xml.size() > options.max_bytes)
    err.fail(0, "text is " + std::to_string(xml.size()) + " bytes, larger than the limit of " +
                    std::to_string(options.max_bytes) + " bytes");
  checkXmlNesting(xml, source, options.max_depth);

  const UrdfScan scan(xml, err);
  const UrdfdomResult parsed = runUrdfdom(scan.urdfdomText(xml));
  if (parsed.failed()) diagnose(scan, parsed, err);
  const urdf::ModelInterface& m = *parsed.model;

  ModelDef def;
  Lines lines;
  def.name = scan.robotName();
  // every command prints the robot's name: a name as long as a file is cut, so that no message echoes megabytes
  constexpr std::size_t kLongestName = 256;
  if (def.name.size() > kLongestName) {
    std::size_t cut = kLongestName;
    while (cut > 0 && (static_cast<unsigned char>(def.name[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    err.warn(scan.robotLine(), "the robot's name is " + std::to_string(def.name.size()) + " bytes long",
             "cut to its first " + std::to_string(cut) + " bytes and '...'");
    def.name = def.name.substr(0, cut) + "...";
  }
  for (const ScannedLink& l : scan.links()) def.links.push_back(linkOf(l, m, lines.links[l.name], scan, options, err));
  std::vector<size_t> planar;  // indices of planar joints in def.joints
  for (const ScannedJoint& j : scan.joints()) {
    bool is_planar = false;
    def.joints.push_back(jointOf(j, m, scan, err, is_planar));
    if (is_planar) planar.push_back(def.joints.size() - 1);
    lines.joints[j.name] = j.line;
  }
  if (m.links_.size() != def.links.size() || m.joints_.size() != def.joints.size())
    err.fail(scan.robotLine(), "urdfdom found " + std::to_string(m.links_.size()) + " links and " +
                                   std::to_string(m.joints_.size()) + " joints, the file has " +
                                   std::to_string(def.links.size()) + " and " + std::to_string(def.joints.size()));
  expandPlanarJoints(def, planar, lines, err);
  std::optional<Model> model;
  try {
    model = Model::create(std::move(def));
  } catch (const ModelError& e) {
    err.fail(lineOf(e.what(), lines), e.what());
  }
  // a kinematics-only link is fine for kinematics and drawing; the simulation assumes its inertial and says so
  // (robot/model/assumed_inertials.h); strict loading refuses it here
  if (options.strict)
    for (int li : linksNeedingInertials(*model)) {
      const std::string& name = model->links()[static_cast<std::size_t>(li)].name;
      err.fail(lines.links[name].link, "link " + robot::quoted(name) +
                                           " moves but has no <inertial> (the simulation would assume one)");
    }
  if (warnings) warnings->insert(warnings->end(), found.begin(), found.end());
  return std::move(*model);
}

Model loadUrdfFile(const std::string& path, const UrdfLoadOptions& options, std::vector<UrdfWarning>* warnings) {
  UrdfLoadOptions o = options;
  if (o.folder.empty()) o.folder = std::filesystem::absolute(path).parent_path().string();
  return loadUrdfString(readRobotFile(path, o.max_bytes), path, o, warnings);
}

}  // namespace robot
