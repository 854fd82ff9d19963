#include "robot/urdf/srdf_reader.h"

#include <tinyxml.h>

#include <filesystem>

#include "io/text_format.h"
#include "robot/urdf/xml_guard.h"

namespace robot {
namespace {

constexpr std::size_t kMaxSrdfBytes = 16u << 20;  // the largest SRDF read, bytes
constexpr int kMaxSrdfDepth = 64;                 // XML nesting an SRDF may have

}  // namespace

std::vector<DisabledCollision> readSrdfDisabledCollisions(const std::string& path, const Model& model,
                                                          std::vector<std::string>* warnings) {
  const std::string text = readRobotFile(path, kMaxSrdfBytes);
  checkXmlNesting(text, path, kMaxSrdfDepth);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw ModelError(io::Location{path, doc.ErrorRow(), doc.ErrorCol(), ""},
                     std::string("XML error: ") + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (!root || std::string(root->Value()) != "robot")
    throw ModelError(io::Location{path, root ? root->Row() : 0, 0, "robot"}, "an SRDF's root element is <robot>");
  std::vector<DisabledCollision> out;
  for (const TiXmlElement* e = root->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    const char* why = e->Attribute("reason");
    if (!a || !b)
      throw ModelError(io::Location{path, e->Row(), e->Column(), "disable_collisions"},
                       "<disable_collisions> needs link1 and link2");
    if (model.findLink(a) < 0 || model.findLink(b) < 0) {
      if (warnings)
        warnings->push_back(path + ":" + std::to_string(e->Row()) + ": warning: <disable_collisions> names link '" +
                            (model.findLink(a) < 0 ? a : b) + "', which " + model.name() + " does not have; skipped");
      continue;
    }
    out.push_back(DisabledCollision{a, b, why ? why : ""});
  }
  return out;
}

std::string findSrdfBeside(const std::string& urdf_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path urdf = fs::absolute(fs::path(urdf_path), ec).lexically_normal();
  const std::string stem = urdf.stem().string();
  for (const fs::path& candidate : {urdf.parent_path() / (stem + ".srdf"),
                                    urdf.parent_path().parent_path() / "srdf" / (stem + ".srdf")})
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  return "";
}

std::string writeSrdf(const std::string& robot_name, const std::vector<DisabledCollision>& pairs) {
  std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"" + io::escapeXml(robot_name) + "\">\n";
  for (const DisabledCollision& p : pairs)
    s += "  <disable_collisions link1=\"" + io::escapeXml(p.link1) + "\" link2=\"" + io::escapeXml(p.link2) +
         "\" reason=\"" + io::escapeXml(p.reason) + "\"/>\n";
  return s + "</robot>\n";
}

}  // namespace robot
