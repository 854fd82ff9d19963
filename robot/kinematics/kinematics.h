// Forward kinematics of every link frame of any model, allocation-free after setup.
#pragma once

#include <vector>

#include "robot/model/model.h"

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
  // How a step turns the child's frame, cheapest first. Same: R_WC = R_WP (a fixed or prismatic joint whose
  // frame is not rotated in its parent). Planar: the child's column k is a parent column m up to sign, and the
  // other two child columns are combinations of the other two parent columns; this covers every revolute joint
  // whose axis is a frame axis both in J and in P (Pinocchio's RX/RY/RZ, and DH-style quarter-turn origins),
  // and fixed or prismatic joints whose frame is rotated about a parent axis (entries within 4 eps of 0 or +-1
  // count as exact, as rpy quarter turns give them). Rotated: R_WC = R_WP R_PJ. Revolute, any other revolute
  // joint: R_WC = R_WP (A + sin(q) B + (1 - cos(q)) C) with A = R_PJ, B = R_PJ [axis], C = R_PJ [axis]^2.
  // Free, a floating joint: R_WC = R_WP B with B = R_PJ R(quaternion), written per call.
  enum class Kind : unsigned char { Same, Planar, Rotated, Revolute, Free };
  // one entry per joint in traversal order; every step moves the child's origin to p_WP + R_WP t
  struct Step {
    Kind kind = Kind::Same;
    // Planar: child column k = sigma * parent column m; child columns a = k+1, b = k+2 (mod 3) take parent
    // columns i = m+1, j = m+2 (mod 3) with the coefficients g = cos(q) G + sin(q) H, g = (R_PC(i,a), R_PC(j,a),
    // R_PC(i,b), R_PC(j,b)); for fixed and prismatic joints cos_q, sin_q stay 1, 0, so g = G
    unsigned char k = 0, a = 0, b = 0, m = 0, i = 0, j = 0;
    int parent = 0, child = 0;
    int rotation = -1;          // Rotated, Revolute, Free: index into rotations_
    double sigma = 1.0;         // Planar: +1 or -1
    double cos_q = 1.0, sin_q = 0.0;  // revolute joints: cos q and sin q, written by forwardKinematics
    Eigen::Vector3d t;          // the child's origin in the parent frame: p_PJ, plus q axis_P for prismatic joints
    Eigen::Vector4d G = Eigen::Vector4d::Zero(), H = Eigen::Vector4d::Zero();  // Planar: see above
  };
  // the joint values a step reads: a revolute joint's sine and cosine, a prismatic joint's offset, a floating
  // joint's translation and quaternion
  enum class MotionKind : unsigned char { Revolute, Prismatic, Floating };
  struct Motion {
    int step = 0, q_index = 0;
    double scale = 1.0, offset = 0.0;  // the joint value is scale * q[q_index] + offset (a mimic joint's coupling)
    MotionKind kind = MotionKind::Revolute;
    Eigen::Vector3d p_PJ, axis_P;  // prismatic: the joint origin and the axis in the parent frame
  };
  struct Rotation {  // the matrices of a Rotated (A = R_PJ only), Revolute or Free (A = R_PJ, B) step
    Eigen::Matrix3d A, B, C;
  };
  std::vector<Step> steps_;
  std::vector<Motion> motions_;
  std::vector<Rotation> rotations_;
  int root_ = 0;
};

/// Computes X_WL of every link for configuration q (Model order: one value per movable joint, rad or m, seven per
/// floating joint, whose quaternion is normalised here).
/// Allocates nothing. @throws ModelError "expected N joint values, got M" if q has the wrong size; limits are
/// not checked here (see Model::checkConfiguration).
void forwardKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data);

/// Convenience for one-off use: every link's X_WL at q, with the root at the world origin. Allocates.
std::vector<Pose> computeLinkPoses(const Model& model, const Eigen::VectorXd& q);

}  // namespace robot
