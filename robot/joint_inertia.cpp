#include "robot/joint_inertia.h"

#include "robot/kinematics.h"

namespace robot {

Eigen::VectorXd jointInertias(const Model& model, const Eigen::VectorXd& q) {
  const std::vector<Pose> X_WL = computeLinkPoses(model, q);
  const auto n_links = model.links().size();
  // below[l][j]: link l lies beyond joint j; filled parent-first along the traversal
  std::vector<std::vector<bool>> below(n_links, std::vector<bool>(model.joints().size(), false));
  for (const int ji : model.traversal()) {
    const Joint& j = model.joints()[ji];
    below[j.child_link] = below[j.parent_link];
    below[j.child_link][ji] = true;
  }
  Eigen::VectorXd M = Eigen::VectorXd::Zero(model.dof());
  for (int qi = 0; qi < model.dof(); ++qi) {
    const int ji = model.movableJoints()[qi];
    const Joint& j = model.joints()[ji];
    // the joint's axis and origin in the world: the child frame sits on the joint frame, so use it
    const Pose& X_WC = X_WL[j.child_link];
    const Eigen::Vector3d a_W = X_WC.R * j.axis;
    const Eigen::Vector3d o_W = X_WC.p;
    for (size_t li = 0; li < n_links; ++li) {
      const Link& l = model.links()[li];
      if (!below[li][ji] || !l.inertial) continue;
      const Inertial& in = *l.inertial;
      if (j.type == JointType::Prismatic) {
        M[qi] += in.mass;
        continue;
      }
      const Pose X_WI = X_WL[li] * in.X_LI;
      const Eigen::Matrix3d I_W = X_WI.R * in.I_I * X_WI.R.transpose();
      const Eigen::Vector3d r = a_W.cross(X_WI.p - o_W);  // lever arm of the centre of mass
      M[qi] += a_W.dot(I_W * a_W) + in.mass * r.squaredNorm();
    }
  }
  return M;
}

}  // namespace robot
