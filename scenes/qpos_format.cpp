#include "scenes/qpos_format.h"

#include <cmath>

#include "robot/pose.h"

namespace scenes {

std::string formatQpos(const Eigen::VectorXd& q) {
  std::string s = "[";
  for (int i = 0; i < q.size(); ++i) s += (i ? ", " : "") + (std::isnan(q[i]) ? "-" : robot::formatNumber(q[i]));
  return s + "]";
}

}  // namespace scenes
