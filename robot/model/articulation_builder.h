// A small builder for articulations in the style of SAPIEN's: links with primitive shapes and solid masses,
// joints with a pose in the parent and a pose in the child.
#pragma once

#include <string>
#include <vector>

#include "robot/model/model.h"

namespace robot {

/// A joint as an articulation builder takes it. Unlike URDF, the child link's frame need not be the joint frame:
/// X_CJ places the joint frame in the child frame (SAPIEN's pose_in_child).
struct BuilderJoint {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parent;                               ///< parent link name
  std::string child;                                ///< child link name
  Pose X_PJ;                                        ///< joint frame in the parent link frame
  Pose X_CJ;                                        ///< joint frame in the child link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< axis in the joint frame
  double lower = 0.0;                               ///< rad or m
  double upper = 0.0;                               ///< rad or m
  double effort = 0.0;                              ///< N or N m
  double velocity = 0.0;                            ///< rad/s or m/s
  double damping = 0.0;                             ///< viscous damping, N s/m or N m s/rad
};

/// Builds a ModelDef link by link. A joint whose X_CJ is not the identity is encoded the URDF way: the joint's
/// child becomes a massless frame link "<joint>_frame" on the joint axis, and a fixed joint "<joint>_offset"
/// places the real child link at X_CJ^-1 in it, so every link keeps the frame the builder gave it.
class ArticulationBuilder {
 public:
  /// Starts a robot of the given name.
  explicit ArticulationBuilder(std::string robot_name);

  /// Adds a link; the shape and mass calls that follow apply to it.
  ArticulationBuilder& addLink(const std::string& name);
  /// Adds `geometry` at X_LG in the current link's frame, as a visual with colour `rgba` and as a collision.
  ArticulationBuilder& addShape(const Geometry& geometry, const Pose& X_LG, const Eigen::Vector4d& rgba);
  /// Adds `geometry` at X_LG in the current link's frame as a visual only, with colour `rgba` (each in [0, 1]).
  ArticulationBuilder& addVisual(const Geometry& geometry, const Pose& X_LG, const Eigen::Vector4d& rgba);
  /// Adds `geometry` at X_LG in the current link's frame as a collision only.
  ArticulationBuilder& addCollision(const Geometry& geometry, const Pose& X_LG);
  /// Gives the current link `mass` kg with its centre of mass and principal frame at X_LI and the inertia I_I
  /// about the centre of mass in that frame (kg m^2), as a URDF <inertial> states them.
  ArticulationBuilder& setMassAndInertia(double mass, const Pose& X_LI, const Eigen::Matrix3d& I_I);
  /// Gives the current link `mass` kg spread with uniform density over its collision shapes; the inertia tensor
  /// about the common centre of mass is computed exactly (parallel-axis theorem), in the link frame.
  ArticulationBuilder& setSolidMass(double mass);
  /// Adds a joint (see BuilderJoint). Links may be added before or after the joints that name them.
  ArticulationBuilder& addJoint(const BuilderJoint& joint);

  /// The definition built so far, with the helper frames of pose-in-child joints inserted.
  ModelDef definition() const;
  /// Validates and builds the model. @throws ModelError as Model::create.
  Model build() const { return Model::create(definition()); }

 private:
  LinkDef& current();
  std::string name_;
  std::vector<LinkDef> links_;
  std::vector<BuilderJoint> joints_;
};

}  // namespace robot
