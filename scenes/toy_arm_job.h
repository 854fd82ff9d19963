// The configurations of the built-in default job (scenes/toy_arm_fig2.yaml), for code and tests that need them
// without reading the scene.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace scenes {

/// One configuration of the job, q = (q1 rad, q2 rad, q3 m).
struct JobCase {
  Eigen::Vector3d q;
};

/// The homework's three test configurations of the core check values, then two more: its T(q) hint and a
/// configuration in the third quadrant with link3 raised.
std::vector<JobCase> toyArmJobCases();

}  // namespace scenes
