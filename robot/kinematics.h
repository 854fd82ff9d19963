// Forward kinematics of every link frame of any model, allocation-free after setup.
#pragma once

#include <vector>

#include "robot/model.h"

namespace robot {

/// Preallocated workspace of forwardKinematics for one model: its joint table, compiled once, and the results.
/// Build it from the model it will be used with, and reuse it across calls.
class KinematicsData {
 public:
  /// Sizes the buffers and compiles the joint table of `model`.
  explicit KinematicsData(const Model& model);

  /// Pose of the root link in the world, X_WR; identity by default (the base at the world origin).
  Pose X_WR;
  /// Every link frame in the world, X_WL, indexed like Model::links(); written by forwardKinematics.
  std::vector<Pose> X_WL;

 private:
  friend void forwardKinematics(const Model&, const Eigen::Ref<const Eigen::VectorXd>&, KinematicsData&);
  // how a step moves the child: the general forms, and the cheaper ones for joint frames that are not rotated
  // in their parent (R_PJ = I), the common case, with revolute axes along a frame axis (as Pinocchio's RX/RY/RZ)
  enum class Kind { Fixed, FixedTranslation, Revolute, RevoluteAboutFrameAxis, Prismatic, PrismaticUnrotated };
  // one entry per joint in traversal order; for revolute joints the child rotation in the parent frame is
  // R_PJ R(q) = A + sin(q) B + (1 - cos(q)) C with A = R_PJ, B = R_PJ [axis], C = R_PJ [axis]^2
  struct Step {
    Kind kind;
    int parent, child, q_index;
    int axis_index;             // RevoluteAboutFrameAxis: 0, 1 or 2 (x, y, z)
    double axis_sign;           // RevoluteAboutFrameAxis: +1 or -1
    Eigen::Matrix3d A, B, C;
    Eigen::Vector3d p_PJ;       // joint origin in the parent frame, metres
    Eigen::Vector3d axis_P;     // prismatic: the axis in the parent frame
  };
  std::vector<Step> steps_;
  int root_ = 0;
};

/// Computes X_WL of every link for configuration q (one value per movable joint, rad or m, in Model order).
/// Allocates nothing. @throws ModelError "expected N joint values, got M" if q has the wrong size; limits are
/// not checked here (see Model::checkConfiguration).
void forwardKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data);

/// Convenience for one-off use: every link's X_WL at q, with the root at the world origin. Allocates.
std::vector<Pose> computeLinkPoses(const Model& model, const Eigen::VectorXd& q);

}  // namespace robot
