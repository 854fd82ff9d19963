// Parsing of command-line values: joint vectors with pi expressions, and the --robot choice.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/model.h"

namespace tools {

/// A bad command-line value; the message names the argument. Exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Evaluates one number: a decimal, `pi`, `sqrtN` or `sqrt(expr)`, products and quotients of them with optional
/// implicit multiplication and a sign ("0.1pi", "pi/6", "-pi/4", "1/sqrt2", "2*pi/3"), and + or - between terms.
/// @throws UsageError naming `what` and the text.
double parseValue(const std::string& text, const std::string& what);
/// Parses a comma-separated list of values (see parseValue), e.g. "0,pi/4,0.7".
Eigen::VectorXd parseValueList(const std::string& text, const std::string& what);

/// The joint values given to --qpos for `model` (see parseValueList); none for a robot without movable joints.
/// @throws UsageError "--qpos is required: expected N joint values (NAMES)" when `text` is empty and the robot has
/// joints to set.
Eigen::VectorXd parseQpos(const std::string& text, const robot::Model& model);

/// Parses exactly three comma-separated values (a point or a vector, see parseValue).
/// @throws UsageError naming `what` if there are not three.
Eigen::Vector3d parseVector3(const std::string& text, const std::string& what);
/// The index of the link `name` of `model`, or robot::defaultTipLink when `name` is empty.
/// @throws UsageError "WHAT: no link 'NAME' in ROBOT (links: ...)".
int parseLink(const robot::Model& model, const std::string& name, const std::string& what);

/// For commands whose kinematics holds anywhere (jacobian, velocity): checks that q has one finite value per
/// degree of freedom like robot::Model::checkConfiguration, but returns a note for each value outside its joint's
/// limits instead of refusing it ("joint 'joint1': value -0.523599 is outside its limits [0, 6.28319]").
/// @throws robot::ModelError for a wrong size or a non-finite value.
std::vector<std::string> checkJointValues(const robot::Model& model, const Eigen::VectorXd& q);

/// Loads the robot named on the command line: "toy_arm" (generated URDF read back through the loader) or a
/// path to a URDF file. @throws robot::ModelError naming the file.
robot::Model loadRobot(const std::string& spec);

}  // namespace tools
