// Twist Jacobians of link frames and linear Jacobians of points fixed on links, for any model, allocation-free
// after setup.
//
// Twists have the linear part first, V = [v; w]: rows 0-2 linear velocity (m/s, or m/s per unit of q-dot),
// rows 3-5 angular velocity (rad/s). With W the world, L a link, X_WL = (R_WL, p_WL) its pose and w_WL its angular
// velocity in W:
//   space twist  V_s = [v_s; w_s]: w_s = w_WL expressed in W; v_s = dp_WL/dt - w_WL x p_WL, the velocity of the
//                point of L's (extended) body that is at W's origin, in W. Reference point: W's origin.
//   body twist   V_b = [v_b; w_b] = [R_WL^T dp_WL/dt; R_WL^T w_WL]: the velocity of L's origin and L's angular
//                velocity, both expressed in L. Reference point: L's origin. V_b = Ad(X_LW) V_s.
// The space Jacobian J_s and the body Jacobian J_b (6 x nv) map the joint velocities u to them: V_s = J_s u,
// V_b = J_b u. u is q-dot, except that a floating joint has six velocities, the twist [v; w] of its child C
// relative to its parent, in C (Model::nv). Column i belongs to u[i]; it is zero for joints not between the root
// and L. A floating joint's columns are those of three prismatic joints along C's axes and three revolute joints
// about them, through C's origin. For a revolute joint with unit
// axis a_W through the point p_WJ (both in W): J_s column [p_WJ x a_W; a_W]; for a prismatic joint [a_W; 0].
// The point Jacobian Jv_WP (3 x nv) of a point P fixed on L maps u to dp_WP/dt in W.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "robot/kinematics/kinematics.h"
#include "robot/model/model.h"

namespace robot {

/// A twist Jacobian: 6 rows ([v; w], see the file comment), one column per degree of freedom (Model::nv).
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
/// A point (linear) Jacobian: 3 rows (x, y, z in W), one column per degree of freedom (Model::nv).
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// The frame a twist Jacobian is expressed in (see the file comment).
enum class TwistFrame {
  Space,  ///< J_s: twist in the world W, reference point W's origin
  Body,   ///< J_b: twist in the link frame L, reference point L's origin
};

/// Preallocated workspace of the Jacobian functions for one model: forward-kinematics results and, per link,
/// the movable joints between the root and it. Build it once from the model it is used with; reuse it.
class JacobianData {
 public:
  /// Sizes the buffers and compiles the per-link joint lists of `model`.
  explicit JacobianData(const Model& model);

  /// Forward kinematics at the last configuration given to updateKinematics (or set with forwardKinematics):
  /// X_WL of every link, metres. The Jacobian functions read the link poses from here.
  KinematicsData kinematics;

  /// One degree of freedom on the way from the root to a link (a floating joint is six of them).
  struct ChainJoint {
    int child_link;          ///< the joint's child link C, whose frame lies on the joint axis
    int column;              ///< the column of the joint in the Jacobians (a mimic joint's: its leader's)
    double scale;            ///< d(joint value)/d(q[q_index]): 1, or a mimic joint's multiplier
    bool prismatic;          ///< true for prismatic joints, false for revolute and continuous ones
    Eigen::Vector3d axis_C;  ///< the unit joint axis in C (the same as in the joint frame)
    int axis_index;          ///< 0, 1 or 2 if axis_C is +-x, +-y or +-z of C, else -1
    double axis_sign;        ///< the sign of that axis (+1 or -1) when axis_index >= 0
    /// The axis in W given the child frame's rotation R_WC: a column of R_WC when the axis is a frame axis.
    Eigen::Vector3d axisInWorld(const Eigen::Matrix3d& R_WC) const {
      return axis_index >= 0 ? Eigen::Vector3d(axis_sign * R_WC.col(axis_index)) : Eigen::Vector3d(R_WC * axis_C);
    }
  };
  /// The degrees of freedom between the root and `link`, root first, as [begin, end) pointers into a flat table.
  const ChainJoint* chainBegin(int link) const { return chain_.data() + begin_[link]; }
  /// See chainBegin.
  const ChainJoint* chainEnd(int link) const { return chain_.data() + begin_[link + 1]; }
  /// True if every degree of freedom moves `link` through one joint each (its Jacobians then have every column
  /// written once, none to clear or add to).
  bool movedByEveryJoint(int link) const { return every_[link]; }

 private:
  std::vector<ChainJoint> chain_;
  std::vector<int> begin_;  // per link, plus one past the end
  std::vector<bool> every_;  // per link: movedByEveryJoint
};

/// Runs forwardKinematics(model, q, data.kinematics). Allocates nothing. @throws ModelError for a wrong size.
void updateKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, JacobianData& data);

/// Writes the twist Jacobian of `link` in `frame` at the configuration of the last updateKinematics into J
/// (6 x nv, preallocated). Allocates nothing. @throws ModelError if J's columns are not nv.
void linkJacobian(const Model& model, const JacobianData& data, int link, TwistFrame frame, Eigen::Ref<Matrix6Xd> J);

/// Writes the linear Jacobian Jv_WP (3 x nv, in W) of the point P with coordinates p_LP (metres, in the link
/// frame L) fixed on `link`, at the last updateKinematics. Allocates nothing. @throws ModelError on J's size.
void pointJacobian(const Model& model, const JacobianData& data, int link, const Eigen::Vector3d& p_LP,
                   Eigen::Ref<Matrix3Xd> Jv_WP);

/// The velocity dp_WP/dt (m/s, in W) of the point P fixed on `link` at p_LP (metres, in L), for the joint
/// velocities qdot (nv values, rad/s or m/s, see the file comment) at the last updateKinematics. Allocates nothing.
/// @throws ModelError if qdot has the wrong size.
Eigen::Vector3d pointVelocity(const Model& model, const JacobianData& data, int link, const Eigen::Vector3d& p_LP,
                              const Eigen::Ref<const Eigen::VectorXd>& qdot);

}  // namespace robot
