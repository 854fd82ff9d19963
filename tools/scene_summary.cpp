#include "tools/scene_summary.h"

#include <filesystem>

#include "io/bounded_read.h"
#include "scenes/batch_plan.h"
#include "scenes/pose_log_reader.h"
#include "tools/cli_values.h"

namespace tools {
namespace {

Eigen::Vector3d vector3(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw UsageError(what + ": expected three numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

}  // namespace

nlohmann::json readSceneSummary(const std::string& folder) {
  const std::string summary_path = folder + "/summary.json";
  std::string text;
  std::error_code ec;
  if (!std::filesystem::exists(summary_path, ec))
    throw UsageError(folder + ": no summary.json (not the output folder of a finished scene)");
  try {
    // a FIFO or a device planted there is refused, never read (a read of /dev/zero would not end)
    text = io::readBoundedFile(summary_path, scenes::kMaxSummaryBytes, "scene summary");
  } catch (const io::ReadError& e) {
    throw UsageError(summary_path + ": " + e.what());
  }
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw UsageError(summary_path + ": not JSON");
  }
  if (!summary.is_object() || !summary.contains("robot") || !summary["robot"].is_string())
    throw UsageError(summary_path + ": names no robot");
  return summary;
}

std::vector<world::CameraDef> summaryCameras(const nlohmann::json& summary, const std::string& where) {
  std::vector<world::CameraDef> cameras;
  if (!summary.contains("cameras")) return cameras;  // a summary of an older run: the default camera
  for (const nlohmann::json& c : summary["cameras"]) {
    world::CameraDef camera;
    try {
      camera.name = c.at("name").get<std::string>();
      camera.position = vector3(c.at("position"), where + ": camera position");
      camera.look_at = vector3(c.at("look_at"), where + ": camera look_at");
      camera.up = vector3(c.at("up"), where + ": camera up");
      camera.fov_y_deg = c.at("fov_deg").get<double>();
      camera.width = c.at("width").get<int>();
      camera.height = c.at("height").get<int>();
    } catch (const nlohmann::json::exception& e) {
      throw UsageError(where + ": a camera it lists is malformed: " + e.what());
    }
    cameras.push_back(camera);
  }
  return cameras;
}

std::vector<world::BodyDef> summaryBodies(const nlohmann::json& summary, const std::string& where) {
  std::vector<world::BodyDef> bodies;
  if (!summary.contains("bodies")) return bodies;
  for (const nlohmann::json& b : summary["bodies"]) {
    world::BodyDef body;
    try {
      body.name = b.at("name").get<std::string>();
      const std::string shape = b.at("shape").get<std::string>();
      if (shape == "box") body.geometry = robot::Geometry::box(vector3(b.at("size"), where + ": body size"));
      else if (shape == "sphere") body.geometry = robot::Geometry::sphere(b.at("radius").get<double>());
      else if (shape == "cylinder")
        body.geometry = robot::Geometry::cylinder(b.at("radius").get<double>(), b.at("length").get<double>());
      else if (shape == "capsule")
        body.geometry = robot::Geometry::capsule(b.at("radius").get<double>(), b.at("length").get<double>());
      else throw UsageError(where + ": body '" + body.name + "' has an unknown shape '" + shape + "'");
      const nlohmann::json& c = b.at("color");
      body.rgba = Eigen::Vector4d(c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>(),
                                  c.at(3).get<double>());
    } catch (const nlohmann::json::exception& e) {
      throw UsageError(where + ": a body it lists is malformed: " + e.what());
    }
    bodies.push_back(body);
  }
  return bodies;
}

std::string chooseLoggedCase(const std::string& poses_csv, const std::string& case_name) {
  if (!case_name.empty()) return case_name;
  const std::vector<std::string> cases = scenes::loggedCases(poses_csv);
  if (cases.size() != 1) {
    std::string names;
    for (const std::string& c : cases) names += (names.empty() ? "" : ", ") + c;
    throw UsageError("--case is required: the log holds " + std::to_string(cases.size()) + " cases (" + names + ")");
  }
  return cases.front();
}

}  // namespace tools
