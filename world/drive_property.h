// A robot joint's spring-damper drive, as plain data: what a scene's `robot.drives`, Python's
// set_drive_property and the tasks give, and what sim::World::setDriveProperty applies.
#pragma once

#include <limits>

namespace world {

/// A joint's drive as SAPIEN's set_drive_property describes it: each step the joint gets
/// tau = stiffness (q_target - q) + damping (v_target - v), plus its gravity torque when compensated, within
/// +-force_limit.
struct DriveProperty {
  double stiffness = 0.0;  ///< N m/rad (revolute) or N/m (prismatic), >= 0
  double damping = 0.0;    ///< N m s/rad or N s/m, >= 0
  double force_limit = std::numeric_limits<double>::infinity();  ///< N m or N, > 0
  /// true: the joint also gets the torque that holds its share of the robot against gravity at the current q
  bool gravity_compensation = false;
};

}  // namespace world
