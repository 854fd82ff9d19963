// Reading a scene file: the file checked before it is read, the YAML checked for size before it becomes a
// tree, then the top-level sections (robot, world, output here; bodies, cameras and cases in their own files).
#include "scenes/scene_loader.h"
#include "io/text_format.h"
#include "scenes/snapshots.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>

#include "io/bounded_read.h"
#include "robot/builtin/builtin_robots.h"
#include "robot/urdf/urdf_writer.h"
#include "scenes/scene_sections.h"

namespace scenes {
namespace {

namespace fs = std::filesystem;
using yaml_fields::Field;
using yaml_fields::Mapping;

SourceMark toMark(const YAML::Mark& m) {
  if (m.line < 0 || m.column < 0) return {};
  return SourceMark{m.line + 1, m.column + 1};
}

// counts the nodes of the text without building them, so an oversized scene is refused before yaml-cpp spends
// hundreds of bytes per node on it; also refuses a second document and tags other than YAML's own (yaml-cpp would
// ignore them, so `!weird {urdf: x}` would read as if the tag were not there)
class NodeCounter : public YAML::EventHandler {
 public:
  struct Refused {
    SourceMark at;
    std::string message;
  };
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw Refused{toMark(mark), "a scene file holds one YAML document; a second one starts here"};
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { add(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { add(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, const std::string&) override {
    add(mark, tag);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    add(mark, tag);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, YAML::EmitterStyle::value) override {
    add(mark, tag);
  }
  void OnMapEnd() override {}
  int documents() const { return documents_; }

 private:
  void add(const YAML::Mark& mark, const std::string& tag = "") {
    // "?" and "!": no tag written (plain and quoted values); "tag:yaml.org,2002:...": YAML's own (!!str, ...)
    if (!tag.empty() && tag != "?" && tag != "!" && tag.rfind("tag:yaml.org,2002:", 0) != 0)
      throw Refused{toMark(mark), "unknown YAML tag '" + tag + "': scene files hold plain YAML values, without tags"};
    if (++nodes_ > kMaxSceneNodes)
      throw Refused{toMark(mark), "the scene holds more than " + std::to_string(kMaxSceneNodes) + " YAML nodes"};
  }
  long nodes_ = 0;
  int documents_ = 0;
};

// the document of the text, after the node count; YAML errors become SceneErrors at yaml-cpp's mark
YAML::Node parseDocument(const std::string& yaml, const std::string& source) {
  try {
    std::istringstream in(yaml);
    YAML::Parser parser(in);
    NodeCounter counter;
    while (parser.HandleNextDocument(counter)) {
    }
    if (counter.documents() == 0) return YAML::Node();
    return YAML::Load(yaml);
  } catch (const NodeCounter::Refused& e) {
    throw SceneError(source, e.at, e.message);
  } catch (const YAML::DeepRecursion& e) {
    throw SceneError(source, toMark(e.mark),
                     "YAML nested too deeply (more than " + std::to_string(e.depth()) + " levels)");
  } catch (const YAML::Exception& e) {
    throw SceneError(source, toMark(e.mark), "malformed YAML: " + e.msg);
  }
}

// the default scene name: the source's stem, with characters a name may not hold replaced by '_'
std::string defaultName(const std::string& source) {
  std::string stem = fs::path(source).stem().string();
  for (char& ch : stem)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) ch = '_';
  const std::size_t first = stem.find_first_not_of("._");
  const std::size_t last = stem.find_last_not_of('_');
  stem = first == std::string::npos ? "" : stem.substr(first, last - first + 1);
  if (stem.size() > 128) stem.resize(128);
  return stem.empty() ? "scene" : stem;
}

void readRobot(const Mapping& top, const std::string& base_dir, SceneDef& scene) {
  const Mapping m(top.require("robot"), "robot",
                  {"urdf", "base", "fixed_base", "friction", "package_path", "strict", "drives"});
  const Field urdf = m.require("urdf");
  const std::string spec = yaml_fields::readText(urdf);
  scene.robot_mark = urdf.mark;
  if (robot::findBuiltinRobot(spec)) {
    scene.robot = spec;
  } else {
    if (spec.empty()) urdf.fail("expected a built-in robot (" + robot::builtinRobotNames() + ") or a URDF path");
    if (spec.size() > 4096 || spec.find('\0') != std::string::npos)
      urdf.fail("a URDF path must be at most 4096 characters long and hold no NUL character");
    fs::path path(spec);
    if (path.is_relative() && !base_dir.empty()) path = fs::path(base_dir) / path;
    path = path.lexically_normal();
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      urdf.fail("robot file " + yaml_fields::quoted(spec) + " cannot be opened (" + path.string() + ": " +
                ec.message() + ")");  // a symlink loop, a folder without permission
    if (!fs::exists(status)) {
      std::vector<std::string> builtins;
      for (const robot::BuiltinRobot& r : robot::builtinRobots()) builtins.push_back(r.name);
      const std::string hint = yaml_fields::didYouMean(spec, builtins);
      urdf.fail("robot file " + yaml_fields::quoted(spec) + " not found (looked for " + path.string() + ")" +
                (hint.empty() ? "; built-in robots: " + yaml_fields::joinNames(builtins) : hint));
    }
    if (fs::is_directory(status)) urdf.fail("robot file " + yaml_fields::quoted(spec) + " is a directory");
    if (!fs::is_regular_file(status)) urdf.fail("robot file " + yaml_fields::quoted(spec) + " is not a regular file");
    // one spelling of the file however the scene was named (relative, absolute, through links), so that
    // identical runs write identical summaries
    const fs::path canonical = fs::canonical(path, ec);
    scene.robot = ec ? path.string() : canonical.string();
  }
  if (const auto base = m.get("base")) {
    if (base->node.IsScalar() && base->node.Scalar() == "auto")
      scene.base_auto = true;
    else
      scene.X_WR = sections::readPlacement(Mapping(*base, "base", {"position", "rpy", "quaternion"}));
  }
  if (const auto fixed = m.get("fixed_base")) {
    scene.world.fixed_base = yaml_fields::readBool(*fixed);
    scene.fixed_base_mark = fixed->mark;
  }
  if (const auto friction = m.get("friction")) scene.world.link_friction = yaml_fields::readNonNegative(*friction);
  if (const auto packages = m.get("package_path")) {
    // one folder or a sequence of them, each relative to the scene's folder
    const std::vector<Field> items =
        packages->node.IsSequence() ? yaml_fields::readSequence(*packages) : std::vector<Field>{*packages};
    for (const Field& item : items) {
      const std::string dir = yaml_fields::readText(item);
      fs::path path(dir);
      if (dir.empty()) item.fail("expected a folder");
      if (path.is_relative() && !base_dir.empty()) path = fs::path(base_dir) / path;
      std::error_code ec;
      if (!fs::is_directory(path, ec)) item.fail("package path " + yaml_fields::quoted(dir) + " is not a folder");
      scene.package_paths.push_back(path.lexically_normal().string());
    }
  }
  if (const auto strict = m.get("strict")) scene.strict = yaml_fields::readBool(*strict);
  if (const auto drives = m.get("drives")) {
    // joint name -> {stiffness, damping, force_limit, gravity_compensation}
    for (const yaml_fields::NamedField& entry : yaml_fields::readNamedEntries(*drives)) {
      SceneDrive d;
      d.joint = entry.name;
      d.mark = entry.name_mark;
      const Mapping p(entry.value, "the drive of '" + d.joint + "'",
                      {"stiffness", "damping", "force_limit", "gravity_compensation"});
      if (const auto f = p.get("stiffness")) d.drive.stiffness = yaml_fields::readNonNegative(*f);
      if (const auto f = p.get("damping")) d.drive.damping = yaml_fields::readNonNegative(*f);
      if (const auto f = p.get("force_limit")) d.drive.force_limit = yaml_fields::readPositive(*f);
      if (const auto f = p.get("gravity_compensation")) d.drive.gravity_compensation = yaml_fields::readBool(*f);
      scene.drives.push_back(d);
    }
  }
}

void readWorld(const Mapping& top, SceneDef& scene) {
  const std::optional<Field> world = top.get("world");
  if (!world || world->isNull()) return;
  const Mapping m(*world, "world", {"gravity", "timestep", "solver_iterations", "ground", "feed_forward", "drive",
                                       "drive_bandwidth"});
  world::WorldSettings& w = scene.world;
  if (const auto f = m.get("gravity")) w.gravity = yaml_fields::readVector3(*f);
  if (const auto f = m.get("timestep")) {
    w.timestep = yaml_fields::readPositive(*f);
    if (!(w.timestep >= world::kMinTimestep && w.timestep <= world::kMaxTimestep))
      f->fail("expected a timestep in [" + robot::formatNumber(world::kMinTimestep) + ", " +
              robot::formatNumber(world::kMaxTimestep) + "] s, got " + io::formatShortest(w.timestep));
  }
  if (const auto f = m.get("feed_forward")) w.feed_forward = yaml_fields::readBool(*f);
  if (const auto f = m.get("drive")) {
    w.drive = yaml_fields::readChoice(*f, {"motors", "computed_torque"}) == 1 ? world::Drive::ComputedTorque
                                                                               : world::Drive::Motors;
    if (w.drive == world::Drive::ComputedTorque && !m.get("drive_bandwidth") && w.drive_bandwidth * w.timestep > 0.5)
      f->fail("the computed-torque drive's default bandwidth, " + robot::formatNumber(w.drive_bandwidth) +
              " rad/s, is above 0.5 / timestep = " + robot::formatNumber(0.5 / w.timestep) +
              " rad/s: give a drive_bandwidth of at most that, or a shorter timestep");
  }
  if (const auto f = m.get("drive_bandwidth")) {
    w.drive_bandwidth = yaml_fields::readPositive(*f);
    if (w.drive == world::Drive::ComputedTorque && w.drive_bandwidth * w.timestep > 0.5)
      f->fail("expected at most 0.5 / timestep = " + robot::formatNumber(0.5 / w.timestep) +
              " rad/s, got " + robot::formatNumber(w.drive_bandwidth));
  }
  if (const auto f = m.get("solver_iterations"))
    w.solver_iterations = static_cast<int>(yaml_fields::readInteger(*f, 1, 100000));
  if (const auto f = m.get("ground")) {
    if (f->isNull() || (f->node.IsScalar() && f->node.Scalar() == "none")) {
      w.ground.enabled = false;
    } else if (f->node.IsMap()) {
      const Mapping g(*f, "ground", {"height", "friction"});
      w.ground.enabled = true;
      if (const auto h = g.get("height")) w.ground.height = yaml_fields::readNumber(*h);
      if (const auto fr = g.get("friction")) w.ground.friction = yaml_fields::readNonNegative(*fr);
    } else {
      f->fail("expected a mapping {height, friction} or none, got " + yaml_fields::describe(f->node));
    }
  }
}

void readOutput(const Mapping& top, SceneDef& scene) {
  const std::optional<Field> output = top.get("output");
  if (!output || output->isNull()) return;
  const Mapping m(*output, "output",
                  {"links", "joint_states", "contacts", "analytic", "images", "print_poses", "plots", "gl"});
  OutputDef& o = scene.output;
  if (const auto f = m.get("links")) {
    std::set<std::string> seen;
    for (const Field& item : yaml_fields::readSequence(*f)) {
      const std::string name = yaml_fields::readText(item);
      if (!seen.insert(name).second) item.fail("link " + yaml_fields::quoted(name) + " is listed twice");
      o.links.push_back(name);
      o.link_marks.push_back(item.mark);
    }
  }
  if (const auto f = m.get("joint_states")) o.joint_states = yaml_fields::readBool(*f);
  if (const auto f = m.get("contacts")) o.contacts = yaml_fields::readBool(*f);
  if (const auto f = m.get("analytic")) o.analytic = yaml_fields::readBool(*f);
  if (const auto f = m.get("images")) o.images = yaml_fields::readBool(*f);
  if (const auto f = m.get("print_poses")) o.print_poses = yaml_fields::readBool(*f);
  if (const auto f = m.get("plots")) o.plots = yaml_fields::readBool(*f);
  if (const auto f = m.get("gl")) {
    o.gl = yaml_fields::readText(*f);
    if (o.gl != "auto" && o.gl != "osmesa" && o.gl != "egl") f->fail("expected auto, osmesa or egl, got '" + o.gl + "'");
  }
}

bool wantsSnapshots(const CaseDef& c) { return !c.snapshot_times.empty() || c.snapshot_every > 0 || c.snapshot_at_end; }

}  // namespace

SceneDef loadSceneFile(const std::string& path, std::string* text_out) {
  std::string text;
  try {
    text = io::readBoundedFile(path, kMaxSceneFileBytes, "scene file");
  } catch (const io::ReadError& e) {
    throw SceneError(path, {}, e.what());
  }
  const std::string dir = fs::path(path).parent_path().string();
  SceneDef scene = loadSceneString(text, path, dir.empty() ? "." : dir);
  if (text_out) *text_out = std::move(text);
  return scene;
}

SceneDef loadSceneString(const std::string& yaml, const std::string& source, const std::string& base_dir) {
  if (yaml.size() > kMaxSceneFileBytes)
    throw SceneError(source, {},
                     "is larger than the " + std::to_string(kMaxSceneFileBytes >> 20) + " MiB a scene may hold");
  const YAML::Node doc = parseDocument(yaml, source);
  yaml_fields::Reader reader(source);
  if (!doc.IsDefined() || doc.IsNull())
    reader.fail(SourceMark{1, 1}, "the scene is empty: expected a mapping with at least robot and cases");
  try {
    const Field root{&reader, doc, yaml_fields::markOf(doc, SourceMark{1, 1}), ""};
    const Mapping top(root, "the scene", {"name", "robot", "world", "bodies", "cases", "cameras", "output"});
    SceneDef scene;
    scene.source = source;
    scene.name = defaultName(source);
    if (const auto f = top.get("name")) scene.name = yaml_fields::readName(*f);
    readRobot(top, base_dir, scene);
    readWorld(top, scene);
    sections::readBodies(top, scene);
    sections::readCases(top, scene);
    sections::readCameras(top, scene);
    readOutput(top, scene);
    bool snapshots = false;
    for (const CaseDef& c : scene.cases) snapshots = snapshots || wantsSnapshots(c);
    if (snapshots && scene.cameras.empty()) scene.cameras.push_back(world::CameraDef{});
    checkVideos(scene);
    return scene;
  } catch (const YAML::Exception& e) {
    throw SceneError(source, toMark(e.mark), "malformed YAML: " + e.msg);
  }
}

}  // namespace scenes
