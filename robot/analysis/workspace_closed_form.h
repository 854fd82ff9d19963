// The reachable workspace in closed form for the chains where it can be written down: revolute, revolute,
// prismatic with all three axes parallel (a SCARA arm, as the homework's toy arm), the first joint turning a
// full circle. Derivation: joints 1 and 2 rotate about axes parallel to the unit u, which changes no point's
// component along u, and joint 3 slides along u; so the height h = p . u = h0 + s3 q3 (s3 = a3 . u = +-1)
// depends on q3 alone. Seen along u, the point is l2 from axis 2, which is l1 from axis 1, at an angle
// phase + s2 q2 between the two arms (s2 = a2 . u); so its distance from axis 1 is
//   r(q2) = sqrt(l1^2 + l2^2 + 2 l1 l2 cos(phase + s2 q2)),
// unchanged by q1 and q3, while q1's full turn sweeps every direction about axis 1. Hence
//   W = { p : r_min <= r(p) <= r_max, h_min <= h(p) <= h_max },
// a thick-walled tube (an annulus swept along the axis) of volume pi (r_max^2 - r_min^2) (h_max - h_min),
// with [r_min, r_max] the range of r over q2's interval and [h_min, h_max] that of h over q3's.
#pragma once

#include <optional>

#include "robot/analysis/workspace.h"

namespace robot {

/// The closed form of a SCARA-type workspace (see the file comment). Lengths in metres, angles in radians.
struct AnnularWorkspace {
  WorkspaceAxis axis;                     ///< joint 1's line, direction u
  int joints[3] = {-1, -1, -1};           ///< the chain's revolute, revolute and prismatic joint (model indices)
  double l1 = 0;                          ///< the distance between the two revolute axes
  double l2 = 0;                          ///< the point's distance from the second revolute axis
  double phase = 0;                       ///< the angle from arm 1 to arm 2 about u at q2 = 0
  double s2 = 1;                          ///< +1 if joint 2 turns about u, -1 if about -u
  double h0 = 0;                          ///< the height at q3 = 0
  double s3 = 1;                          ///< +1 if joint 3 slides along u, -1 along -u
  double radius_min = 0, radius_max = 0;  ///< the range of r over q2's interval
  double height_min = 0, height_max = 0;  ///< the range of h over q3's interval
  /// pi (r_max^2 - r_min^2) (h_max - h_min), m^3.
  double volume() const;
  /// True if p_W (metres, in W) is in the set, to `tolerance` metres.
  bool contains(const Eigen::Vector3d& p_W, double tolerance = 1e-9) const;
};

/// The closed form of the workspace def describes, if its chain is of that kind; std::nullopt otherwise (other
/// joint types or counts, axes not parallel, or a first joint whose range is less than a full turn).
/// @throws ModelError as sampleWorkspace for an invalid link or ranges.
std::optional<AnnularWorkspace> annularWorkspace(const Model& model, const WorkspaceDef& def);

}  // namespace robot
