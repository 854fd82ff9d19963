// Printed and JSON forms of vectors and matrices shared by the kinematics subcommands (so3, jacobian, velocity,
// workspace): six significant digits in text (robot::formatNumber), full double precision in JSON.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

namespace tools {

/// `[a, b, c]` with robot::formatNumber for each value.
std::string formatVector(const Eigen::Ref<const Eigen::VectorXd>& v);
/// One `[a, b, c]` row per line, each prefixed by `indent`, columns padded to a common width.
std::string formatMatrix(const Eigen::Ref<const Eigen::MatrixXd>& M, const std::string& indent = "  ");
/// An angle as `R rad = D deg`, the degrees to a tenth.
std::string formatAngle(double radians);
/// A JSON array of the values, full precision.
nlohmann::json jsonVector(const Eigen::Ref<const Eigen::VectorXd>& v);
/// A JSON array of rows (row-major), full precision.
nlohmann::json jsonMatrix(const Eigen::Ref<const Eigen::MatrixXd>& M);

}  // namespace tools
