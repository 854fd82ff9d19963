// The lenient readings of URDF that peers accept: each a warning with its fallback, or an error under --strict.
#include "robot/urdf/urdf_fallbacks.h"

#include <vector>

#include "robot/model/model.h"
#include "robot/urdf/urdf_xml.h"

namespace robot {
namespace {

// the first element of the subtree at `root` (root included) that is a xacro macro: named "xacro:...", or, with
// `namespaced`, holding an attribute with a ${...} or $(...) substitution; iteratively, in file order
const TiXmlElement* firstXacroElement(const TiXmlElement* root, bool namespaced, std::string& what) {
  std::vector<const TiXmlElement*> stack{root};
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    if (e->ValueStr().rfind("xacro:", 0) == 0) {
      what = "an <" + e->ValueStr() + "> element";
      return e;
    }
    for (const TiXmlAttribute* a = e->FirstAttribute(); namespaced && a; a = a->Next())
      if (a->ValueStr().find("${") != std::string::npos || a->ValueStr().find("$(") != std::string::npos) {
        what = std::string("the substitution ") + quoted(a->ValueStr());
        return e;
      }
    std::vector<const TiXmlElement*> children;
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) children.push_back(c);
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return nullptr;
}

// the single number of attribute `name`, if it is one
std::optional<double> numberOf(const TiXmlElement* e, const char* name) {
  const char* text = e->Attribute(name);
  if (!text) return std::nullopt;
  const auto v = attributeNumbers(text);
  if (!v || v->size() != 1) return std::nullopt;
  return (*v)[0];
}

}  // namespace

void refuseXacro(const TiXmlElement* robot, const UrdfErrors& err) {
  // xacro's output keeps the namespace on <robot>: only macros or substitutions left in the file make it unexpanded
  std::string what;
  const TiXmlElement* macro = firstXacroElement(robot, robot->Attribute("xmlns:xacro") != nullptr, what);
  if (!macro) return;
  // the expanded file's name: robot.urdf.xacro gives robot.urdf; any other name gets "_expanded.urdf", so that the
  // command never writes over the file it reads
  const std::string& in = err.source;
  const auto endsWith = [](const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
  };
  const auto cut = [&](const std::string& s, const std::string& end) {
    return endsWith(s, end) ? s.substr(0, s.size() - end.size()) : s;
  };
  const std::string out = endsWith(in, ".xacro") ? cut(cut(in, ".xacro"), ".urdf") + ".urdf"
                                                 : cut(in, ".urdf") + "_expanded.urdf";
  err.fail(macro->Row(), "this is an unexpanded xacro file (" + what +
                                                    "): expand it first, with `xacro " + in + " > " + out +
                                                    "` in a ROS install");
}

bool keepFirstMaterial(TiXmlElement* visual, const std::string& label, const UrdfErrors& err) {
  TiXmlElement* first = visual->FirstChildElement("material");
  if (!first || !first->NextSiblingElement("material")) return false;
  for (TiXmlElement* m = first->NextSiblingElement("material"); m;) {
    TiXmlElement* const next = m->NextSiblingElement("material");
    err.warn(m->Row(), label + " has more than one <material>",
             "the first (line " + std::to_string(first->Row()) + ") is used, as urdfdom and PyBullet do");
    visual->RemoveChild(m);
    m = next;
  }
  return true;
}

bool dropOriginsInGeometry(TiXmlElement* geometry, const std::string& label, const UrdfErrors& err) {
  bool changed = false;
  for (TiXmlElement* o = geometry->FirstChildElement("origin"); o;) {
    TiXmlElement* const next = o->NextSiblingElement("origin");
    err.warn(o->Row(), label + ": an <origin> inside <geometry>",
             "ignored, as PyBullet ignores it (the shape sits at the <origin> beside its <geometry>)");
    geometry->RemoveChild(o);
    changed = true;
    o = next;
  }
  return changed;
}

bool hasNoExtent(const TiXmlElement* shape, std::string* why) {
  const std::string& type = shape->ValueStr();
  std::string what;
  if (type == "box") {
    const char* text = shape->Attribute("size");
    std::optional<std::vector<double>> v;
    if (text) v = attributeNumbers(text);
    if (v && v->size() == 3 && ((*v)[0] == 0 || (*v)[1] == 0 || (*v)[2] == 0) && (*v)[0] >= 0 && (*v)[1] >= 0 &&
        (*v)[2] >= 0)
      what = "a box of size " + quoted(text);
  } else if (type == "sphere" || type == "cylinder" || type == "capsule") {
    const auto radius = numberOf(shape, "radius");
    // a capsule of length 0 is a sphere, and has its extent
    const auto length = type == "cylinder" ? numberOf(shape, "length") : std::optional<double>(1.0);
    if (radius && length && *radius >= 0 && *length >= 0 && (*radius == 0 || *length == 0))
      what = "a " + type + " of radius " + formatNumber(*radius) +
             (type == "cylinder" ? " and length " + formatNumber(*length) : std::string());
  }
  if (why) *why = what;
  return !what.empty();
}

bool zeroSizeShape(const TiXmlElement* shape, const std::string& label, const UrdfErrors& err) {
  std::string why;
  hasNoExtent(shape, &why);
  if (why.empty()) return false;
  err.warn(shape->Row(), label + ": " + why + " has no extent",
           "left out of drawing and collision, as RViz and PyBullet draw and collide with nothing there");
  return true;
}

bool unlimitNegativeLimits(TiXmlElement* joint, const std::string& where, const UrdfErrors& err) {
  TiXmlElement* limit = joint->FirstChildElement("limit");
  if (!limit) return false;
  bool changed = false;
  for (const char* name : {"effort", "velocity"}) {
    const auto v = numberOf(limit, name);
    if (!v || !(*v < 0)) continue;
    err.warn(limit->Row(), where + ": " + name + " " + formatNumber(*v) + " is negative (SDF's \"no limit\")",
             "read as unlimited, as PyBullet reads it", true);
    limit->SetAttribute(name, "0");
    changed = true;
  }
  return changed;
}

bool dropFixedJointMimic(TiXmlElement* joint, const std::string& where, const UrdfErrors& err) {
  const char* type = joint->Attribute("type");
  TiXmlElement* mimic = joint->FirstChildElement("mimic");
  if (!type || std::string(type) != "fixed" || !mimic) return false;
  err.warn(mimic->Row(), where + ": a fixed joint carries a <mimic>", "ignored, as urdfdom and Pinocchio ignore it");
  joint->RemoveChild(mimic);
  return true;
}

bool dropMimicOfMissingJoint(TiXmlElement* joint, const std::string& where, const std::set<std::string>& joints,
                             const UrdfErrors& err) {
  TiXmlElement* mimic = joint->FirstChildElement("mimic");
  const char* leader = mimic ? mimic->Attribute("joint") : nullptr;
  if (!leader || !*leader || joints.count(leader)) return false;
  err.warn(mimic->Row(), where + ": mimics joint " + quoted(leader) + ", which the robot does not have",
           "read as an independent joint, as PyBullet reads it", true);
  joint->RemoveChild(mimic);
  return true;
}

}  // namespace robot
