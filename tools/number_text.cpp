#include "tools/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "robot/math/pose.h"

namespace tools {

std::string formatVector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + robot::formatNumber(v[i]);
  return s + "]";
}

std::string formatMatrix(const Eigen::Ref<const Eigen::MatrixXd>& M, const std::string& indent) {
  std::vector<std::string> cells(static_cast<size_t>(M.size()));
  size_t width = 0;
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      std::string& cell = cells[static_cast<size_t>(r * M.cols() + c)];
      cell = robot::formatNumber(M(r, c));
      width = std::max(width, cell.size());
    }
  std::string s;
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    s += indent + "[";
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      const std::string& cell = cells[static_cast<size_t>(r * M.cols() + c)];
      s += (c ? ", " : "") + std::string(width - cell.size(), ' ') + cell;
    }
    s += "]\n";
  }
  return s;
}

std::string formatAngle(double radians) {
  char deg[32];
  double d = radians * 180.0 / M_PI;
  if (std::abs(d) < 0.05) d = 0.0;  // no "-0.0"
  std::snprintf(deg, sizeof deg, "%.1f", d);
  return robot::formatNumber(radians) + " rad = " + deg + " deg";
}

nlohmann::json jsonVector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json jsonMatrix(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    const Eigen::VectorXd row = M.row(r).transpose();
    rows.push_back(jsonVector(row));
  }
  return rows;
}

}  // namespace tools
