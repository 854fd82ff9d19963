#include "robot/kinematics/kinematic_chain.h"

#include <algorithm>

namespace robot {

std::vector<int> chainToLink(const Model& model, int link) {
  if (link < 0 || link >= static_cast<int>(model.links().size()))
    throw ModelError("link index " + std::to_string(link) + " out of range");
  std::vector<int> joints;
  for (int l = link; model.links()[l].parent_joint >= 0; l = model.joints()[model.links()[l].parent_joint].parent_link)
    joints.push_back(model.links()[l].parent_joint);
  std::reverse(joints.begin(), joints.end());
  return joints;
}

std::vector<int> movableChainToLink(const Model& model, int link) {
  std::vector<int> joints;
  for (int j : chainToLink(model, link))
    if (model.joints()[j].movable()) joints.push_back(j);
  return joints;
}

int defaultTipLink(const Model& model) {
  const int named = model.findLink("end_effector");
  if (named >= 0) return named;
  int best = model.rootLink();
  size_t most = 0;
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    const size_t n = movableChainToLink(model, l).size();
    if (n >= most) {
      most = n;
      best = l;
    }
  }
  return best;
}

int requireLink(const Model& model, const std::string& name) {
  const int l = model.findLink(name);
  if (l >= 0) return l;
  std::string names;
  for (const Link& link : model.links()) names += (names.empty() ? "" : ", ") + link.name;
  throw ModelError("no link '" + name + "' in " + model.name() + " (links: " + names + ")");
}

}  // namespace robot
