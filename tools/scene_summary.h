// A finished scene's output folder as the commands that read it back (replay, gltf) see it: its summary.json (the
// robot, cameras, free bodies and ground it names) and the case of its pose log to read.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenes/scene_def.h"

namespace tools {

/// The summary.json of the scene output folder `folder`, with the robot it names.
/// @throws UsageError naming the folder or the file: no summary.json, not JSON, no robot named.
nlohmann::json readSceneSummary(const std::string& folder);

/// The cameras the summary lists (none for a summary of an older run). `where` names the file in errors.
/// @throws UsageError for a malformed camera.
std::vector<world::CameraDef> summaryCameras(const nlohmann::json& summary, const std::string& where);

/// The free bodies the summary lists (name, shape and colour; poses are the log's `body/NAME` rows).
/// @throws UsageError for a malformed body or an unknown shape.
std::vector<world::BodyDef> summaryBodies(const nlohmann::json& summary, const std::string& where);

/// `case_name`, or when it is empty the only case the pose log `poses_csv` holds.
/// @throws UsageError "--case is required: ..." when it holds several; scenes::PoseLogError for a bad log.
std::string chooseLoggedCase(const std::string& poses_csv, const std::string& case_name);

}  // namespace tools
