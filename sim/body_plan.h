// How a robot model maps onto a Bullet multibody: fixed joints are merged into bodies, and every body's mass
// properties are moved to its centre of mass and principal axes, which is the frame Bullet keeps state in.
#pragma once

#include <string>
#include <vector>

#include "robot/model/model.h"

namespace sim {

/// One rigid body of the multibody: the base, or the child of one movable joint, with every link welded to it
/// by fixed joints. Its frame B is the frame of its lead link.
struct BodyPlan {
  int joint = -1;        ///< the movable joint whose child leads this body; -1 for the base
  int parent_body = -1;  ///< index into MultibodyPlan::bodies; -1 for the base
  int lead_link = -1;    ///< the model link whose frame is B
  robot::Pose X_PJ;      ///< the joint frame in the parent body's frame (unused for the base)
  double mass = 0.0;     ///< kg, all welded links together
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  ///< kg m^2, about the COM along X_BC's axes
  robot::Pose X_BC;      ///< the centre-of-mass frame C (principal axes, right-handed) in B
};

/// Where a model link sits: on which body, and at which pose in that body's centre-of-mass frame.
struct LinkPlacement {
  int body = -1;       ///< index into MultibodyPlan::bodies
  robot::Pose X_BL;    ///< the link frame in the body frame B
  robot::Pose X_CL;    ///< the link frame in the body's centre-of-mass frame C: X_WL = X_WC * X_CL
  bool unrotated = false;  ///< X_CL.R is exactly the identity (readback then skips the rotation product)
};

/// The multibody layout of a model: bodies parent-first (Bullet's link i is bodies[i + 1]), and one placement
/// per model link.
struct MultibodyPlan {
  std::vector<BodyPlan> bodies;
  std::vector<LinkPlacement> links;
  std::vector<int> body_of_q;  ///< for each configuration index, the body its joint moves
  std::vector<int> mimic_bodies;  ///< the bodies moved by mimic joints (each body's `joint` is the mimic joint)
  std::vector<std::string> warnings;  ///< what the plan changed to make the model simulable (massless bodies)
};

/// Plans the multibody of `model`. Inertias with off-diagonal terms or rotated inertial frames are combined
/// exactly (parallel-axis theorem) and diagonalised; a principal moment of zero is raised to 1e-9 of the largest
/// (or 1e-12 kg m^2) so the articulated inertia stays invertible.
/// A movable body without mass whose descendants have mass gets 1e-6 of their mass, with a warning in `warnings`
/// (it carries them; a kinematic set is unchanged and the rest of the dynamics changes by that fraction).
/// `override_link` and `override_inertial`, if given, replace that link's inertial (WorldConfig::inertial_override).
/// @throws robot::ModelError naming the link if a movable body and all its descendants have no mass.
MultibodyPlan planMultibody(const robot::Model& model, int override_link = -1,
                            const robot::Inertial* override_inertial = nullptr);

}  // namespace sim
