// The TinyXML reading of a URDF text: the scan that checks it element by element before urdfdom runs, and the
// texts urdfdom is given, with every '%' hidden.
#include "robot/urdf/urdf_scan.h"

#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "robot/model/model.h"
#include "robot/urdf/urdf_fallbacks.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_xml.h"

namespace robot {
namespace {

// The elements behind a ScannedLink, copied into the robots urdfdom is given to parse one part alone.
struct LinkXml {
  const TiXmlElement* xml;
  const TiXmlElement* inertial;
  std::vector<const TiXmlElement*> visuals, collisions;
};

// What the scan found; the *_xml vectors run parallel to the scanned ones.
struct Scanned {
  std::string robot_name;
  int robot_line = 0;
  std::vector<ScannedMaterial> materials;
  std::vector<const TiXmlElement*> material_xml;
  std::vector<ScannedLink> links;
  std::vector<LinkXml> link_xml;
  std::vector<ScannedJoint> joints;
  std::vector<const TiXmlElement*> joint_xml;
};

// Checks the tree top-down, then the links and joints in file order, then that they form one tree.
class Scanner {
 public:
  explicit Scanner(const UrdfErrors& err) : err_(err) {}

  /// Whether the scan changed the document to take a warning's fallback (urdfdom is then given it reprinted).
  bool repaired() const { return repaired_; }

  Scanned scan(TiXmlDocument& doc) {
    TiXmlElement* robot = doc.RootElement();
    if (!robot) err_.fail(0, "no <robot> element");
    if (robot->ValueStr() != "robot")
      err_.fail(robot->Row(), "the root element is <" + robot->ValueStr() + ">, not <robot>");
    if (const TiXmlElement* second = robot->NextSiblingElement())
      err_.fail(second->Row(), "a second root element <" + second->ValueStr() + "> after <robot>");
    scan_.robot_line = robot->Row();
    refuseXacro(robot, err_);
    if (!robot->Attribute("name") || !*robot->Attribute("name")) {
      std::string stem = std::filesystem::path(err_.source).stem().string();
      if (stem.empty() || stem[0] == '<') stem = "robot";
      err_.warn(robot->Row(), robot->Attribute("name") ? "the robot has an empty name" : "the robot has no name attribute",
                "named " + robot::quoted(stem) + " after the file");
      robot->SetAttribute("name", stem);
      repaired_ = true;
    }
    scan_.robot_name = robot->Attribute("name");

    // urdfdom reads every top-level material before any link, wherever it stands in the file
    for (const TiXmlElement* m = robot->FirstChildElement("material"); m; m = m->NextSiblingElement("material")) {
      const char* name = m->Attribute("name");
      scan_.materials.push_back({m->Row(), name ? std::optional<std::string>(name) : std::nullopt});
      scan_.material_xml.push_back(m);
      if (!name) continue;  // urdfdom reports it
      const std::string label = "material " + robot::quoted(name);
      checkFiniteNumbers(m, label, err_);
      if (!top_colors_.emplace(name, materialColor(m, label, err_)).second)
        err_.fail(m->Row(), label + " is declared twice");
    }
    dropFloatingRoot(robot);
    for (TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (e->ValueStr() == "link") scanLink(e);
      if (e->ValueStr() == "joint") scanJoint(e);
    }
    std::set<std::string> joint_names;  // with the parts a planar joint becomes (J_x, J_y, J_yaw), which may be led
    for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
      if (!e->Attribute("name")) continue;
      const std::string name = e->Attribute("name");
      joint_names.insert(name);
      if (e->Attribute("type") && std::string(e->Attribute("type")) == "planar")
        joint_names.insert({name + "_x", name + "_y", name + "_yaw"});
    }
    for (TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
      if (e->Attribute("name") && dropMimicOfMissingJoint(e, "joint " + robot::quoted(e->Attribute("name")),
                                                          joint_names, err_))
        repaired_ = true;
    if (scan_.links.empty()) err_.fail(robot->Row(), "robot " + robot::quoted(robot->Attribute("name")) + " has no links");
    checkTree();
    return std::move(scan_);
  }

 private:
  // True for a link that the model gets with no inertial and no shapes: other elements are not read, and a
  // PyBullet <plane> and shapes of no extent are left out (scanShape). The URDF writer writes such a link with no children, so that a
  // floating joint from it is read back the same way.
  static bool emptyLink(const TiXmlElement* link) {
    for (const TiXmlElement* c = link->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (c->ValueStr() == "inertial") return false;
      if (c->ValueStr() != "visual" && c->ValueStr() != "collision") continue;
      const TiXmlElement* g = c->FirstChildElement("geometry");
      // its one shape, besides an <origin> or <material> written inside <geometry> (which scanShape moves out)
      const TiXmlElement* shape = nullptr;
      int shapes = 0;
      for (const TiXmlElement* x = g ? g->FirstChildElement() : nullptr; x; x = x->NextSiblingElement())
        if (x->ValueStr() != "origin" && x->ValueStr() != "material") shape = x, ++shapes;
      // PyBullet's <plane> and shapes of no extent are left out (scanShape)
      if (shapes != 1 || (shape->ValueStr() != "plane" && !hasNoExtent(shape))) return false;
    }
    return true;
  }

  // A `floating` joint from an empty root link (a "world" frame with no mass or shapes and no other joint) makes
  // its child a free-floating root: both are left out, with a warning, and the child is the robot's root.
  void dropFloatingRoot(TiXmlElement* robot) {
    for (TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const char* type = j->Attribute("type");
      const TiXmlElement* parent = j->FirstChildElement("parent");
      const TiXmlElement* child = j->FirstChildElement("child");
      if (!type || std::string(type) != "floating" || !parent || !child || !parent->Attribute("link") ||
          !child->Attribute("link"))
        continue;
      const std::string root = parent->Attribute("link");
      TiXmlElement* root_link = nullptr;
      int links_named = 0, joints_touching = 0;
      for (TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
        if (l->Attribute("name") && root == l->Attribute("name")) root_link = l, ++links_named;
      for (const TiXmlElement* o = robot->FirstChildElement("joint"); o; o = o->NextSiblingElement("joint"))
        for (const char* tag : {"parent", "child"}) {
          const TiXmlElement* x = o->FirstChildElement(tag);
          joints_touching += x && x->Attribute("link") && root == x->Attribute("link");
        }
      if (links_named != 1 || joints_touching != 1 || !emptyLink(root_link)) continue;
      err_.warn(j->Row(), "joint " + robot::quoted(j->Attribute("name") ? j->Attribute("name") : "") +
                              " is floating from the empty link " + robot::quoted(root),
                "both left out: link " + robot::quoted(child->Attribute("link")) +
                    " is the root, free to move where the simulation lets it float (fixed_base: false, "
                    "--floating-base)");
      robot->RemoveChild(root_link);
      robot->RemoveChild(j);
      repaired_ = true;
      return;
    }
  }

  void scanLink(TiXmlElement* e) {
    ScannedLink link{requireElementName(e, "link", err_), e->Row(), std::nullopt, {}, {}};
    LinkXml xml{e, nullptr, {}, {}};
    const std::string where = "link " + robot::quoted(link.name);
    const auto dup = link_index_.find(link.name);
    if (dup != link_index_.end())
      err_.fail(e->Row(), where + " is declared twice (first at line " +
                              std::to_string(scan_.links[dup->second].line) + ")");
    requireAtMostOne(e, "inertial", where, err_);
    xml.inertial = e->FirstChildElement("inertial");
    if (xml.inertial) {
      link.inertial_line = xml.inertial->Row();
      requireAtMostOne(xml.inertial, "origin", where + " inertial", err_);
      checkFiniteNumbers(xml.inertial, where + " inertial", err_);
      completeInertia(e->FirstChildElement("inertial"), where);
    }
    for (const char* tag : {"visual", "collision"}) {
      const bool visual = std::string(tag) == "visual";
      auto& shapes = visual ? link.visuals : link.collisions;
      auto& elements = visual ? xml.visuals : xml.collisions;
      for (TiXmlElement* s = e->FirstChildElement(tag); s;) {
        TiXmlElement* const next = s->NextSiblingElement(tag);
        if (auto shape = scanShape(s, where + " " + tag + " " + std::to_string(shapes.size()))) {
          shapes.push_back(*shape);
          elements.push_back(s);
        } else {
          e->RemoveChild(s);  // a shape left out, with a warning
          repaired_ = true;
        }
        s = next;
      }
    }
    link_index_.emplace(link.name, scan_.links.size());
    scan_.links.push_back(std::move(link));
    scan_.link_xml.push_back(std::move(xml));
  }

  // Missing terms of an inertia tensor are taken as 0 (urdfdom refuses the link).
  void completeInertia(TiXmlElement* inertial, const std::string& where) {
    TiXmlElement* inertia = inertial->FirstChildElement("inertia");
    if (!inertia) {
      err_.warn(inertial->Row(), where + " inertial has no <inertia>", "its inertia is taken as zero", true);
      TiXmlElement zero("inertia");
      inertial->InsertEndChild(zero);
      inertia = inertial->FirstChildElement("inertia");
      repaired_ = true;
    }
    for (const char* term : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
      if (inertia->Attribute(term)) continue;
      err_.warn(inertia->Row(), where + " inertia has no " + term + " attribute", "taken as 0",
                term[1] == term[2]);
      inertia->SetAttribute(term, "0");
      repaired_ = true;
    }
  }

  // The shape of a visual or collision, checked; nothing for a shape left out with a warning (PyBullet's <plane>).
  std::optional<ScannedShape> scanShape(TiXmlElement* e, const std::string& label) {
    ScannedShape s{e->Row(), label, std::nullopt};
    requireAtMostOne(e, "origin", label, err_);
    requireAtMostOne(e, "geometry", label, err_);
    if (e->ValueStr() == "visual" && keepFirstMaterial(e, label, err_)) repaired_ = true;
    TiXmlElement* g = e->FirstChildElement("geometry");
    if (!g) err_.fail(e->Row(), label + " has no <geometry>");
    if (dropOriginsInGeometry(g, label, err_)) repaired_ = true;
    // a <material> written inside <geometry> is the visual's material (urdfdom would see two shapes)
    for (TiXmlElement* c = g->FirstChildElement("material"); c;) {
      TiXmlElement* const next = c->NextSiblingElement("material");
      const bool used = e->ValueStr() == "visual" && !e->FirstChildElement("material");
      err_.warn(c->Row(), label + ": a <material> inside <geometry>",
                used ? "read as the visual's material" : "ignored");
      if (used) e->InsertEndChild(*c);
      g->RemoveChild(c);
      repaired_ = true;
      c = next;
    }
    int shapes = 0;
    for (const TiXmlElement* c = g->FirstChildElement(); c; c = c->NextSiblingElement()) ++shapes;
    if (shapes != 1)
      err_.fail(g->Row(), label + ": <geometry> must hold exactly one shape, it holds " + std::to_string(shapes));
    TiXmlElement* shape = g->FirstChildElement();
    if (shape->ValueStr() == "plane") {
      err_.warn(shape->Row(), label + ": PyBullet's <plane> is not URDF",
                "left out (a plane is no part of a link here; a scene's ground stands for it)");
      return std::nullopt;
    }
    if (zeroSizeShape(shape, label, err_)) return std::nullopt;
    if (shape->ValueStr() == "capsule") {
      err_.warn(shape->Row(), label + ": PyBullet's <capsule> is not URDF", "read as a capsule along z");
      shape->SetValue("cylinder");  // urdfdom reads its radius and length; the loader makes it a capsule
      s.capsule = true;
      repaired_ = true;
    }
    checkFiniteNumbers(e, label, err_);
    TiXmlElement* m = e->FirstChildElement("material");
    if (e->ValueStr() != "visual" || !m || !m->Attribute("name")) return s;
    // the visual's own colour first, then a top-level material of that name, then an earlier in-place one
    const std::string name = m->Attribute("name");
    const auto own = materialColor(m, label, err_);
    const auto top = top_colors_.find(name);
    const auto earlier = inline_colors_.find(name);
    if (own) {
      s.rgba = own;
    } else if (top != top_colors_.end()) {
      s.rgba = top->second;
    } else if (earlier != inline_colors_.end()) {
      s.rgba = earlier->second;
    } else if (!definesMaterial(m)) {
      err_.warn(m->Row(), label + ": material " + robot::quoted(name) + " is not defined", "drawn in the default colour");
      e->RemoveChild(m);
      repaired_ = true;
      return s;
    }
    if (definesMaterial(m) && top == top_colors_.end()) inline_colors_.emplace(name, own);
    return s;
  }

  void scanJoint(TiXmlElement* e) {
    ScannedJoint j{requireElementName(e, "joint", err_), e->Row(), {}, {}};
    const std::string where = "joint " + robot::quoted(j.name);
    const auto dup = joint_index_.find(j.name);
    if (dup != joint_index_.end())
      err_.fail(e->Row(), where + " is declared twice (first at line " +
                              std::to_string(scan_.joints[dup->second].line) + ")");
    const char* type = e->Attribute("type");
    if (!type) err_.fail(e->Row(), where + " has no type attribute");
    const std::string t = type;
    if (t != "revolute" && t != "continuous" && t != "prismatic" && t != "fixed" && t != "planar" &&
        t != "floating")
      err_.fail(e->Row(), where + ": unknown type " + robot::quoted(t));
    for (const char* tag : {"parent", "child", "origin", "axis", "limit", "dynamics"})
      requireAtMostOne(e, tag, where, err_);
    if (t == "revolute") unlimitReversed(e, where);
    if (unlimitNegativeLimits(e, where, err_) | dropFixedJointMimic(e, where, err_)) repaired_ = true;
    for (const char* tag : {"parent", "child"}) {
      const TiXmlElement* x = e->FirstChildElement(tag);
      const char* link = x ? x->Attribute("link") : nullptr;
      if (!link || !*link) err_.fail(x ? x->Row() : e->Row(), where + " has no <" + tag + " link=\"...\">");
      (std::string(tag) == "parent" ? j.parent : j.child) = link;
    }
    checkFiniteNumbers(e, where, err_);
    joint_index_.emplace(j.name, scan_.joints.size());
    scan_.joints.push_back(std::move(j));
    scan_.joint_xml.push_back(e);
  }

  // A revolute joint whose lower limit is above its upper one has no limit, as PyBullet reads it.
  void unlimitReversed(TiXmlElement* joint, const std::string& where) {
    const TiXmlElement* limit = joint->FirstChildElement("limit");
    if (!limit) return;
    const auto value = [&](const char* name) {
      const char* text = limit->Attribute(name);
      const auto v = text ? attributeNumbers(text) : std::optional<std::vector<double>>(std::vector<double>{0.0});
      return v && v->size() == 1 ? (*v)[0] : 0.0;
    };
    const double lower = value("lower"), upper = value("upper");
    if (!(lower > upper)) return;
    err_.warn(limit->Row(),
              where + ": lower limit " + formatNumber(lower) + " is above upper limit " + formatNumber(upper),
              "read as unlimited (a continuous joint), as PyBullet does");
    joint->SetAttribute("type", "continuous");
    repaired_ = true;
  }

  // every link named, one parent each, one root, no cycle
  void checkTree() {
    const size_t n = scan_.links.size();
    std::vector<int> parent_joint(n, -1);
    std::vector<std::vector<size_t>> children(n);
    for (size_t ji = 0; ji < scan_.joints.size(); ++ji) {
      const ScannedJoint& j = scan_.joints[ji];
      const int line = j.line;
      const std::string where = "joint " + robot::quoted(j.name);
      const auto p = link_index_.find(j.parent);
      const auto c = link_index_.find(j.child);
      if (p == link_index_.end()) err_.fail(line, where + ": parent link " + robot::quoted(j.parent) + " does not exist");
      if (c == link_index_.end()) err_.fail(line, where + ": child link " + robot::quoted(j.child) + " does not exist");
      if (p->second == c->second) err_.fail(line, where + ": link " + robot::quoted(j.child) + " is its own parent");
      if (parent_joint[c->second] >= 0)
        err_.fail(line, "link " + robot::quoted(j.child) + " has two parents: joints " +
                            robot::quoted(scan_.joints[parent_joint[c->second]].name) + " and " + robot::quoted(j.name));
      parent_joint[c->second] = static_cast<int>(ji);
      children[p->second].push_back(c->second);
    }
    int root = -1;
    for (size_t i = 0; i < n; ++i) {
      if (parent_joint[i] >= 0) continue;
      if (root >= 0)
        err_.fail(scan_.links[i].line, "links " + robot::quoted(scan_.links[root].name) + " and " +
                                           robot::quoted(scan_.links[i].name) +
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
        k = link_index_.at(scan_.joints[parent_joint[k]].parent);
      }
      std::string through;
      size_t m = k;
      do {
        const ScannedJoint& j = scan_.joints[parent_joint[m]];
        through = robot::quoted(j.name) + (through.empty() ? "" : ", ") + through;
        m = link_index_.at(j.parent);
      } while (m != k);
      err_.fail(scan_.links[k].line,
                "link " + robot::quoted(scan_.links[k].name) + " is part of a kinematic cycle through joints " + through);
    }
  }

  const UrdfErrors& err_;
  bool repaired_ = false;
  Scanned scan_;
  std::map<std::string, size_t> link_index_, joint_index_;
  std::map<std::string, std::optional<Eigen::Vector4d>> top_colors_, inline_colors_;
};

}  // namespace

namespace {

// `message` on one line: line breaks and tabs made spaces
std::string oneLine(std::string message) {
  for (char& c : message)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return message;
}

}  // namespace

void UrdfErrors::fail(int line, std::string message) const {
  throw ModelError(io::Location{source, line > 0 ? line : 0, 0, ""}, oneLine(std::move(message)));
}

void UrdfErrors::fail(int line, int column, std::string message) const {
  if (line <= 0 || column <= 0) fail(line, std::move(message));
  throw ModelError(io::Location{source, line, column, ""}, oneLine(std::move(message)));
}

void UrdfErrors::warn(int line, const std::string& finding, const std::string& fallback, bool changes_physics) const {
  if (strict) fail(line, finding);
  if (warnings) warnings->push_back({line, oneLine(finding + "; " + fallback), changes_physics});
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

struct UrdfScan::Impl {
  TiXmlDocument doc;
  UrdfPercent percent;
  Scanned scanned;
  bool repaired = false;
};

UrdfScan::UrdfScan(const std::string& xml, const UrdfErrors& err) : impl_(std::make_unique<Impl>()) {
  TiXmlDocument& doc = impl_->doc;
  doc.Parse(xml.c_str());  // as urdfdom parses it
  if (doc.Error()) {
    // TinyXML's row and column count from 1, and are 0 for an error at the end of the text: there, the place is
    // the end (its last line, the column after its last byte)
    int row = doc.ErrorRow(), column = doc.ErrorCol();
    if (row <= 0 || column <= 0) {
      row = 1 + static_cast<int>(std::count(xml.begin(), xml.end(), '\n'));
      column = static_cast<int>(xml.size() - (xml.rfind('\n') == std::string::npos ? 0 : xml.rfind('\n') + 1)) + 1;
    }
    err.fail(row, column, std::string("XML error: ") + doc.ErrorDesc());
  }
  Scanner scanner(err);
  impl_->scanned = scanner.scan(doc);
  impl_->repaired = scanner.repaired();
  impl_->percent = UrdfPercent(doc);
}

UrdfScan::~UrdfScan() = default;

const std::string& UrdfScan::robotName() const { return impl_->scanned.robot_name; }
int UrdfScan::robotLine() const { return impl_->scanned.robot_line; }
const std::vector<ScannedMaterial>& UrdfScan::materials() const { return impl_->scanned.materials; }
const std::vector<ScannedLink>& UrdfScan::links() const { return impl_->scanned.links; }
const std::vector<ScannedJoint>& UrdfScan::joints() const { return impl_->scanned.joints; }

std::string UrdfScan::hide(const std::string& s) const { return impl_->percent.hide(s); }
std::string UrdfScan::restore(const std::string& s) const { return impl_->percent.restore(s); }

std::string UrdfScan::urdfdomText(const std::string& xml) const {
  return impl_->percent.placeholder.empty() && !impl_->repaired ? xml : impl_->percent.text(impl_->doc);
}

std::string UrdfScan::urdfdomText(UrdfPart part, std::size_t index, std::size_t shape) const {
  const Scanned& s = impl_->scanned;
  TiXmlElement robot("robot");
  robot.SetAttribute("name", "diagnosis");
  if (part != UrdfPart::Material)
    for (const TiXmlElement* m : s.material_xml) robot.InsertEndChild(*m);
  const auto emptyLink = [&](const std::string& name) {
    TiXmlElement link("link");
    link.SetAttribute("name", name);
    robot.InsertEndChild(link);
  };
  const auto inLink = [&](const TiXmlElement* e) {
    if (!e) throw std::out_of_range("link " + robot::quoted(s.links.at(index).name) + " has no inertial");
    TiXmlElement link("link");
    link.SetAttribute("name", s.links.at(index).name);
    link.InsertEndChild(*e);
    robot.InsertEndChild(link);
  };
  switch (part) {
    case UrdfPart::Material:
      emptyLink("diagnosis_link");
      robot.InsertEndChild(*s.material_xml.at(index));
      break;
    case UrdfPart::Inertial: inLink(s.link_xml.at(index).inertial); break;
    case UrdfPart::Visual: inLink(s.link_xml.at(index).visuals.at(shape)); break;
    case UrdfPart::Collision: inLink(s.link_xml.at(index).collisions.at(shape)); break;
    case UrdfPart::Link: robot.InsertEndChild(*s.link_xml.at(index).xml); break;
    case UrdfPart::Joint:
      emptyLink(s.joints.at(index).parent);
      emptyLink(s.joints.at(index).child);
      robot.InsertEndChild(*s.joint_xml.at(index));
      break;
  }
  TiXmlDocument doc;
  doc.InsertEndChild(robot);
  return impl_->percent.text(doc);
}

}  // namespace robot
