// A scene's logged case as a glTF job, shared by the commands that export it (gltf, view): the robot the
// scene's summary.json names, the case's pose track and the job that animates every link and free body along it.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "robot/model/model.h"
#include "drawing/gltf_export.h"
#include "scenes/pose_log_reader.h"
#include "tools/cli_values.h"

namespace tools {

/// `loaded`, or when it has no visuals a copy drawn with its collision shapes (warned about on stderr), as
/// `render` draws it.
robot::Model withVisuals(const robot::Model& loaded);

/// The folder meshes of robot `robot` (toy_arm or a URDF file) resolve against: "" for a built-in robot.
std::string robotFolder(const std::string& robot);

/// One logged case ready to export: `job` points at `model` and `track`, so it is neither copied nor moved.
struct CaseGltf {
  explicit CaseGltf(robot::Model m) : model(std::move(m)) {}
  CaseGltf(const CaseGltf&) = delete;
  CaseGltf& operator=(const CaseGltf&) = delete;

  std::string scene;      ///< the scene's name as its summary gives it ("" for a summary without one)
  std::string case_name;
  robot::Model model;
  scenes::CaseTrack track;
  drawing::GltfJob job;
};

/// The case `case_name` (empty: the only one logged) of the scene output folder `folder`, with the robot its
/// summary.json names loaded as `spec` says (its package paths and strictness).
/// @throws UsageError for a folder without summary.json, an unknown case, a log without a step or missing a
/// link or body; robot::ModelError for a robot that does not load.
std::unique_ptr<CaseGltf> loadCaseGltf(const std::string& folder, const std::string& case_name, RobotSpec spec);

}  // namespace tools
