#include "robot/kinematics/joint_ranges.h"

#include <cmath>

namespace robot {

JointRanges jointLimitRanges(const Model& model) {
  model.requireOneValuePerJoint("joint ranges");
  JointRanges r{Eigen::VectorXd(model.dof()), Eigen::VectorXd(model.dof())};
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints()[model.movableJoints()[i]];
    r.lower[i] = j.limited() ? j.lower : -M_PI;
    r.upper[i] = j.limited() ? j.upper : M_PI;
  }
  return r;
}

void checkJointRanges(const Model& model, const JointRanges& ranges) {
  model.requireOneValuePerJoint("joint ranges");
  if (ranges.lower.size() != model.dof() || ranges.upper.size() != model.dof())
    throw ModelError("expected " + std::to_string(model.dof()) + " joint ranges, got " +
                     std::to_string(ranges.lower.size()));
  for (int i = 0; i < model.dof(); ++i) {
    const std::string& name = model.joints()[model.movableJoints()[i]].name;
    if (!std::isfinite(ranges.lower[i]) || !std::isfinite(ranges.upper[i]))
      throw ModelError("joint '" + name + "': range has a non-finite bound");
    if (ranges.lower[i] > ranges.upper[i])
      throw ModelError("joint '" + name + "': range [" + formatNumber(ranges.lower[i]) + ", " +
                       formatNumber(ranges.upper[i]) + "] has its lower bound above its upper bound");
  }
}

}  // namespace robot
