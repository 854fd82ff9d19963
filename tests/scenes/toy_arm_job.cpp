#include "toy_arm_job.h"

#include <cmath>

namespace scene_test {

std::vector<JobCase> toyArmJobCases() {
  return {{{0, 0, 0}},
          {{0, 0, 0.7}},
          {{0, M_PI / 4, 0.7}},
          {{0.1 * M_PI, 0.2 * M_PI, -0.3}},
          {{1.25 * M_PI, -M_PI / 3, -0.6}}};
}

}  // namespace scene_test
