// How joint vectors print in the sandbox's human-readable output.
#pragma once

#include <Eigen/Core>
#include <string>

namespace scenes {

/// A joint vector as "[a, b, c]": six significant digits, magnitudes below 1e-9 printed as 0 (robot::formatNumber),
/// NaN (no position target) as "-".
std::string formatQpos(const Eigen::VectorXd& q);

}  // namespace scenes
