// robosandbox sim [--robot toy_arm|FILE.urdf] --qpos A,B,C [--steps N] [--solver-iterations N] [--base X,Y,Z[,R,P,Y]]
// [--floating-base] [--tolerance T] [--json]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "mesh/mesh_file.h"
#include "robot/dynamics/dynamics.h"
#include "robot/kinematics/kinematics.h"
#include "scenes/scene_def.h"
#include "sim/dynamics_check.h"
#include "sim/hull_solid.h"
#include "sim/world.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/pose_output.h"

namespace tools {
namespace {

constexpr double kSettleTime = 1.0;      // s beyond the slowest joint's travel
constexpr double kMaxDefaultTime = 60.0;  // s: the longest drive the default step count simulates
// rad or m: how far a floating base's joints may end from their targets (scenes' target_tolerance default)
constexpr double kFloatingTargetTolerance = scenes::CaseDef::kFloatingTargetTolerance;

// The time, s, for joint qi to travel from 0 to q[qi] and stop: at its velocity limit (Bullet's speed cap for an
// unlimited joint), and accelerating and braking
// with the half of its effort that the motors spend on motion (sim::World keeps the rest for gravity and braking),
// less what holding the target against gravity takes, over the joint's own inertia at the target (M_ii).
double travelTime(const robot::Joint& j, double distance, double inertia, double gravity, double default_effort,
                  double speed_cap) {
  const double v = j.velocity > 0 ? std::min(j.velocity, speed_cap) : speed_cap;
  const double spare = 0.5 * (j.effort > 0 ? j.effort : default_effort) - std::abs(gravity);
  const double a = spare > 0 && inertia > 0 ? spare / inertia : std::numeric_limits<double>::infinity();
  if (std::isinf(a)) return std::isinf(v) ? 0.0 : distance / v;
  if (std::isinf(v) || distance < v * v / a) return 2.0 * std::sqrt(distance / a);  // never at full speed
  return distance / v + v / a;
}

// Steps long enough for every joint to travel from 0 to its target (travelTime) plus kSettleTime, at least 2 s and
// at most kMaxDefaultTime (`capped` tells it was cut there, and `needed` how long the joints would take).
int defaultSteps(const robot::Model& model, const Eigen::VectorXd& q, const sim::WorldConfig& config,
                 double speed_cap, bool& capped, double& needed) {
  robot::DynamicsData data(model);
  data.gravity_W = config.gravity;
  data.X_WR = config.X_WR;
  const Eigen::MatrixXd& M = robot::massMatrix(model, data, q);
  const Eigen::VectorXd& g = robot::gravityTorques(model, data, q);
  double travel = 0;
  for (int qi = 0; qi < model.dof(); ++qi)
    travel = std::max(travel, travelTime(model.joints()[model.movableJoints()[qi]], std::abs(q[qi]), M(qi, qi),
                                         g[qi], config.default_effort, speed_cap));
  needed = travel + kSettleTime;
  capped = needed > kMaxDefaultTime;
  return std::max(480, static_cast<int>(std::ceil(std::min(needed, kMaxDefaultTime) / config.timestep)));
}

// Shows "step k of n" on a terminal's stderr, at most every quarter second and only for runs over a second.
class Progress {
 public:
  explicit Progress(int steps) : steps_(steps), on_(::isatty(STDERR_FILENO) == 1) {}
  ~Progress() { clear(); }
  /// Takes the line off the terminal, before anything else is printed.
  void clear() {
    if (shown_) std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }
  void at(int step) {
    if (!on_ || (step & 255) != 0) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    shown_ = true;
    std::cerr << "\rstep " << step << " of " << steps_ << std::flush;
  }

 private:
  int steps_;
  bool on_, shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_;
};

// 50 solver iterations per movable joint on the longest chain from the root, from 50 to 1000: with 50 in all, a
// 7-joint arm under gravity keeps a steady error of 1e-6 to 1e-5 (the panda 9.8e-7 m, 2.9e-6 rad at one pose)
int defaultSolverIterations(const robot::Model& model) {
  std::vector<int> depth(model.links().size(), 0);
  int deepest = 0;
  for (int ji : model.traversal()) {
    const robot::Joint& j = model.joints()[ji];
    depth[j.child_link] = depth[j.parent_link] + (j.movable() ? 1 : 0);
    deepest = std::max(deepest, depth[j.child_link]);
  }
  return std::clamp(50 * deepest, 50, 1000);
}

// One joint at the end of the drive.
struct JointVerdict {
  double target = 0, final = 0, error = 0, speed = 0;
  bool settled = false;
  std::string why;  // when not settled
};

JointVerdict judge(const robot::Model& model, const sim::World& world, int qi, double target, double final,
                   double speed, double tolerance, double duration, double needed) {
  JointVerdict v{target, final, std::abs(final - target), speed, false, ""};
  v.settled = v.error <= tolerance && speed <= tolerance;
  if (v.settled) return v;
  const robot::Joint& j = model.joints()[model.movableJoints()[qi]];
  char why[200];
  if (needed > duration)
    std::snprintf(why, sizeof why, "the %.3g s run is shorter than the about %.3g s the joints need (--steps N)",
                  duration, needed);
  else if (j.velocity > 0 && std::abs(target) / j.velocity > duration)
    std::snprintf(why, sizeof why, "velocity limit: %g %s at %g a second needs %.3g s, more than the %.3g s run",
                  std::abs(target), j.type == robot::JointType::Prismatic ? "m" : "rad", j.velocity,
                  std::abs(target) / j.velocity, duration);
  else if (world.motorLoad(qi) >= 0.999)
    std::snprintf(why, sizeof why, "effort limit: the motor gives all of its %g %s and cannot hold the target",
                  j.effort > 0 ? j.effort : sim::WorldConfig{}.default_effort,
                  j.type == robot::JointType::Prismatic ? "N" : "N m");
  else if (speed <= tolerance)
    std::snprintf(why, sizeof why, "solver not converged: a steady error of %.3g (try more --solver-iterations)",
                  v.error);
  else
    std::snprintf(why, sizeof why, "still moving at %.3g a second", speed);
  v.why = why;
  return v;
}

}  // namespace

namespace {

// a diverged run: one line naming what went non-finite, exit 1 (a failed comparison, not bad input)
int reportDivergence(const sim::World& world, int steps) {
  std::cerr << "robosandbox: error: the simulation diverged at step " << steps << ": " << world.divergence()
            << " left the finite numbers\n";
  return 1;
}

// sim --passive: the motors off, the robot moving from q with qvel, each step checked against the model's
// dynamics; exit 1 when the mismatch is over the tolerance
template <typename Options>
int runPassive(const robot::Model& model, const Eigen::VectorXd& q, sim::WorldConfig config, const Options& o) {
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(model.dof());
  if (!o.qvel.empty()) {
    qvel = parseValueList(o.qvel, "--qvel");
    if (qvel.size() != model.dof())
      throw UsageError("--qvel: expected " + std::to_string(model.dof()) + " joint velocities, got " +
                       std::to_string(qvel.size()));
  }
  config.joint_motors = false;
  sim::World world(model, config);
  for (const std::string& w : world.warnings()) std::cerr << "warning: " << w << "\n";
  world.setConfiguration(q);
  world.setJointVelocities(qvel);
  sim::DynamicsCheck check(model, config);
  check.setTolerance(o.dynamics_tolerance);
  if (!check.applies())
    throw UsageError("--passive: the dynamics check takes a robot without mimic joints");
  const int steps = o.steps > 0 ? o.steps : 240;
  for (int i = 0; i < steps; ++i) {
    check.before(world);
    if (world.step() != sim::StepStatus::Ok) return reportDivergence(world, i + 1);
    check.after(world);
  }
  const bool ok = check.error() <= o.dynamics_tolerance;  // -1 when no step could be compared
  const std::vector<std::string> suspects = ok ? std::vector<std::string>{} : check.suspects(world);
  if (o.json) {
    nlohmann::json j = posesJson(model, world.jointPositions(), world.readLinkPoses());
    j["steps"] = steps;
    j["passive"] = true;
    j["dynamics_error"] = check.error() >= 0 ? nlohmann::json(check.error()) : nlohmann::json(nullptr);
    j["dynamics_steps"] = check.steps();
    j["dynamics_tolerance"] = o.dynamics_tolerance;
    j["dynamics_links"] = suspects;
    j["dynamics_first_disagreement"] = check.firstDisagreement();
    j["speed_capped"] = check.speedCapped();
    j["passed"] = ok;
    std::cout << j.dump(2) << "\n";
    return ok ? 0 : 1;
  }
  char line[320];
  if (check.steps() == 0)
    std::snprintf(line, sizeof line,
                  "Bullet's joint accelerations against the model's forward dynamics: no step of %d could be compared "
                  "(each had contact points or a joint at a limit): NOT CHECKED\n",
                  steps);
  else
    std::snprintf(line, sizeof line,
                  "Bullet's joint accelerations against the model's forward dynamics: largest relative mismatch %.3g "
                  "over %ld of %d steps (tolerance %g): %s\n",
                  check.error(), check.steps(), steps, o.dynamics_tolerance, ok ? "PASS" : "FAIL");
  std::cout << "Simulated " << model.name() << " passively for " << steps << " steps from qpos: "
            << robot::formatQpos(q) << ", qvel: " << robot::formatQpos(qvel) << ".\n"
            << line;
  if (!check.firstDisagreement().empty()) std::cout << "first disagreement: " << check.firstDisagreement() << "\n";
  for (const std::string& c : check.speedCapped()) std::cout << "not compared: " << c << "\n";
  if (!suspects.empty()) {
    std::string names;
    for (const std::string& l : suspects) names += (names.empty() ? "'" : ", '") + l + "'";
    std::cout << "Bullet's mass properties differ from the URDF's at " << names << "\n";
  }
  return ok ? 0 : 1;
}

}  // namespace

CommandAction addSimCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string qpos;
    int steps = 0;  // 0: long enough for the slowest joint (defaultSteps)
    int solver_iterations = 0;  // 0: scaled with the longest chain (defaultSolverIterations)
    std::string base;
    bool floating = false;
    std::string drive = "motors";
    double tolerance = 1e-6;
    bool passive = false;
    std::string qvel;
    double dynamics_tolerance = 1e-6;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sim", "Drive the joints to a configuration in Bullet, step, read every link back and compare with FK");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file");
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)");
  cmd->add_option("--steps", o->steps,
                  "Steps of 1/240 s to simulate (default: every joint's travel at its velocity limit plus 1 s, at "
                  "least 480)")
      ->transform(wholeNumber(1, 100000000));
  cmd->add_option("--solver-iterations", o->solver_iterations,
                  "Iterations of Bullet's constraint solver a step (joint motors and limits; default: 50 per "
                  "movable joint on the longest chain, 50 to 1000): long chains under gravity hold their targets "
                  "more closely with more")
      ->transform(wholeNumber(1, 100000));
  cmd->add_option("--base", o->base,
                  "The root link in the world: X,Y,Z[,ROLL,PITCH,YAW] (m, rad; default origin), or auto: lifted so "
                  "that the lowest collision point at q = 0 touches z = 0");
  cmd->add_option("--drive", o->drive,
                  "How the joints are driven: motors (Bullet's joint motors with the model's feed-forward torques) "
                  "or computed_torque (the model's inverse dynamics on a PD law, no motor constraints; fixed bases "
                  "without mimic joints)")
      ->capture_default_str()
      ->check(CLI::IsMember({"motors", "computed_torque"}));
  cmd->add_flag("--floating-base", o->floating,
                "The root link is a free body (starting at --base) on a ground plane at z = 0, not welded");
  cmd->add_option("--tolerance", o->tolerance, "Largest deviation from FK that passes, m and rad")
      ->capture_default_str()
      ->check(positiveNumber());
  cmd->add_flag("--passive", o->passive,
                "Motors off: the robot moves under gravity from --qpos with --qvel, and every step's joint "
                "accelerations are compared with the model's forward dynamics (default 240 steps)");
  cmd->add_option("--qvel", o->qvel, "With --passive: initial joint velocities (rad/s or m/s; default 0)");
  cmd->add_option("--dynamics-tolerance", o->dynamics_tolerance,
                  "With --passive: the largest relative mismatch of the dynamics that passes")
      ->capture_default_str()
      ->check(positiveNumber());
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o] {
    const BaseSpec base = parseBase(o->base);
    const robot::Model loaded = loadRobot(o->robot);
    loaded.requireOneValuePerJoint("sim");
    const Eigen::VectorXd q = parseQpos(o->qpos, loaded);
    loaded.checkConfiguration(q);
    std::vector<std::string> assumed;  // inertials of kinematics-only links
    const robot::Model model = sim::withSimulatedInertials(loaded, &mesh::readMeshVertices, assumed, o->floating);
    for (const std::string& w : assumed) std::cerr << "warning: " << w << "\n";
    sim::WorldConfig config;
    config.solver_iterations = o->solver_iterations > 0 ? o->solver_iterations : defaultSolverIterations(model);
    config.X_WR = base.X_WR;
    config.fixed_base = !o->floating;
    if (o->drive == "computed_torque") config.drive = sim::WorldConfig::Drive::ComputedTorque;
    config.ground.enabled = o->floating;
    if (base.automatic) config.X_WR = sim::liftOntoGround(model, config);
    if (o->passive) return runPassive(model, q, config, *o);
    if (!o->qvel.empty()) throw UsageError("--qvel: only with --passive (a drive starts at rest)");
    sim::World world(model, config);
    for (const std::string& w : world.warnings()) std::cerr << "warning: " << w << "\n";
    bool capped = false;
    double needed = 0;
    const int steps = o->steps > 0 ? o->steps : defaultSteps(model, q, config, world.speedCap(), capped, needed);
    if (capped)
      std::cerr << "note: the joints need about " << robot::formatShort(needed) << " s to arrive; the default run is "
                << robot::formatNumber(kMaxDefaultTime) << " s (" << steps << " steps): --steps N runs longer\n";
    // motors carry the joints from q = 0 to the target under gravity
    world.setMotorTargets(q);
    Progress progress(steps);
    for (int i = 0; i < steps; ++i) {
      if (world.step() != sim::StepStatus::Ok) {
        progress.clear();
        return reportDivergence(world, i + 1);
      }
      progress.at(i + 1);
    }
    const std::vector<robot::Pose>& X_sim = world.readLinkPoses();
    const Eigen::VectorXd q_end = world.jointPositions(), qdot_end = world.jointVelocities();
    // a floating base stands on its joints, which carry its weight off their targets: its links are compared at
    // the simulated q, where it ended up, and the joints' distance to the target has its own tolerance
    std::vector<robot::Pose> X_fk = robot::computeLinkPoses(model, o->floating ? q_end : q);
    placeAtBase(world.basePose(), X_fk);
    double dp = 0, dr = 0;
    for (size_t i = 0; i < X_fk.size(); ++i) {
      dp = std::max(dp, robot::translationDistance(X_sim[i], X_fk[i]));
      dr = std::max(dr, robot::rotationDistance(X_sim[i], X_fk[i]));
    }
    const double joint_tolerance = o->floating ? kFloatingTargetTolerance : o->tolerance;
    std::vector<JointVerdict> verdicts;
    bool arrived = true;
    for (int qi = 0; qi < model.dof(); ++qi) {
      verdicts.push_back(judge(model, world, qi, q[qi], q_end[qi], std::abs(qdot_end[qi]), joint_tolerance,
                               steps * config.timestep, needed));
      arrived = arrived && verdicts.back().settled;
    }
    const bool ok = dp <= o->tolerance && dr <= o->tolerance && (!o->floating || arrived);
    if (o->json) {
      nlohmann::json j = posesJson(model, q, X_sim);
      j["steps"] = steps;
      j["max_position_deviation_m"] = dp;
      j["max_rotation_deviation_rad"] = dr;
      j["tolerance"] = o->tolerance;
      if (o->floating) j["target_tolerance"] = kFloatingTargetTolerance;
      j["solver_iterations"] = config.solver_iterations;
      // the model's inverse dynamics added to the motors
      j["feed_forward"] = config.feed_forward && config.fixed_base && o->drive == "motors";
      j["drive"] = o->drive;
      j["passed"] = ok;
      j["joint_report"] = nlohmann::json::array();
      for (int qi = 0; qi < model.dof(); ++qi) {
        const JointVerdict& v = verdicts[qi];
        nlohmann::json r = {{"joint", model.joints()[model.movableJoints()[qi]].name},
                            {"target", v.target},
                            {"final", v.final},
                            {"error", v.error},
                            {"speed", v.speed},
                            {"settled", v.settled}};
        if (!v.settled) r["why"] = v.why;
        j["joint_report"].push_back(r);
      }
      std::cout << j.dump(2) << "\n";
    } else {
      char line[160];
      std::snprintf(line, sizeof line, "largest deviation from the analytic poses: %.3g m, %.3g rad (tolerance %g): %s\n",
                    dp, dr, o->tolerance, ok ? "PASS" : "FAIL");
      std::cout << "Simulated " << model.name() << " for " << steps << " steps to qpos: " << robot::formatQpos(q)
                << ".\n"
                << posesText(model, X_sim);
      for (int qi = 0; qi < model.dof(); ++qi) {
        const JointVerdict& v = verdicts[qi];
        if (v.settled) continue;
        char row[320];
        std::snprintf(row, sizeof row, "joint %s: %.3g from its target, not settled: %s\n",
                      model.joints()[model.movableJoints()[qi]].name.c_str(), v.error, v.why.c_str());
        std::cout << row;
      }
      if (o->floating) {
        double farthest = 0;
        for (const JointVerdict& v : verdicts) farthest = std::max(farthest, v.error);
        std::cout << "joints' largest distance from the target: " << robot::formatShort(farthest)
                  << " (target tolerance " << robot::formatNumber(kFloatingTargetTolerance)
                  << "; the links are compared at the simulated joint values)\n";
      }
      std::cout << line;
    }
    return ok ? 0 : 1;
  };
}

}  // namespace tools
