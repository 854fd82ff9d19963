// The built-in default job: the homework's test configurations of the toy arm, simulated in Bullet and checked
// against the analytic model (generic forward kinematics and the closed-form T(q)).
#pragma once

#include <string>
#include <vector>

#include "robot/model.h"
#include "scenes/qpos_format.h"
#include "sim/world.h"

namespace scenes {

/// One configuration of the job, q = (q1 rad, q2 rad, q3 m).
struct JobCase {
  Eigen::Vector3d q;
};

/// The homework's three test configurations of the core check values, then two more: its T(q) hint and a
/// configuration in the third quadrant with link3 raised.
std::vector<JobCase> toyArmJobCases();

/// One link of one case: the simulated pose against the analytic ones.
struct LinkCheck {
  std::string link;
  robot::Pose simulated;     ///< read back from Bullet, X_WL
  robot::Pose analytic;      ///< generic forward kinematics of the loaded model, X_WL
  robot::Pose closed_form;   ///< the toy arm's hand-written T(q) family, X_WL
  double position_error = 0; ///< m, largest of sim-vs-FK, sim-vs-closed-form, FK-vs-closed-form
  double rotation_error = 0; ///< rad, likewise
};

/// The outcome of one case.
struct CaseResult {
  Eigen::Vector3d q;
  sim::DriveResult drive;
  std::vector<LinkCheck> links;  ///< the seven links of kToyArmFigureLinks, in that order
};

/// The outcome of the whole job.
struct JobResult {
  std::vector<CaseResult> cases;
  double max_position_error = 0;  ///< m
  double max_rotation_error = 0;  ///< rad
  double tolerance = 0;           ///< m and rad
  bool passed() const { return max_position_error <= tolerance && max_rotation_error <= tolerance; }
};

/// Runs every case on `model` (the toy arm as loaded from its URDF): a fresh world per case, the joints driven
/// from q = 0 to the case's q by the motors under gravity for `settle_time` seconds, then every link compared.
JobResult runToyArmJob(const robot::Model& model, const std::vector<JobCase>& cases, double tolerance = 1e-6,
                       double settle_time = 2.0, const sim::WorldConfig& config = {});

/// The Fig. 2 print of one case: "Test with qpos: [..]." and one "Link NAME's pose is: Pose(..)." line per link.
std::string formatFigureBlock(const CaseResult& c);

/// The pose log as CSV with a header: case, q1, q2, q3, link, x, y, z, qw, qx, qy, qz (simulated), the analytic
/// pose in the same columns prefixed "fk_", position_error_m, rotation_error_rad. Full double precision.
std::string poseLogCsv(const JobResult& r);
/// The same rows as JSON Lines.
std::string poseLogJsonl(const JobResult& r);

}  // namespace scenes
