#include "render/camera_json.h"

#include <nlohmann/json.hpp>

#include "render/image.h"

namespace render {

std::string cameraJson(const Camera& camera, const robot::Model& model, const std::vector<world::BodyDef>& props) {
  nlohmann::ordered_json j;
  j["width"] = camera.width();
  j["height"] = camera.height();
  j["fx"] = camera.fx();
  j["fy"] = camera.fy();
  j["cx"] = camera.cx();
  j["cy"] = camera.cy();
  const Eigen::Matrix4d M = camera.X_CW().matrix();
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({M(r, 0) + 0.0, M(r, 1) + 0.0, M(r, 2) + 0.0, M(r, 3) + 0.0});
  j["world_to_camera"] = rows;
  j["depth_unit_m"] = kDepthUnitM;
  nlohmann::ordered_json labels = nlohmann::ordered_json::object();
  std::size_t label = 0;
  for (const robot::Link& l : model.links()) labels[std::to_string(++label)] = l.name;
  for (const world::BodyDef& p : props) labels[std::to_string(++label)] = p.name;
  j["labels"] = labels;
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace render
