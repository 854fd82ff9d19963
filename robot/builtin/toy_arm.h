// The toy arm of the homework (Problem 3): a fixed box base, two revolute joints about -z and a prismatic joint
// along -z, an end effector bar with two pads. Its closed-form forward kinematics is written out by hand here,
// independently of the generic forwardKinematics, so each checks the other and the simulation.
#pragma once

#include <array>

#include "robot/model/articulation_builder.h"

namespace robot {

/// The seven links the homework's Fig. 2 prints, in its order (helper frames of the URDF encoding excluded).
inline constexpr std::array<const char*, 7> kToyArmFigureLinks = {"base", "link1", "link2", "link3",
                                                                  "end_effector", "left_pad", "right_pad"};

/// The toy arm written in the articulation builder. Joint values: q1 (rad, [0, 2pi]), q2 (rad, [-pi/2, pi/2]),
/// q3 (m, [-1, 1], positive moves link3 down).
ArticulationBuilder toyArmBuilder();
/// The toy arm's model, built from toyArmBuilder().
Model toyArmModel();

/// The closed-form pose of the end effector in the world, T(q) = X_WE, q = (q1 rad, q2 rad, q3 m):
///   R = Rz(-(q1 + q2)),  p = (1.6 sin q1 + 2.0 sin(q1 + q2),  1.6 cos q1 + 2.0 cos(q1 + q2),  0.85 - q3).
Pose toyArmEndEffectorPose(const Eigen::Vector3d& q);
/// The closed-form world poses of the seven links of kToyArmFigureLinks, in that order, at q.
std::array<Pose, 7> toyArmClosedFormPoses(const Eigen::Vector3d& q);

}  // namespace robot
