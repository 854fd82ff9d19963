// TinyXML helpers of the URDF scan: numeric attributes and the element checks (robot/urdf/urdf_xml.h).
#include "robot/urdf/urdf_xml.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

namespace robot {

// The numbers of a whitespace-separated attribute value, or nothing if it is not such a list.
std::optional<std::vector<double>> attributeNumbers(const std::string& text) {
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
void checkFiniteNumbers(const TiXmlElement* root, const std::string& label, const UrdfErrors& err) {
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
      const auto v = attributeNumbers(a->ValueStr());
      if (!v) continue;  // not numbers at all: urdfdom explains that
      for (double x : *v)
        if (!std::isfinite(x))
          err.fail(e->Row(), label + ": " + e->ValueStr() + " " + a->Name() + " " + robot::quoted(a->ValueStr()) +
                                 " has a non-finite number");
    }
  }
}

// The name attribute of a link or joint, which must be present and not empty.
std::string requireElementName(const TiXmlElement* e, const char* what, const UrdfErrors& err) {
  const char* name = e->Attribute("name");
  if (!name) err.fail(e->Row(), std::string("a ") + what + " has no name attribute");
  if (!*name) err.fail(e->Row(), std::string("a ") + what + " has an empty name");
  return name;
}

// Refuses a second `tag` child, which urdfdom would silently ignore.
void requireAtMostOne(const TiXmlElement* e, const char* tag, const std::string& label, const UrdfErrors& err) {
  const TiXmlElement* first = e->FirstChildElement(tag);
  if (first && first->NextSiblingElement(tag))
    err.fail(first->NextSiblingElement(tag)->Row(), label + " has more than one <" + tag + ">");
}

// The rgba of a <material> element's <color>, if it has one.
std::optional<Eigen::Vector4d> materialColor(const TiXmlElement* material, const std::string& label,
                                       const UrdfErrors& err) {
  const TiXmlElement* color = material->FirstChildElement("color");
  if (!color || !color->Attribute("rgba")) return std::nullopt;
  const auto v = attributeNumbers(color->Attribute("rgba"));
  if (!v || v->size() != 4)
    err.fail(color->Row(), label + ": color rgba " + robot::quoted(color->Attribute("rgba")) + " is not four numbers");
  return Eigen::Vector4d((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
}

// Whether a <material> element defines a material (a colour or a texture file) rather than naming one.
bool definesMaterial(const TiXmlElement* material) {
  const TiXmlElement* texture = material->FirstChildElement("texture");
  return material->FirstChildElement("color") || (texture && texture->Attribute("filename"));
}

}  // namespace robot
