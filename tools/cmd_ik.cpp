// robosandbox ik [--robot R] [--link L] --pose X,Y,Z,QW,QX,QY,QZ [--position-only] [--seed Q] [--json]
// robosandbox ik [--robot R] [--link L] --targets POSES.csv [-o OUT.csv] [--position-only] [--seed Q]
// The joint values that put a link at a target pose, one target or a CSV of them (robot::InverseKinematics).
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "io/atomic_file.h"
#include "io/text_format.h"
#include "robot/kinematics/inverse_kinematics.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/pose_output.h"

namespace tools {
namespace {

// a target from 7 values x,y,z,qw,qx,qy,qz (m; a quaternion of any length but 0, normalized), or 3 when only the
// position counts; `what` names the value in errors
robot::Pose targetOf(const Eigen::VectorXd& v, bool position_only, const std::string& what) {
  if (!(v.size() == 7 || (position_only && v.size() == 3)))
    throw UsageError(what + ": expected X,Y,Z,QW,QX,QY,QZ" + (position_only ? " or X,Y,Z" : "") + ", got " +
                     std::to_string(v.size()) + " values");
  if (!v.allFinite()) throw UsageError(what + ": every value must be a finite number");
  robot::Pose X;
  X.p = v.head<3>();
  if (v.size() == 7) {
    const Eigen::Quaterniond quat(v[3], v[4], v[5], v[6]);
    if (!(quat.norm() > 1e-12)) throw UsageError(what + ": the quaternion QW,QX,QY,QZ is zero");
    X.R = quat.normalized().toRotationMatrix();
  }
  return X;
}

// the targets of a CSV file: one per line, X,Y,Z,QW,QX,QY,QZ (or X,Y,Z with --position-only); a first line that
// is not numbers is a header, lines starting with # and blank lines are skipped
std::vector<robot::Pose> readTargets(const std::string& path, bool position_only) {
  std::ifstream in(path);
  if (!in) throw UsageError("--targets: cannot read '" + path + "'");
  std::vector<robot::Pose> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const std::string where = path + ":" + std::to_string(number);
    Eigen::VectorXd v;
    try {
      v = parseValueList(line, where);
    } catch (const UsageError&) {
      if (out.empty() && number == 1) continue;  // a header
      throw UsageError(where + ": expected numbers separated by commas, got '" + line.substr(0, 80) + "'");
    }
    out.push_back(targetOf(v, position_only, where));
  }
  if (out.empty()) throw UsageError("--targets: '" + path + "' holds no target");
  return out;
}

nlohmann::json vectorJson(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

// one target's result as a JSON object, the keys of `ik --json`
nlohmann::json resultJson(const robot::Model& model, const robot::InverseKinematics& ik, const robot::Pose& X_target,
                          const Eigen::VectorXd& q, const robot::IkResult& r) {
  const Eigen::Quaterniond quat(X_target.R);
  return {{"robot", model.name()},
          {"link", model.links()[static_cast<std::size_t>(ik.link())].name},
          {"target", {{"position", vectorJson(X_target.p)}, {"quaternion", {quat.w(), quat.x(), quat.y(), quat.z()}}}},
          {"position_only", ik.options().position_only},
          {"converged", r.converged},
          {"qpos", vectorJson(q)},
          {"joints", movableJointNames(model)},
          {"position_error", r.position_error},
          {"rotation_error", r.rotation_error},
          {"iterations", r.iterations},
          {"attempts", r.attempts}};
}

int solveOne(const robot::Model& model, robot::InverseKinematics& ik, const robot::Pose& X_target,
             const Eigen::VectorXd& seed, bool json) {
  Eigen::VectorXd q = seed;
  const robot::IkResult r = ik.solve(X_target, q);
  const std::string& link = model.links()[static_cast<std::size_t>(ik.link())].name;
  if (json) {
    std::cout << resultJson(model, ik, X_target, q, r).dump(2) << "\n";
  } else {
    char line[240];
    std::snprintf(line, sizeof line, "position error %.3g m, rotation error %.3g rad%s (tolerance %g m, %g rad)\n",
                  r.position_error, r.rotation_error, ik.options().position_only ? " (not asked for)" : "",
                  ik.options().position_tolerance, ik.options().rotation_tolerance);
    std::cout << "Inverse kinematics of " << link << " on " << model.name() << " to "
              << (ik.options().position_only ? "position " + robot::formatQpos(X_target.p)
                                             : robot::formatPose(X_target))
              << ": " << (r.converged ? "converged" : "NOT CONVERGED") << " after " << r.iterations
              << " iterations, " << r.attempts << (r.attempts == 1 ? " attempt" : " attempts") << ".\n"
              << "qpos: " << robot::formatQpos(q) << "\n"
              << line;
  }
  return r.converged ? 0 : 1;
}

int solveTable(const robot::Model& model, robot::InverseKinematics& ik, const std::vector<robot::Pose>& targets,
               const Eigen::VectorXd& seed, const std::string& out_path, bool json) {
  std::string text;
  if (!json) {
    text = "target,converged,position_error_m,rotation_error_rad,iterations";
    for (const std::string& name : movableJointNames(model)) text += "," + name;
    text += "\n";
  }
  Eigen::VectorXd q(model.dof());
  int converged = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    q = seed;
    const robot::IkResult r = ik.solve(targets[k], q);
    converged += r.converged;
    if (json) {  // JSON Lines: one object a target, in order
      text += resultJson(model, ik, targets[k], q, r).dump() + "\n";
      continue;
    }
    text += std::to_string(k) + (r.converged ? ",true," : ",false,") + io::formatShortest(r.position_error) + "," +
            io::formatShortest(r.rotation_error) + "," + std::to_string(r.iterations);
    for (Eigen::Index i = 0; i < q.size(); ++i) text += "," + io::formatShortest(q[i]);
    text += "\n";
  }
  if (out_path.empty() || out_path == "-") {
    std::cout << text;
  } else {
    io::writeFileAtomically(out_path, text);
  }
  std::cerr << converged << " of " << targets.size() << " targets converged"
            << (out_path.empty() || out_path == "-" ? "" : "; wrote " + out_path) << "\n";
  return converged == static_cast<int>(targets.size()) ? 0 : 1;
}

}  // namespace

CommandAction addIkCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string link, pose, targets, out, seed;
    bool position_only = false, json = false;
    double tolerance = 1e-6;
    int restarts = robot::IkOptions{}.restarts;
    int iterations = robot::IkOptions{}.max_iterations;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("ik", "Inverse kinematics: the joint values that put a link at a target pose");
  addRobotOptions(cmd, o->robot);
  cmd->add_option("--link", o->link, "The link to place (default end_effector, else the deepest link)");
  auto* pose = cmd->add_option("--pose", o->pose,
                               "The target X,Y,Z,QW,QX,QY,QZ of the link frame in the robot's root frame (m; the "
                               "quaternion w first, normalized), or X,Y,Z with --position-only");
  auto* targets = cmd->add_option("--targets", o->targets,
                                  "A CSV file of targets, one X,Y,Z,QW,QX,QY,QZ a line (an optional header, # "
                                  "comments): one result row per target");
  pose->excludes(targets);
  cmd->add_option("-o,--out", o->out, "With --targets: the result CSV (default: standard output)")->needs(targets);
  cmd->add_flag("--position-only", o->position_only, "Reach the link origin's position in any orientation");
  cmd->add_option("--seed", o->seed, "Joint values to start from, movable joints in file order (default 0)");
  cmd->add_option("--tolerance", o->tolerance, "Largest position (m) and rotation (rad) error that converges")
      ->capture_default_str()
      ->check(positiveNumber());
  cmd->add_option("--restarts", o->restarts, "Random starts within the limits tried after the seed fails")
      ->capture_default_str()
      ->transform(wholeNumber(0, 100000));
  cmd->add_option("--iterations", o->iterations, "Iterations per attempt")
      ->capture_default_str()
      ->transform(wholeNumber(1, 100000));
  cmd->add_flag("--json", o->json, "Print JSON (with --targets: JSON Lines, one object a target)");
  return [o] {
    if (o->pose.empty() && o->targets.empty()) throw UsageError("ik: give --pose X,Y,Z,QW,QX,QY,QZ or --targets FILE");
    const robot::Model model = loadRobot(o->robot);
    const int link = parseLink(model, o->link, "--link");
    Eigen::VectorXd seed = Eigen::VectorXd::Zero(model.dof());
    if (!o->seed.empty()) {
      seed = parseValueList(o->seed, "--seed");
      if (seed.size() != model.dof())
        throw UsageError("--seed: expected " + std::to_string(model.dof()) + " joint values, got " +
                         std::to_string(seed.size()));
      if (!seed.allFinite()) throw UsageError("--seed: every value must be a finite number");
    }
    robot::IkOptions options;
    options.position_only = o->position_only;
    options.position_tolerance = options.rotation_tolerance = o->tolerance;
    options.restarts = o->restarts;
    options.max_iterations = o->iterations;
    robot::InverseKinematics ik(model, link, options);  // refuses floating bases with a ModelError
    if (!o->targets.empty()) return solveTable(model, ik, readTargets(o->targets, o->position_only), seed, o->out,
                                                 o->json);
    return solveOne(model, ik, targetOf(parseValueList(o->pose, "--pose"), o->position_only, "--pose"), seed,
                    o->json);
  };
}

}  // namespace tools
