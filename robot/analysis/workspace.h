// The reachable workspace of a point fixed on a link: W_R = { p_WP(q) : q in Q } for a box Q of configurations,
// sampled, summarised (bounding box, radius and height about the first joint's axis) and its volume estimated.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "robot/model/model.h"
#include "robot/kinematics/joint_ranges.h"

namespace robot {

/// What to sample. Plain definition; sampleWorkspace validates it.
struct WorkspaceDef {
  int link = -1;                                   ///< the link the point is fixed on (index in the model)
  Eigen::Vector3d p_LP = Eigen::Vector3d::Zero();  ///< the point in the link frame L, metres
  JointRanges ranges;         ///< the configuration box Q; empty vectors: the model's limits (jointLimitRanges)
  int samples = 100000;       ///< configurations drawn uniformly in Q, >= 1
  int volume_probes = 20000;  ///< points drawn uniformly in the box for the volume estimate, >= 0
  unsigned seed = 1;          ///< the random generator's seed: the same seed gives the same result
};

/// The line of the first movable joint of the chain: fixed in W whatever q is. `direction` is the unit axis,
/// turned to point up (direction.z() >= 0); radius and height are measured about and along it.
struct WorkspaceAxis {
  int joint = -1;                                        ///< the joint's index in the model; -1: no movable joint
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       ///< a point on the line (the joint's origin), metres, in W
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit direction in W
  /// The distance of p_W from the line, metres.
  double radius(const Eigen::Vector3d& p_W) const;
  /// The height p_W . direction, metres (along the axis, from the plane through W's origin normal to it).
  double height(const Eigen::Vector3d& p_W) const { return p_W.dot(direction); }
};

/// The sampled workspace and what is measured from it. Lengths in metres, volumes in m^3, all in W.
struct WorkspaceSamples {
  std::vector<Eigen::Vector3d> points;    ///< p_WP for each sampled configuration
  Eigen::Vector3d box_min, box_max;       ///< the samples' axis-aligned bounding box
  WorkspaceAxis axis;                     ///< the first joint's line
  double radius_min = 0, radius_max = 0;  ///< the samples' range of WorkspaceAxis::radius
  double height_min = 0, height_max = 0;  ///< the samples' range of WorkspaceAxis::height
  /// Hit-or-miss Monte Carlo: `probes` points uniform in the bounding box grown by 1% of its diagonal, `hits`
  /// of them reachable (PointReacher from the nearest samples' configurations gets within 1e-7 m);
  /// volume = box volume * hits / probes, volume_std its binomial standard deviation. A point the solver
  /// fails to reach counts as a miss, so the estimate can only err low beyond the statistical spread.
  int probes = 0, hits = 0;
  double probe_box_volume = 0;
  double volume = 0, volume_std = 0;
};

/// The first movable joint's line of the chain to `link` at q = 0 (its joint origin and axis in W).
WorkspaceAxis firstJointAxis(const Model& model, int link);

/// Samples and measures the workspace. Deterministic for a given def.
/// @throws ModelError for an invalid link, ranges that do not fit the model, samples < 1 or probes < 0, or a
/// workspace that leaves the finite numbers (a point 1e308 m out).
WorkspaceSamples sampleWorkspace(const Model& model, const WorkspaceDef& def);

}  // namespace robot
