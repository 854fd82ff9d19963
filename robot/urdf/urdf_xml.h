// TinyXML helpers of the URDF scan (robot/urdf/urdf_scan.cpp): hiding '%' from urdfdom, reading numeric attributes,
// and the element checks every part of the scan makes. Private to robot/.
#pragma once

#include <tinyxml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "robot/urdf/urdf_scan.h"

namespace robot {

/// Replaces every '%' by a placeholder character the document does not contain, and back (see UrdfScan::hide).
struct UrdfPercent {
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

  UrdfPercent() = default;

  // a placeholder for the document (when it needs one): a private-use character it does not contain
  explicit UrdfPercent(TiXmlDocument& doc) {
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

/// The numbers of a whitespace-separated attribute value, or nothing if it is not such a list.
std::optional<std::vector<double>> attributeNumbers(const std::string& text);

/// Refuses "nan" and "inf" in any numeric attribute of the subtree at `root`, at its line, labelled `label`.
void checkFiniteNumbers(const TiXmlElement* root, const std::string& label, const UrdfErrors& err);

/// The name attribute of a link or joint (`what`), which must be present and not empty.
std::string requireElementName(const TiXmlElement* e, const char* what, const UrdfErrors& err);

/// Refuses a second `tag` child of `e`, which urdfdom would silently ignore.
void requireAtMostOne(const TiXmlElement* e, const char* tag, const std::string& label, const UrdfErrors& err);

/// The rgba of a <material> element's <color>, if it has one; refuses one that is not four numbers.
std::optional<Eigen::Vector4d> materialColor(const TiXmlElement* material, const std::string& label,
                                             const UrdfErrors& err);

/// Whether a <material> element defines a material (a colour or a texture file) rather than naming one.
bool definesMaterial(const TiXmlElement* material);

}  // namespace robot
