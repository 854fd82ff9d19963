// The configurations of the built-in default job (scenes/examples/toy_arm_fig2.yaml), for the tests that check the
// scene against them without reading it.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace scene_test {

/// One configuration of the job, q = (q1 rad, q2 rad, q3 m).
struct JobCase {
  Eigen::Vector3d q;
};

/// The homework's three test configurations of the core check values, then two more: its T(q) hint and a
/// configuration in the third quadrant with link3 raised.
std::vector<JobCase> toyArmJobCases();

}  // namespace scene_test
