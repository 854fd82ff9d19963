// The free rigid bodies and the ground plane of a world, as plain data with defaults: what a scene file, Python
// or a tool describes, what the simulation builds (sim::World checks them once, when it takes them, never in a
// step) and what the renderer draws beside the robot (at poses it is given, never the simulation's state).
#pragma once

#include <Eigen/Core>
#include <string>

#include "robot/math/pose.h"
#include "robot/model/model.h"

namespace world {

/// A ground plane: the horizontal plane z = height, which free bodies rest on. A fixed-base robot passes
/// through it; a floating-base robot stands, rolls or falls on it.
struct GroundDef {
  bool enabled = false;   ///< false: no ground
  double height = 0.0;    ///< m, world z of the plane
  double friction = 0.8;  ///< Coulomb friction coefficient, >= 0
};

/// A free rigid body: a shape of uniform density with an initial pose and velocity, and a colour to draw it in.
/// The shape is in the body's frame B, centred at B; cylinders and capsules lie along B's z axis, as in URDF
/// (README, Conventions).
struct BodyDef {
  std::string name;  ///< unique among the world's bodies
  /// box, sphere, cylinder or capsule (a mesh is drawn, read like a link's, but not simulated)
  robot::Geometry geometry = robot::Geometry::box(Eigen::Vector3d(0.2, 0.2, 0.2));
  double mass = 1.0;                               ///< kg, > 0 (unused when is_static)
  /// a static body never moves and has no mass: a table, a shelf, a wall; the robot's links and free bodies
  /// collide with it (its velocity must be zero)
  bool is_static = false;
  robot::Pose X_WB;                                ///< initial pose of the body frame B in the world
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  ///< initial velocity of B's origin, m/s, world frame
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  ///< initial angular velocity, rad/s, world frame
  double friction = 0.5;                           ///< Coulomb friction coefficient, >= 0
  /// rolling friction coefficient, m, >= 0: the resisting torque over the normal force, against rolling
  double rolling_friction = 0.0;
  /// spinning (torsional) friction coefficient, m, >= 0: the resisting torque over the normal force, about
  /// the contact normal
  double spinning_friction = 0.0;
  double restitution = 0.0;                        ///< coefficient of restitution, [0, 1]
  Eigen::Vector4d rgba = Eigen::Vector4d(0.8, 0.8, 0.8, 1.0);  ///< colour for drawing, each in [0, 1]; alpha unused
};

}  // namespace world
