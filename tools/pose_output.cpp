#include "tools/pose_output.h"

#include "tools/cli_values.h"

namespace tools {

std::vector<std::string> movableJointNames(const robot::Model& model) {
  std::vector<std::string> names;
  for (int qi = 0; qi < model.dof(); ++qi) names.push_back(model.qName(qi));
  return names;
}

std::vector<std::string> velocityNames(const robot::Model& model) {
  std::vector<std::string> names;
  for (int vi = 0; vi < model.nv(); ++vi) names.push_back(model.vName(vi));
  return names;
}

void checkFinitePoses(const robot::Model& model, const std::vector<robot::Pose>& X_WL) {
  for (size_t i = 0; i < X_WL.size(); ++i)
    if (!X_WL[i].p.allFinite() || !X_WL[i].R.allFinite())
      throw UsageError("link '" + model.links()[i].name + "': its pose is not finite (" +
                       robot::formatPose(X_WL[i]) + "): the joint origins and values of its chain overflow");
}

nlohmann::json posesJson(const robot::Model& model, const Eigen::VectorXd& q, const std::vector<robot::Pose>& X_WL) {
  checkFinitePoses(model, X_WL);
  nlohmann::json links = nlohmann::json::array();
  for (size_t i = 0; i < X_WL.size(); ++i) {
    const Eigen::Quaterniond r = X_WL[i].quaternion();
    links.push_back({{"name", model.links()[i].name},
                     {"position", {X_WL[i].p.x(), X_WL[i].p.y(), X_WL[i].p.z()}},
                     {"quaternion", {r.w(), r.x(), r.y(), r.z()}}});
  }
  return {{"robot", model.name()},
          {"joints", movableJointNames(model)},
          {"qpos", std::vector<double>(q.data(), q.data() + q.size())},
          {"links", links}};
}

std::string posesText(const robot::Model& model, const std::vector<robot::Pose>& X_WL) {
  checkFinitePoses(model, X_WL);
  std::string s;
  for (size_t i = 0; i < X_WL.size(); ++i)
    s += "Link " + model.links()[i].name + "'s pose is: " + robot::formatPose(X_WL[i]) + ".\n";
  return s;
}

}  // namespace tools
