// Parsing of command-line values: joint vectors with pi expressions, and the --robot choice.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "robot/model.h"

namespace tools {

/// A bad command-line value; the message names the argument. Exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Evaluates one number: a decimal, `pi`, `sqrtN`, products and quotients of them with optional implicit
/// multiplication and a sign ("0.1pi", "pi/6", "-pi/4", "1/sqrt2", "2*pi/3"), and + or - between terms.
/// @throws UsageError naming `what` and the text.
double parseValue(const std::string& text, const std::string& what);
/// Parses a comma-separated list of values (see parseValue), e.g. "0,pi/4,0.7".
Eigen::VectorXd parseValueList(const std::string& text, const std::string& what);

/// Loads the robot named on the command line: "toy_arm" (generated URDF read back through the loader) or a
/// path to a URDF file. @throws robot::ModelError naming the file.
robot::Model loadRobot(const std::string& spec);

}  // namespace tools
