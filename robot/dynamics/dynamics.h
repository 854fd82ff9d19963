// Rigid-body dynamics of a model from its inertials (URDF inertial origins and full tensors), here with its base
// fixed (robot/dynamics/floating_dynamics.h: with a free-floating base): inverse
// dynamics (recursive Newton-Euler), the joint-space mass matrix (composite rigid bodies), gravity and Coriolis
// torques, forward dynamics (articulated bodies), energies, mass and centre of mass. Mimic joints move with their
// leaders: each contributes through its multiplier to its leader's value of q. Every call writes into a
// preallocated DynamicsData and allocates nothing.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "robot/model/model.h"
#include "robot/math/spatial.h"

namespace robot {

/// The mass properties of one rigid body of the model: links welded by fixed joints, named by its top link.
struct BodyInertial {
  int link = -1;                                    ///< the top link: the root or a movable joint's child
  double mass = 0.0;                                ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();    ///< centre of mass in the top link's frame, m
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();  ///< inertia about the centre of mass, top link's axes, kg m^2
};

/// Every body of `model` with the inertials of its links combined, parents first (what a simulator should hold).
std::vector<BodyInertial> bodyInertials(const Model& model);

/// Preallocated workspace and results of the dynamics functions for one model. Build it from the model it is
/// used with. The base is at X_WR: fixed there, or (robot/dynamics/floating_dynamics.h) where a free base is now.
class DynamicsData {
 public:
  /// Sizes every buffer for `model`. `matrices` false leaves out the mass matrices and their factorisations
  /// (dof^2 numbers each: 800 MB for 10,000 joints), for users of inverseDynamics and the articulated-body
  /// forwardDynamics only; a function that needs them then sizes them on its first call.
  explicit DynamicsData(const Model& model, bool matrices = true);

  Pose X_WR;                                                 ///< the root link in the world
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0, 0, -9.81);  ///< m/s^2, in the world frame

  Eigen::VectorXd tau;   ///< inverseDynamics: N m or N per value of q
  Eigen::MatrixXd M;     ///< massMatrix: dof x dof, symmetric positive definite (kg m^2, kg, kg m)
  Eigen::VectorXd g;     ///< gravityTorques: the torques that hold q still against gravity
  Eigen::VectorXd c;     ///< coriolisTorques: C(q, qd) qd
  Eigen::VectorXd qdd;   ///< forwardDynamics: rad/s^2 or m/s^2
  /// inverseDynamics: each movable joint's own torque or force, S^T f (mimic joints included, before they are
  /// added to their leaders), indexed like Model::joints() (0 for fixed joints)
  Eigen::VectorXd tau_joint;

  /// floatingMassMatrix: (6 + dof) square, the root's twist first, then q's values
  Eigen::MatrixXd M_float;
  /// floatingInverseDynamics: the wrench [f; n] on the root at its origin in its frame (N, N m), then the joints'
  /// torques or forces
  Eigen::VectorXd tau_float;
  /// floatingForwardDynamics: the root's spatial acceleration A_R (root frame: m/s^2, rad/s^2), then qdd
  Eigen::VectorXd nu_dot;

  /// External wrenches [f; n] on each link at its origin, in its frame (N, N m), indexed like Model::links();
  /// inverseDynamics and forwardDynamics take them into account when `use_external` is true.
  std::vector<Vector6d> F_ext;
  bool use_external = false;

 private:
  using VectorRef = Eigen::Ref<const Eigen::VectorXd>;
  friend struct DynamicsAccess;
  friend const Eigen::VectorXd& gravityTorques(const Model&, DynamicsData&, const VectorRef&);
  friend const Eigen::VectorXd& coriolisTorques(const Model&, DynamicsData&, const VectorRef&, const VectorRef&);
  friend const Eigen::VectorXd& forwardDynamics(const Model&, DynamicsData&, const VectorRef&, const VectorRef&,
                                                const VectorRef&);
  friend double kineticEnergy(const Model&, DynamicsData&, const VectorRef&, const VectorRef&);
  friend double potentialEnergy(const Model&, DynamicsData&, const VectorRef&);
  friend Eigen::Vector3d centreOfMass(const Model&, DynamicsData&, const VectorRef&);
  friend std::vector<BodyInertial> bodyInertials(const Model&);
  friend const Eigen::VectorXd& floatingForwardDynamics(const Model&, DynamicsData&, const VectorRef&,
                                                        const Vector6d&, const VectorRef&, const VectorRef&);
  friend const Eigen::VectorXd& floatingInverseDynamics(const Model&, DynamicsData&, const VectorRef&,
                                                        const Vector6d&, const VectorRef&, const Vector6d&,
                                                        const VectorRef&);
  friend double floatingKineticEnergy(const Model&, DynamicsData&, const VectorRef&, const Vector6d&,
                                      const VectorRef&);
  // The model as bodies: links welded together by fixed joints move as one rigid body, named by its top link (the
  // root, or the child of a movable joint), with the links' inertias folded into the top link's frame. The
  // algorithms step over the movable joints only, each from its parent body's frame to its child's.
  struct JointStep {
    int joint = 0;              // index into Model::joints()
    int parent = 0, child = 0;  // bodies, by their top links
    bool prismatic = false;
    int q_index = -1;
    double scale = 1.0, offset = 0.0;
    Eigen::Matrix3d A, B, C;  // R_PC = A + sin B + (1 - cos) C for revolute joints; A = R_PJ, P the parent body
    Eigen::Vector3d p_PJ, axis_P;
    Vector6d S;               // the joint's motion in the child frame: [0; axis] or [axis; 0]
    Eigen::Vector3d axis;     // the axis in the child frame
    int unit = -1;            // the entry of S that is +-1 when the axis is a unit vector of the frame, else -1
    double unit_sign = 1.0;
    // S . x, and the matrix product I S, without the zeros of S
    double dotS(const Vector6d& x) const {
      if (unit >= 0) return unit_sign * x[unit];
      return prismatic ? axis.dot(x.head<3>()) : axis.dot(x.tail<3>());
    }
    Vector6d timesS(const Matrix6d& I) const {
      if (unit >= 0) return unit_sign * I.col(unit);
      return prismatic ? Vector6d(I.leftCols<3>() * axis) : Vector6d(I.rightCols<3>() * axis);
    }
  };
  std::vector<JointStep> steps_;          // traversal order
  std::vector<int> body_of_link_;         // each link's body (its top link)
  std::vector<int> step_of_body_;         // the movable joint above each body, -1 for the root
  std::vector<Pose> X_BL_;                // each link in its body's frame
  std::vector<RigidInertia> inertia_;     // each body's, about its top link's origin, in that frame
  std::vector<Matrix6d> I6_;              // the same as 6x6 matrices
  std::vector<Pose> X_PB_, X_WB_;         // each body in its parent body and in the world
  std::vector<Vector6d> v_, a_, f_, c_bias_, pA_, U_, F_body_;
  std::vector<RigidInertia> Ic_;
  std::vector<Matrix6d> IA_;
  std::vector<double> D_, u_;
  Eigen::LLT<Eigen::MatrixXd> llt_, llt_float_;
  Eigen::VectorXd zero_, rhs_, rhs_float_;
  int root_ = 0;
  bool has_mimic_ = false;
};

/// tau = M(q) qdd + C(q, qd) qd + g(q) (minus the external wrenches' share) into data.tau: recursive Newton-Euler.
/// @throws ModelError "expected N joint values, got M" for vectors of the wrong size.
const Eigen::VectorXd& inverseDynamics(const Model& model, DynamicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd);

/// The joint-space mass matrix M(q) into data.M: composite rigid bodies. @throws ModelError as inverseDynamics.
const Eigen::MatrixXd& massMatrix(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// g(q) = inverseDynamics(q, 0, 0) without external wrenches, into data.g.
const Eigen::VectorXd& gravityTorques(const Model& model, DynamicsData& data,
                                      const Eigen::Ref<const Eigen::VectorXd>& q);

/// C(q, qd) qd = inverseDynamics(q, qd, 0) - g(q) without external wrenches, into data.c.
const Eigen::VectorXd& coriolisTorques(const Model& model, DynamicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd);

/// qdd from q, qd and tau into data.qdd: the articulated-body algorithm, or for a model with mimic joints the mass
/// matrix and a Cholesky solve. @throws ModelError as inverseDynamics.
const Eigen::VectorXd& forwardDynamics(const Model& model, DynamicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& tau);

/// The kinetic energy at (q, qd), J.
double kineticEnergy(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd);

/// The potential energy of gravity at q, J, zero with every centre of mass at the world origin.
double potentialEnergy(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// The centre of mass of the whole robot at q, m, in the world frame (the origin for a massless robot).
Eigen::Vector3d centreOfMass(const Model& model, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace robot
