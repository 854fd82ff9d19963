#include "render/camera_json.h"

#include <cstdio>

#include "render/image.h"

namespace render {
namespace {

std::string number(double v) {
  if (v == 0.0) return "0";  // also turns -0 into 0
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace

std::string cameraJson(const Camera& camera, const robot::Model& model, const std::vector<PropDef>& props) {
  std::string s = "{\n";
  s += "  \"width\": " + std::to_string(camera.width()) + ",\n";
  s += "  \"height\": " + std::to_string(camera.height()) + ",\n";
  s += "  \"fx\": " + number(camera.fx()) + ",\n";
  s += "  \"fy\": " + number(camera.fy()) + ",\n";
  s += "  \"cx\": " + number(camera.cx()) + ",\n";
  s += "  \"cy\": " + number(camera.cy()) + ",\n";
  const Eigen::Matrix4d M = camera.X_CW().matrix();
  s += "  \"world_to_camera\": [\n";
  for (int r = 0; r < 4; ++r) {
    s += "    [";
    for (int c = 0; c < 4; ++c) s += number(M(r, c)) + (c < 3 ? ", " : "");
    s += r < 3 ? "],\n" : "]\n";
  }
  s += "  ],\n";
  s += "  \"depth_unit_m\": " + number(kDepthUnitM) + ",\n";
  s += "  \"labels\": {";
  std::vector<std::string> names;
  for (const robot::Link& l : model.links()) names.push_back(l.name);
  for (const PropDef& p : props) names.push_back(p.name);
  for (size_t i = 0; i < names.size(); ++i)
    s += std::string(i ? ",\n" : "\n") + "    \"" + std::to_string(i + 1) + "\": " + quoted(names[i]);
  s += names.empty() ? "}\n" : "\n  }\n";
  return s + "}\n";
}

}  // namespace render
