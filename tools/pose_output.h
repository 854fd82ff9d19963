// The printed and JSON forms of link poses shared by the fk and sim commands.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "robot/model/model.h"

namespace tools {

/// Refuses poses that left the finite numbers (joint origins whose sums overflow, 1e308 + 1e308), naming the first
/// such link. @throws UsageError.
void checkFinitePoses(const robot::Model& model, const std::vector<robot::Pose>& X_WL);
/// `{"robot": NAME, "joints": [...], "qpos": [...], "links": [{"name", "position", "quaternion"}...]}`, links in
/// model order, quaternions (w, x, y, z), full double precision. @throws UsageError for a non-finite pose.
nlohmann::json posesJson(const robot::Model& model, const Eigen::VectorXd& q, const std::vector<robot::Pose>& X_WL);
/// One "Link NAME's pose is: Pose([..], [..])." line per link, in model order. @throws UsageError for a non-finite
/// pose.
std::string posesText(const robot::Model& model, const std::vector<robot::Pose>& X_WL);
/// The names of the values of q in order: the movable joints' names, and NAME/x ... NAME/qz for a floating joint
/// (robot::Model::qName).
std::vector<std::string> movableJointNames(const robot::Model& model);
/// The names of the velocity values, the Jacobians' columns: as movableJointNames, and NAME/vx ... NAME/wz for a
/// floating joint (robot::Model::vName).
std::vector<std::string> velocityNames(const robot::Model& model);

}  // namespace tools
