// Parsing of command-line values: joint vectors with pi expressions, and the --robot choice.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "robot/model/model.h"
#include "robot/urdf/urdf_loader.h"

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

/// Where a command puts the robot's root link: --base X,Y,Z[,ROLL,PITCH,YAW] or, where allowed, auto.
struct BaseSpec {
  robot::Pose X_WR;        ///< the root link in the world (metres; roll, pitch, yaw in rad about fixed x, y, z)
  bool automatic = false;  ///< "auto": lifted so that the robot's lowest visual point touches the ground
};
/// Parses --base: "" (the origin), "X,Y,Z", "X,Y,Z,ROLL,PITCH,YAW" (see parseValue) or "auto" (the command then
/// lifts the robot onto the ground).
/// @throws UsageError "--base: expected ..., got N values".
BaseSpec parseBase(const std::string& text);
/// Every pose of X_RL (link frames relative to the root placed at the origin) moved to the root at X_WR.
void placeAtBase(const robot::Pose& X_WR, std::vector<robot::Pose>& X_RL);

/// Parses exactly three comma-separated values (a point or a vector, see parseValue).
/// @throws UsageError naming `what` if there are not three.
Eigen::Vector3d parseVector3(const std::string& text, const std::string& what);
/// The index of the link `name` of `model`, or robot::defaultTipLink when `name` is empty.
/// @throws UsageError "WHAT: no link 'NAME' in ROBOT (links: ...)".
int parseLink(const robot::Model& model, const std::string& name, const std::string& what);

/// For commands whose kinematics holds anywhere (jacobian, velocity): checks that q has one finite value per
/// degree of freedom like robot::Model::checkConfiguration, but returns a note for each value outside its joint's
/// limits instead of refusing it ("joint 'joint1': value -0.523599 is outside its limits [0, 6.28319]").
/// @throws robot::ModelError for a wrong size, a non-finite value or a floating joint's quaternion not of norm 1.
std::vector<std::string> checkJointValues(const robot::Model& model, const Eigen::VectorXd& q);

/// The robot a command works on, as its options name it.
struct RobotSpec {
  std::string robot = "toy_arm";           ///< --robot: "toy_arm" or a URDF file
  std::vector<std::string> package_paths;  ///< --package-path: folders where package:// names are looked up first
  bool strict = false;                     ///< --strict: every loader warning is an error
};

/// Parses --shard's "K/N" (1 <= K <= N). @throws UsageError "--shard: expected K/N with 1 <= K <= N, got '...'".
std::pair<int, int> parseShard(const std::string& text);

/// Adds --package-path and --strict to `cmd`, filling `spec`.
void addLoadOptions(CLI::App* cmd, RobotSpec& spec);
/// Adds --robot (described by `help`), --package-path and --strict to `cmd`, filling `spec`.
void addRobotOptions(CLI::App* cmd, RobotSpec& spec, const std::string& help = "toy_arm or a URDF file");

/// Loads the robot named on the command line: "toy_arm" (generated URDF read back through the loader) or a
/// path to a URDF file. The loader's warnings are printed on stderr, once each, as "FILE:LINE: warning: ...".
/// @throws robot::ModelError naming the file.
robot::Model loadRobot(const std::string& spec);
/// As loadRobot(spec.robot), with the package paths and strictness of `spec`; the warnings go to `warnings`
/// when given, else to stderr.
robot::Model loadRobot(const RobotSpec& spec, std::vector<robot::UrdfWarning>* warnings = nullptr);

}  // namespace tools
