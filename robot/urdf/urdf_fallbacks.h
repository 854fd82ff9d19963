// The lenient readings of URDF that urdfdom, PyBullet, Pinocchio or RViz accept and the strict rules refuse: each
// takes its fallback with a warning naming the offending element's own line (UrdfErrors::warn, which throws under
// --strict), changing the document the scan hands urdfdom. Private to robot/ (robot/urdf/urdf_scan.cpp).
#pragma once

#include <tinyxml.h>

#include <set>
#include <string>

#include "robot/urdf/urdf_scan.h"

namespace robot {

/// Refuses an unexpanded xacro file (an <xacro:...> element anywhere, or, where <robot> declares the xacro
/// namespace, an attribute with a ${...} or $(...) substitution), with one line saying how to expand it. Never
/// lenient: the macros cannot be read as URDF. The namespace alone is no sign: xacro's output keeps it.
void refuseXacro(const TiXmlElement* robot, const UrdfErrors& err);

/// A visual with several <material> elements keeps the first, as urdfdom and PyBullet do. True if it changed.
bool keepFirstMaterial(TiXmlElement* visual, const std::string& label, const UrdfErrors& err);

/// An <origin> written inside <geometry> is ignored, as PyBullet ignores it (the shape sits at its element's own
/// <origin>). True if it changed.
bool dropOriginsInGeometry(TiXmlElement* geometry, const std::string& label, const UrdfErrors& err);

/// Whether `shape` (the one child of <geometry>) is a box with a zero edge, a sphere or capsule of zero radius, or a
/// cylinder of zero radius or length: it has no extent (`why` says which, if given). Negative sizes are not (the
/// loader refuses them).
bool hasNoExtent(const TiXmlElement* shape, std::string* why = nullptr);

/// hasNoExtent, with a warning: such a shape is left out of drawing and collision, as it draws and collides with
/// nothing in RViz and PyBullet.
bool zeroSizeShape(const TiXmlElement* shape, const std::string& label, const UrdfErrors& err);

/// A <limit> whose effort or velocity is negative (SDF's "no limit", effort="-1") is read as unlimited (0, the
/// URDF value of no limit), as PyBullet reads it. True if it changed.
bool unlimitNegativeLimits(TiXmlElement* joint, const std::string& where, const UrdfErrors& err);

/// A <mimic> on a fixed joint is ignored, as urdfdom and Pinocchio ignore it. True if it changed.
bool dropFixedJointMimic(TiXmlElement* joint, const std::string& where, const UrdfErrors& err);

/// A <mimic> naming a joint that is not in `joints` makes its joint an independent one, as PyBullet reads it.
/// True if it changed.
bool dropMimicOfMissingJoint(TiXmlElement* joint, const std::string& where, const std::set<std::string>& joints,
                             const UrdfErrors& err);

}  // namespace robot
