// The settings of a simulated world, as plain data with defaults: timestep, gravity, solver, how the robot's base
// and joints are held, the ground. A scene's `world:` section, the `sim` command and Python's World fill it;
// sim::World checks it once, when it is created (sim::WorldConfig adds what only the simulation needs).
#pragma once

#include <Eigen/Core>

#include "world/body_def.h"

namespace world {

/// The shortest and longest timestep a world takes, s: below 1e-6 s Bullet's step rounds to none at all (it skips
/// steps shorter than its epsilon) and a long run's step count overflows; above 1 s no contact or motor is resolved.
inline constexpr double kMinTimestep = 1e-6, kMaxTimestep = 1.0;
/// The most free rigid bodies a world holds: the cost of a step grows with the square of the bodies in contact
/// (1,000 spheres at one point: seconds a step), and a step cannot be interrupted.
inline constexpr int kMaxBodies = 1000;
/// The most pairs of free bodies whose bounding spheres overlap where they start (robot::boundsOverlap): the first
/// step makes a contact manifold for each (1,000 spheres at one point: 500,000 pairs, 1.5 GB and seconds a step).
/// 20,000 holds a packed grid of 1,000 touching boxes (about 10,500).
inline constexpr int kMaxBodyOverlaps = 20000;

/// How the robot's joints are driven to their targets.
enum class Drive : unsigned char {
  Motors,          ///< Bullet's joint motors: constraints solved with the contacts (plus feed_forward)
  ComputedTorque,  ///< joint torques from the model's inverse dynamics on a critically damped PD law, no motor
                   ///< constraints (fixed bases without mimic joints; no velocity mode)
};

/// The settings of a world.
struct WorldSettings {
  double timestep = 1.0 / 240.0;                            ///< s, in [kMinTimestep, kMaxTimestep]
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  ///< m/s^2, in the world frame
  /// constraint solver iterations, >= 1; 0: the robot's default, 50 per movable joint on its longest chain
  /// (sim::defaultSolverIterations)
  int solver_iterations = 0;
  /// false: the root link is a free-floating rigid body (six degrees of freedom besides q, Bullet's floating
  /// base) that also collides with the ground; true: it is welded to the world
  bool fixed_base = true;
  /// Coulomb friction of the robot's colliders, >= 0 (Bullet multiplies the two coefficients of a contact)
  double link_friction = 0.5;
  GroundDef ground;  ///< the ground plane (none by default)
  /// true: the joints held or driven to a position also get the torques of the model's inverse dynamics at the
  /// current state (gravity, Coriolis and centrifugal terms; robot/dynamics/dynamics.h) added every step, each
  /// within its joint's effort, so that the motors need not work against gravity (fixed bases, motors only)
  bool feed_forward = true;
  Drive drive = Drive::Motors;  ///< how the joints are driven (with the joint motors on)
  /// rad/s, > 0, and at most 0.5 / timestep with the computed-torque drive: the natural frequency of its PD law
  /// (its time constant is 1 / drive_bandwidth); unused by the motors
  double drive_bandwidth = 40.0;
};

}  // namespace world
