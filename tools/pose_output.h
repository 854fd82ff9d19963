// The printed and JSON forms of link poses shared by the fk and sim commands.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "robot/model.h"

namespace tools {

/// `{"robot": NAME, "joints": [...], "qpos": [...], "links": [{"name", "position", "quaternion"}...]}`, links in
/// model order, quaternions (w, x, y, z), full double precision.
nlohmann::json posesJson(const robot::Model& model, const Eigen::VectorXd& q, const std::vector<robot::Pose>& X_WL);
/// One "Link NAME's pose is: Pose([..], [..])." line per link, in model order.
std::string posesText(const robot::Model& model, const std::vector<robot::Pose>& X_WL);
/// The names of the movable joints in q order.
std::vector<std::string> movableJointNames(const robot::Model& model);

}  // namespace tools
