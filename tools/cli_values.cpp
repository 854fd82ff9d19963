#include "tools/cli_values.h"

#include <cstdio>
#include <iostream>

#include "robot/kinematics/kinematic_chain.h"
#include "robot/builtin/builtin_robots.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"
#include "io/shard_spec.h"
#include "io/value_expression.h"

namespace tools {

double parseValue(const std::string& text, const std::string& what) {
  try {
    return io::evaluateValueExpression(text);
  } catch (const io::ExpressionError& e) {
    const std::string shown = text.size() <= 60 ? text : text.substr(0, 57) + "...";
    throw UsageError(what + ": cannot read '" + shown + "' as a number: " + e.what());
  }
}

Eigen::VectorXd parseValueList(const std::string& text, const std::string& what) {
  std::vector<double> values;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    values.push_back(parseValue(item, what + " value " + std::to_string(values.size() + 1)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

Eigen::VectorXd parseQpos(const std::string& text, const robot::Model& model) {
  if (!text.empty()) return parseValueList(text, "--qpos");
  if (model.dof() == 0) return Eigen::VectorXd(0);
  std::string names;
  for (int qi = 0; qi < model.dof(); ++qi) names += (names.empty() ? "" : ", ") + model.qName(qi);
  throw UsageError("--qpos is required: expected " + std::to_string(model.dof()) + " joint values (" + names + ")");
}

Eigen::Vector3d parseVector3(const std::string& text, const std::string& what) {
  const Eigen::VectorXd v = parseValueList(text, what);
  if (v.size() != 3) throw UsageError(what + ": expected 3 values (x, y, z), got " + std::to_string(v.size()));
  return v;
}

int parseLink(const robot::Model& model, const std::string& name, const std::string& what) {
  if (name.empty()) return robot::defaultTipLink(model);
  try {
    return robot::requireLink(model, name);
  } catch (const robot::ModelError& e) {
    throw UsageError(what + ": " + e.what());
  }
}

std::vector<std::string> checkJointValues(const robot::Model& model, const Eigen::VectorXd& q) {
  std::vector<std::string> notes;
  try {
    model.checkConfiguration(q);
  } catch (const robot::ModelError& e) {
    if (q.size() != model.dof() || !q.allFinite()) throw;
    model.checkQuaternions(q);  // a floating joint's quaternion must be a unit one anywhere
    // every value is finite: only limits were broken; name each joint out of its range
    Eigen::VectorXd others = model.neutralConfiguration();
    for (int ji : model.movableJoints()) {
      const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
      if (j.limited()) others[j.q_index] = j.lower;
    }
    for (int ji : model.movableJoints()) {
      const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
      Eigen::VectorXd one = others;
      one.segment(j.q_index, j.nq()) = q.segment(j.q_index, j.nq());
      try {
        model.checkConfiguration(one);
      } catch (const robot::ModelError& bad) {
        notes.push_back(bad.what());
      }
    }
  }
  return notes;
}

BaseSpec parseBase(const std::string& text) {
  BaseSpec b;
  if (text.empty()) return b;
  if (text == "auto") {
    b.automatic = true;
    return b;
  }
  const Eigen::VectorXd v = parseValueList(text, "--base");
  if (v.size() != 3 && v.size() != 6)
    throw UsageError("--base: expected X,Y,Z or X,Y,Z,ROLL,PITCH,YAW or auto, got " + std::to_string(v.size()) +
                     " values");
  const Eigen::Vector3d rpy = v.size() == 6 ? Eigen::Vector3d(v.tail<3>()) : Eigen::Vector3d::Zero();
  b.X_WR = robot::Pose::fromRpy(rpy, v.head<3>());
  return b;
}

void placeAtBase(const robot::Pose& X_WR, std::vector<robot::Pose>& X_RL) {
  for (robot::Pose& X : X_RL) X = X_WR * X;
}

void addRobotOptions(CLI::App* cmd, RobotSpec& spec, const std::string& help) {
  cmd->add_option("--robot", spec.robot, help)->capture_default_str();
  addLoadOptions(cmd, spec);
}

void addLoadOptions(CLI::App* cmd, RobotSpec& spec) {
  cmd->add_option("--package-path", spec.package_paths,
                  "A folder where package:// names are looked up first (a package, or a folder of packages); "
                  "repeatable, searched before ROS_PACKAGE_PATH and AMENT_PREFIX_PATH")
      ->type_name("DIR")
      ->allow_extra_args(false);
  cmd->add_flag("--strict", spec.strict, "Refuse the robot on any loader warning (plain, complete URDF only)");
}

robot::Model loadRobot(const std::string& spec) {
  RobotSpec s;
  s.robot = spec;
  return loadRobot(s);
}

robot::Model loadRobot(const RobotSpec& spec, std::vector<robot::UrdfWarning>* warnings) {
  if (const robot::BuiltinRobot* builtin = robot::findBuiltinRobot(spec.robot)) return robot::builtinRobotModel(*builtin);
  robot::UrdfLoadOptions options;
  options.strict = spec.strict;
  options.packages.package_paths = spec.package_paths;
  std::vector<robot::UrdfWarning> found;
  robot::Model model = robot::loadUrdfFile(spec.robot, options, &found);
  if (warnings) {
    warnings->insert(warnings->end(), found.begin(), found.end());
  } else {
    for (const robot::UrdfWarning& w : found) std::cerr << robot::formatWarning(spec.robot, w) << "\n";
  }
  return model;
}

std::pair<int, int> parseShard(const std::string& text) {
  const std::optional<io::ShardSpec> s = io::parseShardSpec(text);
  if (!s) throw UsageError("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
  return {s->k, s->n};
}

}  // namespace tools
