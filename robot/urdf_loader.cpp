// The URDF loader: urdfdom parses, a TinyXML scan of the same text supplies what urdfdom hides (file order, line
// numbers, elements it dropped or ignored), and every silent acceptance is turned into an error naming the element.
#include "robot/urdf_loader.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "robot/xml_guard.h"

namespace robot {
namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Throws "SOURCE:LINE: message" (line > 0) or "SOURCE: message", always on one line.
struct Errors {
  std::string source;
  [[noreturn]] void fail(int line, std::string message) const {
    for (char& c : message)
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    throw ModelError(source + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message);
  }
};

// urdfdom 3.0 hands some messages that quote the file (e.g. "Unable to parse component [...]") to console_bridge
// as printf formats, so a '%' in an attribute value is read as a conversion: "%s" crashes, "%n" writes memory.
// urdfdom is therefore only ever given text in which every '%' is replaced by a placeholder character the
// document does not contain; strings read back from urdfdom get their '%' back.
struct Percent {
  std::string placeholder;  // empty: the document has no '%', nothing is replaced

  static std::string replaced(std::string s, const std::string& from, const std::string& to) {
    if (from.empty()) return s;
    for (size_t i = s.find(from); i != std::string::npos; i = s.find(from, i + to.size()))
      s.replace(i, from.size(), to);
    return s;
  }
  std::string hide(const std::string& s) const { return placeholder.empty() ? s : replaced(s, "%", placeholder); }
  std::string restore(const std::string& s) const { return placeholder.empty() ? s : replaced(s, placeholder, "%"); }

  // calls f on every attribute value and text of the tree at `root`, iteratively
  template <class F>
  static void forEachString(TiXmlNode* root, F f) {
    std::vector<TiXmlNode*> stack{root};
    while (!stack.empty()) {
      TiXmlNode* n = stack.back();
      stack.pop_back();
      for (TiXmlNode* c = n->FirstChild(); c; c = c->NextSibling()) stack.push_back(c);
      if (TiXmlElement* e = n->ToElement())
        for (TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) f(*a);
      if (TiXmlText* t = n->ToText()) f(*t);
    }
  }

  // a placeholder for the document (when it needs one): a private-use character it does not contain
  explicit Percent(TiXmlDocument& doc) {
    bool any = false;
    forEachString(&doc, [&](auto& node) { any = any || node.ValueStr().find('%') != std::string::npos; });
    if (!any) return;
    std::string all;
    forEachString(&doc, [&](auto& node) { all += node.ValueStr() + '\n'; });
    for (unsigned cp = 0xE000; placeholder.empty() || all.find(placeholder) != std::string::npos; ++cp)
      placeholder = {static_cast<char>(0xE0 | (cp >> 12)), static_cast<char>(0x80 | ((cp >> 6) & 0x3F)),
                     static_cast<char>(0x80 | (cp & 0x3F))};
  }

  // the text urdfdom is given for a tree: printed, '%' hidden
  std::string text(const TiXmlDocument& doc) const {
    TiXmlDocument copy(doc);
    if (!placeholder.empty()) forEachString(&copy, [&](auto& node) { node.SetValue(hide(node.ValueStr())); });
    TiXmlPrinter printer;
    copy.Accept(&printer);
    return printer.Str();
  }
};

// ---- the TinyXML scan ---------------------------------------------------------------------------------------

struct ScannedShape {
  const TiXmlElement* xml;
  std::string label;                    // "link 'a' visual 0"
  std::optional<Eigen::Vector4d> rgba;  // resolved colour, double precision (urdfdom keeps floats)
};

struct ScannedLink {
  std::string name;
  const TiXmlElement* xml;
  const TiXmlElement* inertial = nullptr;
  std::vector<ScannedShape> visuals, collisions;
};

struct ScannedJoint {
  std::string name;
  const TiXmlElement* xml;
  std::string parent, child;
};

struct Scan {
  int robot_line = 0;
  std::vector<const TiXmlElement*> materials;  // top-level <material> elements
  std::vector<ScannedLink> links;              // in file order
  std::vector<ScannedJoint> joints;            // in file order
  std::map<std::string, size_t> link_index, joint_index;
};

// The numbers of a whitespace-separated attribute value, or nothing if it is not such a list.
std::optional<std::vector<double>> numbers(const std::string& text) {
  std::vector<double> v;
  const char* p = text.data();
  const char* const end = p + text.size();
  for (;;) {
    while (p != end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p == end) return v;
    if (*p == '+') ++p;
    double x = 0;
    const auto res = std::from_chars(p, end, x);
    if (res.ec != std::errc() || (res.ptr != end && !std::isspace(static_cast<unsigned char>(*res.ptr))))
      return std::nullopt;
    v.push_back(x);
    p = res.ptr;
  }
}

// Refuses "nan" and "inf" in any numeric attribute of the subtree at `root` (urdfdom 3.0 happens to reject them
// with a vague message; a later version may not reject them at all).
void checkFinite(const TiXmlElement* root, const std::string& label, const Errors& err) {
  static const std::set<std::string> numeric = {"origin",      "axis",   "limit", "dynamics", "safety_controller",
                                                "calibration", "mimic",  "mass",  "inertia",  "box",
                                                "cylinder",    "sphere", "mesh",  "color"};
  static const std::set<std::string> text_attributes = {"name", "link", "joint", "filename", "type"};
  std::vector<const TiXmlElement*> stack{root};
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
    if (!numeric.count(e->ValueStr())) continue;
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      if (text_attributes.count(a->Name())) continue;
      const auto v = numbers(a->ValueStr());
      if (!v) continue;  // not numbers at all: urdfdom explains that
      for (double x : *v)
        if (!std::isfinite(x))
          err.fail(e->Row(), label + ": " + e->ValueStr() + " " + a->Name() + " " + quoted(a->ValueStr()) +
                                 " has a non-finite number");
    }
  }
}

// The name attribute of a link or joint, which must be present and not empty.
std::string requireName(const TiXmlElement* e, const char* what, const Errors& err) {
  const char* name = e->Attribute("name");
  if (!name) err.fail(e->Row(), std::string("a ") + what + " has no name attribute");
  if (!*name) err.fail(e->Row(), std::string("a ") + what + " has an empty name");
  return name;
}

// Refuses a second `tag` child, which urdfdom would silently ignore.
void atMostOne(const TiXmlElement* e, const char* tag, const std::string& label, const Errors& err) {
  const TiXmlElement* first = e->FirstChildElement(tag);
  if (first && first->NextSiblingElement(tag))
    err.fail(first->NextSiblingElement(tag)->Row(), label + " has more than one <" + tag + ">");
}

// The rgba of a <material> element's <color>, if it has one.
std::optional<Eigen::Vector4d> colorOf(const TiXmlElement* material, const std::string& label, const Errors& err) {
  const TiXmlElement* color = material->FirstChildElement("color");
  if (!color || !color->Attribute("rgba")) return std::nullopt;
  const auto v = numbers(color->Attribute("rgba"));
  if (!v || v->size() != 4)
    err.fail(color->Row(), label + ": color rgba " + quoted(color->Attribute("rgba")) + " is not four numbers");
  return Eigen::Vector4d((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
}

bool definesMaterial(const TiXmlElement* material) {
  const TiXmlElement* texture = material->FirstChildElement("texture");
  return material->FirstChildElement("color") || (texture && texture->Attribute("filename"));
}

class Scanner {
 public:
  explicit Scanner(const Errors& err) : err_(err) {}

  Scan scan(const TiXmlDocument& doc) {
    const TiXmlElement* robot = doc.RootElement();
    if (!robot) err_.fail(0, "no <robot> element");
    if (robot->ValueStr() != "robot")
      err_.fail(robot->Row(), "the root element is <" + robot->ValueStr() + ">, not <robot>");
    if (const TiXmlElement* second = robot->NextSiblingElement())
      err_.fail(second->Row(), "a second root element <" + second->ValueStr() + "> after <robot>");
    scan_.robot_line = robot->Row();
    if (!robot->Attribute("name")) err_.fail(robot->Row(), "the robot has no name attribute");
    if (!*robot->Attribute("name")) err_.fail(robot->Row(), "the robot has an empty name");

    // urdfdom reads every top-level material before any link, wherever it stands in the file
    for (const TiXmlElement* m = robot->FirstChildElement("material"); m; m = m->NextSiblingElement("material")) {
      scan_.materials.push_back(m);
      const char* name = m->Attribute("name");
      if (!name) continue;  // urdfdom reports it
      const std::string label = "material " + quoted(name);
      checkFinite(m, label, err_);
      if (!top_colors_.emplace(name, colorOf(m, label, err_)).second) err_.fail(m->Row(), label + " is declared twice");
    }
    for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (e->ValueStr() == "link") scanLink(e);
      if (e->ValueStr() == "joint") scanJoint(e);
    }
    if (scan_.links.empty()) err_.fail(robot->Row(), "robot " + quoted(robot->Attribute("name")) + " has no links");
    checkTree();
    return std::move(scan_);
  }

 private:
  void scanLink(const TiXmlElement* e) {
    ScannedLink link{requireName(e, "link", err_), e, nullptr, {}, {}};
    const std::string where = "link " + quoted(link.name);
    const auto dup = scan_.link_index.find(link.name);
    if (dup != scan_.link_index.end())
      err_.fail(e->Row(), where + " is declared twice (first at line " +
                              std::to_string(scan_.links[dup->second].xml->Row()) + ")");
    atMostOne(e, "inertial", where, err_);
    link.inertial = e->FirstChildElement("inertial");
    if (link.inertial) {
      atMostOne(link.inertial, "origin", where + " inertial", err_);
      checkFinite(link.inertial, where + " inertial", err_);
    }
    for (const char* tag : {"visual", "collision"}) {
      auto& shapes = std::string(tag) == "visual" ? link.visuals : link.collisions;
      for (const TiXmlElement* s = e->FirstChildElement(tag); s; s = s->NextSiblingElement(tag))
        shapes.push_back(scanShape(s, where + " " + tag + " " + std::to_string(shapes.size())));
    }
    scan_.link_index.emplace(link.name, scan_.links.size());
    scan_.links.push_back(std::move(link));
  }

  ScannedShape scanShape(const TiXmlElement* e, const std::string& label) {
    ScannedShape s{e, label, std::nullopt};
    atMostOne(e, "origin", label, err_);
    atMostOne(e, "geometry", label, err_);
    const TiXmlElement* g = e->FirstChildElement("geometry");
    if (!g) err_.fail(e->Row(), label + " has no <geometry>");
    int shapes = 0;
    for (const TiXmlElement* c = g->FirstChildElement(); c; c = c->NextSiblingElement()) ++shapes;
    if (shapes != 1)
      err_.fail(g->Row(), label + ": <geometry> must hold exactly one shape, it holds " + std::to_string(shapes));
    checkFinite(e, label, err_);
    const TiXmlElement* m = e->FirstChildElement("material");
    if (e->ValueStr() != "visual" || !m || !m->Attribute("name")) return s;
    atMostOne(e, "material", label, err_);
    // the visual's own colour first, then a top-level material of that name, then an earlier in-place one
    const std::string name = m->Attribute("name");
    const auto own = colorOf(m, label, err_);
    const auto top = top_colors_.find(name);
    const auto earlier = inline_colors_.find(name);
    if (own) {
      s.rgba = own;
    } else if (top != top_colors_.end()) {
      s.rgba = top->second;
    } else if (earlier != inline_colors_.end()) {
      s.rgba = earlier->second;
    } else if (!definesMaterial(m)) {
      err_.fail(m->Row(), label + ": material " + quoted(name) + " is not defined");
    }
    if (definesMaterial(m) && top == top_colors_.end()) inline_colors_.emplace(name, own);
    return s;
  }

  void scanJoint(const TiXmlElement* e) {
    ScannedJoint j{requireName(e, "joint", err_), e, {}, {}};
    const std::string where = "joint " + quoted(j.name);
    const auto dup = scan_.joint_index.find(j.name);
    if (dup != scan_.joint_index.end())
      err_.fail(e->Row(), where + " is declared twice (first at line " +
                              std::to_string(scan_.joints[dup->second].xml->Row()) + ")");
    const char* type = e->Attribute("type");
    if (!type) err_.fail(e->Row(), where + " has no type attribute");
    const std::string t = type;
    if (t == "floating" || t == "planar") err_.fail(e->Row(), where + ": type " + quoted(t) + " is not supported");
    if (t != "revolute" && t != "continuous" && t != "prismatic" && t != "fixed")
      err_.fail(e->Row(), where + ": unknown type " + quoted(t));
    for (const char* tag : {"parent", "child", "origin", "axis", "limit", "dynamics"}) atMostOne(e, tag, where, err_);
    for (const char* tag : {"parent", "child"}) {
      const TiXmlElement* x = e->FirstChildElement(tag);
      const char* link = x ? x->Attribute("link") : nullptr;
      if (!link || !*link) err_.fail(x ? x->Row() : e->Row(), where + " has no <" + tag + " link=\"...\">");
      (std::string(tag) == "parent" ? j.parent : j.child) = link;
    }
    checkFinite(e, where, err_);
    scan_.joint_index.emplace(j.name, scan_.joints.size());
    scan_.joints.push_back(std::move(j));
  }

  // every link named, one parent each, one root, no cycle
  void checkTree() {
    const size_t n = scan_.links.size();
    std::vector<int> parent_joint(n, -1);
    std::vector<std::vector<size_t>> children(n);
    for (size_t ji = 0; ji < scan_.joints.size(); ++ji) {
      const ScannedJoint& j = scan_.joints[ji];
      const int line = j.xml->Row();
      const std::string where = "joint " + quoted(j.name);
      const auto p = scan_.link_index.find(j.parent);
      const auto c = scan_.link_index.find(j.child);
      if (p == scan_.link_index.end()) err_.fail(line, where + ": parent link " + quoted(j.parent) + " does not exist");
      if (c == scan_.link_index.end()) err_.fail(line, where + ": child link " + quoted(j.child) + " does not exist");
      if (p->second == c->second) err_.fail(line, where + ": link " + quoted(j.child) + " is its own parent");
      if (parent_joint[c->second] >= 0)
        err_.fail(line, "link " + quoted(j.child) + " has two parents: joints " +
                            quoted(scan_.joints[parent_joint[c->second]].name) + " and " + quoted(j.name));
      parent_joint[c->second] = static_cast<int>(ji);
      children[p->second].push_back(c->second);
    }
    int root = -1;
    for (size_t i = 0; i < n; ++i) {
      if (parent_joint[i] >= 0) continue;
      if (root >= 0)
        err_.fail(scan_.links[i].xml->Row(), "links " + quoted(scan_.links[root].name) + " and " +
                                                 quoted(scan_.links[i].name) +
                                                 " both have no parent; a robot has one root link");
      root = static_cast<int>(i);
    }
    std::vector<bool> seen(n, false);
    std::vector<size_t> stack;
    if (root >= 0) stack.push_back(static_cast<size_t>(root));
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      seen[i] = true;
      for (size_t c : children[i]) stack.push_back(c);
    }
    for (size_t i = 0; i < n; ++i) {
      if (seen[i]) continue;
      // walk up from an unreachable link until a link repeats: that link is on a cycle
      std::vector<bool> visited(n, false);
      size_t k = i;
      while (!visited[k]) {
        visited[k] = true;
        k = scan_.link_index.at(scan_.joints[parent_joint[k]].parent);
      }
      std::string through;
      size_t m = k;
      do {
        const ScannedJoint& j = scan_.joints[parent_joint[m]];
        through = quoted(j.name) + (through.empty() ? "" : ", ") + through;
        m = scan_.link_index.at(j.parent);
      } while (m != k);
      err_.fail(scan_.links[k].xml->Row(),
                "link " + quoted(scan_.links[k].name) + " is part of a kinematic cycle through joints " + through);
    }
  }

  const Errors& err_;
  Scan scan_;
  std::map<std::string, std::optional<Eigen::Vector4d>> top_colors_, inline_colors_;
};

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

// Parses a small robot holding copies of `elements` (after `links` empty links) alone; returns urdfdom's
// explanation if it fails.
std::optional<std::string> failsAlone(const std::vector<const TiXmlElement*>& materials,
                                      const std::vector<std::string>& links,
                                      const std::vector<const TiXmlElement*>& elements, const Percent& percent) {
  TiXmlDocument doc;
  TiXmlElement robot("robot");
  robot.SetAttribute("name", "diagnosis");
  for (const TiXmlElement* m : materials) robot.InsertEndChild(*m);
  for (const std::string& name : links) {
    TiXmlElement link("link");
    link.SetAttribute("name", name);
    robot.InsertEndChild(link);
  }
  for (const TiXmlElement* e : elements) robot.InsertEndChild(*e);
  doc.InsertEndChild(robot);
  const UrdfdomResult r = runUrdfdom(percent.text(doc));
  if (!r.failed()) return std::nullopt;
  return percent.restore(explain(r.errors));
}

// urdfdom refused the robot or complained: find the first element that fails on its own and name it.
[[noreturn]] void diagnose(const Scan& scan, const UrdfdomResult& whole, const Percent& percent, const Errors& err) {
  for (const TiXmlElement* m : scan.materials) {
    if (auto why = failsAlone({}, {"diagnosis_link"}, {m}, percent)) {
      const char* name = m->Attribute("name");
      err.fail(m->Row(),
               (name ? "material " + quoted(name) : std::string("a material")) + " failed to parse (" + *why + ")");
    }
  }
  for (const ScannedLink& l : scan.links) {
    const std::string where = "link " + quoted(l.name) + ": ";
    auto part = [&](const TiXmlElement* e, const std::string& what) {
      TiXmlElement link("link");
      link.SetAttribute("name", l.name);
      link.InsertEndChild(*e);
      if (auto why = failsAlone(scan.materials, {}, {&link}, percent))
        err.fail(e->Row(), where + what + " failed to parse (" + *why + ")");
    };
    if (l.inertial) part(l.inertial, "inertial");
    for (size_t i = 0; i < l.visuals.size(); ++i) part(l.visuals[i].xml, "visual " + std::to_string(i));
    for (size_t i = 0; i < l.collisions.size(); ++i) part(l.collisions[i].xml, "collision " + std::to_string(i));
    if (auto why = failsAlone(scan.materials, {}, {l.xml}, percent))
      err.fail(l.xml->Row(), where + "failed to parse (" + *why + ")");
  }
  for (const ScannedJoint& j : scan.joints)
    if (auto why = failsAlone(scan.materials, {j.parent, j.child}, {j.xml}, percent))
      err.fail(j.xml->Row(), "joint " + quoted(j.name) + ": failed to parse (" + *why + ")");
  err.fail(scan.robot_line, "urdfdom refused the robot (" + percent.restore(explain(whole.errors)) + ")");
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

Geometry geometryOf(const urdf::GeometrySharedPtr& g, int line, const std::string& label, const Percent& percent,
                    const Errors& err) {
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
      out.mesh_filename = percent.restore(m.filename);
      out.mesh_scale = {m.scale.x, m.scale.y, m.scale.z};
      return out;
    }
  }
  err.fail(line, label + ": unknown geometry type");
}

bool sameLook(const Shape& a, const Shape& b) {
  return a.name == b.name && a.material == b.material && a.rgba.has_value() == b.rgba.has_value() &&
         (!a.rgba || *a.rgba == *b.rgba);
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
                            const std::vector<ScannedShape>& scanned, const Percent& percent, const Errors& err) {
  std::vector<Shape> shapes;
  for (size_t i = 0; i < scanned.size(); ++i) {
    const int line = scanned[i].xml->Row();
    if (i >= parsed.size() || !parsed[i]) err.fail(line, scanned[i].label + " failed to parse");
    const Element& e = *parsed[i];
    Shape s;
    s.name = percent.restore(e.name);
    s.X_LG = poseOf(e.origin);
    s.geometry = geometryOf(e.geometry, line, scanned[i].label, percent, err);
    if constexpr (std::is_same_v<Element, urdf::Visual>) {
      if (!e.material_name.empty() && !e.material)
        err.fail(line, scanned[i].label + ": material " + quoted(percent.restore(e.material_name)) + " is not defined");
      s.material = percent.restore(e.material_name);
      s.rgba = scanned[i].rgba;
    }
    shapes.push_back(std::move(s));
  }
  if (parsed.size() > scanned.size())
    err.fail(scanned.empty() ? 0 : scanned.back().xml->Row(), "urdfdom found more shapes than the file has");
  return shapes;
}

LinkDef linkOf(const ScannedLink& sl, const urdf::ModelInterface& m, LinkLines& lines, const Percent& percent,
               const Errors& err) {
  const std::string where = "link " + quoted(sl.name);
  const urdf::LinkConstSharedPtr l = m.getLink(percent.hide(sl.name));
  if (!l) err.fail(sl.xml->Row(), where + " failed to parse");
  LinkDef def;
  def.name = sl.name;
  lines.link = sl.xml->Row();
  if (sl.inertial) {
    lines.inertial = sl.inertial->Row();
    if (!l->inertial) err.fail(lines.inertial, where + ": inertial failed to parse");
    const urdf::Inertial& u = *l->inertial;
    Inertial in;
    in.mass = u.mass;
    in.X_LI = poseOf(u.origin);
    in.I_I << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
    def.inertial = in;
  } else if (l->inertial) {
    err.fail(lines.link, where + ": urdfdom found an inertial the file does not have");
  }
  def.visuals = shapesOf(l->visual_array, sl.visuals, percent, err);
  def.collisions = shapesOf(l->collision_array, sl.collisions, percent, err);
  for (const ScannedShape& s : sl.visuals) lines.visuals.push_back(s.xml->Row());
  for (const ScannedShape& s : sl.collisions) lines.collisions.push_back(s.xml->Row());
  fuseCapsules(def.visuals, lines.visuals);
  fuseCapsules(def.collisions, lines.collisions);
  return def;
}

JointDef jointOf(const ScannedJoint& sj, const urdf::ModelInterface& m, const Percent& percent, const Errors& err) {
  const int line = sj.xml->Row();
  const std::string where = "joint " + quoted(sj.name);
  const urdf::JointConstSharedPtr j = m.getJoint(percent.hide(sj.name));
  if (!j) err.fail(line, where + " failed to parse");
  JointDef def;
  def.name = sj.name;
  switch (j->type) {
    case urdf::Joint::REVOLUTE: def.type = JointType::Revolute; break;
    case urdf::Joint::CONTINUOUS: def.type = JointType::Continuous; break;
    case urdf::Joint::PRISMATIC: def.type = JointType::Prismatic; break;
    case urdf::Joint::FIXED: def.type = JointType::Fixed; break;
    default: err.fail(line, where + ": type is not supported");
  }
  def.parent = sj.parent;
  def.child = sj.child;
  def.X_PJ = poseOf(j->parent_to_joint_origin_transform);
  def.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
  // urdfdom leaves a fixed joint's axis at zero; a fixed joint keeps the default axis
  if (def.type == JointType::Fixed && def.axis.isZero(0.0)) def.axis = Eigen::Vector3d::UnitX();
  if (j->limits) {
    def.lower = j->limits->lower;
    def.upper = j->limits->upper;
    def.effort = j->limits->effort;
    def.velocity = j->limits->velocity;
  }
  if (j->dynamics) def.damping = j->dynamics->damping;
  return def;
}

// The line of the element a Model::create message names ("link 'a' visual 1: ...", "joint 'j': ..."), or 0.
int lineOf(const std::string& message, const Lines& lines) {
  const auto named = [&](const std::string& kind, const auto& map) {
    auto best = map.end();
    size_t best_size = 0;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string prefix = kind + " " + quoted(it->first);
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

Model loadUrdfString(const std::string& xml, const std::string& source, const UrdfLoadOptions& options) {
  const Errors err{source};
  if (xml.size() > options.max_bytes)
    err.fail(0, "text is " + std::to_string(xml.size()) + " bytes, larger than the limit of " +
                    std::to_string(options.max_bytes) + " bytes");
  checkXmlNesting(xml, source, options.max_depth);

  TiXmlDocument doc;
  doc.Parse(xml.c_str());  // as urdfdom parses it
  if (doc.Error()) err.fail(doc.ErrorRow(), std::string("XML error: ") + doc.ErrorDesc());
  const Scan scan = Scanner(err).scan(doc);
  const Percent percent(doc);

  const UrdfdomResult parsed = runUrdfdom(percent.placeholder.empty() ? xml : percent.text(doc));
  if (parsed.failed()) diagnose(scan, parsed, percent, err);
  const urdf::ModelInterface& m = *parsed.model;

  ModelDef def;
  Lines lines;
  def.name = doc.RootElement()->Attribute("name");
  for (const ScannedLink& l : scan.links) def.links.push_back(linkOf(l, m, lines.links[l.name], percent, err));
  for (const ScannedJoint& j : scan.joints) {
    def.joints.push_back(jointOf(j, m, percent, err));
    lines.joints[j.name] = j.xml->Row();
  }
  if (m.links_.size() != def.links.size() || m.joints_.size() != def.joints.size())
    err.fail(scan.robot_line, "urdfdom found " + std::to_string(m.links_.size()) + " links and " +
                                  std::to_string(m.joints_.size()) + " joints, the file has " +
                                  std::to_string(def.links.size()) + " and " + std::to_string(def.joints.size()));
  try {
    return Model::create(std::move(def));
  } catch (const ModelError& e) {
    err.fail(lineOf(e.what(), lines), e.what());
  }
}

Model loadUrdfFile(const std::string& path, const UrdfLoadOptions& options) {
  return loadUrdfString(readRobotFile(path, options.max_bytes), path, options);
}

}  // namespace robot
