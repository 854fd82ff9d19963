#include "scenes/summary_fields.h"

namespace scenes {

void putDrawnWorld(nlohmann::ordered_json& j, const std::vector<world::CameraDef>& cameras,
                   const std::vector<world::BodyDef>& bodies, const world::GroundDef& ground) {
  using Json = nlohmann::ordered_json;
  const auto vec = [](const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); };
  Json cs = Json::array();
  for (const world::CameraDef& c : cameras)
    cs.push_back({{"name", c.name}, {"position", vec(c.position)}, {"look_at", vec(c.look_at)},
                  {"up", vec(c.up)}, {"fov_deg", c.fov_y_deg}, {"width", c.width}, {"height", c.height}});
  j["cameras"] = std::move(cs);
  Json bs = Json::array();
  for (const world::BodyDef& b : bodies) {
    static const char* const kShape[] = {"box", "cylinder", "sphere", "capsule", "mesh"};
    Json one = {{"name", b.name}, {"shape", kShape[static_cast<int>(b.geometry.type)]}};
    if (b.geometry.type == robot::GeometryType::Box) one["size"] = vec(b.geometry.box_size);
    else one["radius"] = b.geometry.radius;
    if (b.geometry.type == robot::GeometryType::Cylinder || b.geometry.type == robot::GeometryType::Capsule)
      one["length"] = b.geometry.length;
    one["color"] = Json::array({b.rgba[0], b.rgba[1], b.rgba[2], b.rgba[3]});
    if (b.is_static) one["static"] = true;
    bs.push_back(std::move(one));
  }
  j["bodies"] = std::move(bs);
  j["ground"] = ground.enabled ? Json(ground.height) : Json(nullptr);
}

}  // namespace scenes
