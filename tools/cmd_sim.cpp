// robosandbox sim [--robot toy_arm|FILE.urdf] --qpos A,B,C [--steps N] [--solver-iterations N] [--base X,Y,Z[,R,P,Y]]
// [--floating-base] [--tolerance T] [--json]
// One drive (or, with --passive, one passive) case on the scene runner: the command builds the case, runs it and
// prints its outcome; the defaults and verdicts are the runner's (scenes/drive_expectation.h).
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <memory>

#include "mesh/mesh_file.h"
#include "robot/kinematics/kinematics.h"
#include "scenes/batch_loading.h"
#include "scenes/scene_runner.h"
#include "sim/dynamics_check.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/pose_output.h"

namespace tools {
namespace {

// Shows "step k of n" on a terminal's stderr, at most every quarter second and only for runs over a second.
class Progress {
 public:
  explicit Progress(long steps) : steps_(steps), on_(::isatty(STDERR_FILENO) == 1) {}
  ~Progress() { clear(); }
  /// Takes the line off the terminal, before anything else is printed.
  void clear() {
    if (shown_) std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }
  void at(long step) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    shown_ = true;
    std::cerr << "\rstep " << step << " of " << steps_ << std::flush;
  }

 private:
  long steps_;
  bool on_, shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_;
};

// a diverged run: one line naming what went non-finite, exit 1 (a failed comparison, not bad input)
int reportDivergence(const scenes::CaseOutcome& c) {
  std::cerr << "robosandbox: error: the simulation diverged at step " << c.steps << ": " << c.divergence
            << " left the finite numbers\n";
  return 1;
}

// sim --passive: the motors off, the robot moving from q with qvel, each step checked against the model's
// dynamics; exit 1 when the mismatch is over the tolerance
int reportPassive(const robot::Model& model, const scenes::CaseDef& c, const scenes::CaseOutcome& out, bool json) {
  const bool ok = out.passed(c.tolerance);
  const Eigen::VectorXd qvel = c.qvel.size() == model.dof() ? c.qvel : Eigen::VectorXd::Zero(model.dof());
  if (json) {
    nlohmann::json j = posesJson(model, out.final_q, out.final_X_WL);
    j["steps"] = out.steps;
    j["passive"] = true;
    j["dynamics_error"] = out.dynamics_error >= 0 ? nlohmann::json(out.dynamics_error) : nlohmann::json(nullptr);
    j["dynamics_steps"] = out.dynamics_steps;
    j["dynamics_tolerance"] = c.dynamics_tolerance;
    j["dynamics_links"] = out.dynamics_links;
    j["dynamics_first_disagreement"] = out.dynamics_first;
    j["speed_capped"] = out.speed_capped;
    j["passed"] = ok;
    std::cout << j.dump(2) << "\n";
    return ok ? 0 : 1;
  }
  char line[320];
  if (out.dynamics_steps == 0)
    std::snprintf(line, sizeof line,
                  "Bullet's joint accelerations against the model's forward dynamics: no step of %ld could be compared "
                  "(each had contact points or a joint at a limit): NOT CHECKED\n",
                  out.steps);
  else
    std::snprintf(line, sizeof line,
                  "Bullet's joint accelerations against the model's forward dynamics: largest relative mismatch %.3g "
                  "over %ld of %ld steps (tolerance %g): %s\n",
                  out.dynamics_error, out.dynamics_steps, out.steps, c.dynamics_tolerance, ok ? "PASS" : "FAIL");
  std::cout << "Simulated " << model.name() << " passively for " << out.steps << " steps from qpos: "
            << robot::formatQpos(c.q) << ", qvel: " << robot::formatQpos(qvel) << ".\n"
            << line;
  if (!out.dynamics_first.empty()) std::cout << "first disagreement: " << out.dynamics_first << "\n";
  for (const std::string& capped : out.speed_capped) std::cout << "not compared: " << capped << "\n";
  if (!out.dynamics_links.empty()) {
    std::string names;
    for (const std::string& l : out.dynamics_links) names += (names.empty() ? "'" : ", '") + l + "'";
    std::cout << "Bullet's mass properties differ from the URDF's at " << names << "\n";
  }
  return ok ? 0 : 1;
}

// sim: the drive's final poses against FK at the target, and each joint's verdict; exit 1 when they differ
int reportDrive(const robot::Model& model, const scenes::SceneDef& scene, const scenes::CaseOutcome& out,
                bool json) {
  const scenes::CaseDef& c = scene.cases.front();
  const bool floating = !scene.world.fixed_base;
  const bool ok = out.passed(c.tolerance);
  if (json) {
    nlohmann::json j = posesJson(model, c.q, out.final_X_WL);
    j["steps"] = out.steps;
    j["max_position_deviation_m"] = out.position_error;
    j["max_rotation_deviation_rad"] = out.rotation_error;
    j["tolerance"] = c.tolerance;
    if (floating) j["target_tolerance"] = c.target_tolerance;
    j["solver_iterations"] = scene.world.solver_iterations;
    // the model's inverse dynamics added to the motors
    j["feed_forward"] = scene.world.feed_forward && !floating && !(scene.world.drive == world::Drive::ComputedTorque);
    j["drive"] = (scene.world.drive == world::Drive::ComputedTorque) ? "computed_torque" : "motors";
    j["passed"] = ok;
    j["joint_report"] = nlohmann::json::array();
    for (int qi = 0; qi < model.dof(); ++qi) {
      const scenes::JointVerdict& v = out.joints[static_cast<std::size_t>(qi)];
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
    return ok ? 0 : 1;
  }
  std::cout << "Simulated " << model.name() << " for " << out.steps << " steps to qpos: " << robot::formatQpos(c.q)
            << ".\n"
            << posesText(model, out.final_X_WL);
  for (int qi = 0; qi < model.dof(); ++qi) {
    const scenes::JointVerdict& v = out.joints[static_cast<std::size_t>(qi)];
    if (v.settled) continue;
    char row[320];
    std::snprintf(row, sizeof row, "joint %s: %.3g from its target, not settled: %s\n",
                  model.joints()[model.movableJoints()[qi]].name.c_str(), v.error, v.why.c_str());
    std::cout << row;
  }
  if (floating)
    std::cout << "joints' largest distance from the target: " << robot::formatShort(out.target_error)
              << " (target tolerance " << robot::formatNumber(c.target_tolerance)
              << "; the links are compared at the simulated joint values)\n";
  char line[160];
  std::snprintf(line, sizeof line, "largest deviation from the analytic poses: %.3g m, %.3g rad (tolerance %g): %s\n",
                out.position_error, out.rotation_error, c.tolerance, ok ? "PASS" : "FAIL");
  std::cout << line;
  return ok ? 0 : 1;
}

}  // namespace

CommandAction addSimCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string qpos;
    int steps = 0;  // 0: the runner's default (scenes::defaultDriveSteps; a passive case 2 s)
    int solver_iterations = 0;  // 0: the runner's default (sim::defaultSolverIterations)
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
                  "least 480; with --passive 480)")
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
                "accelerations are compared with the model's forward dynamics (default 480 steps)");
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
    scenes::CaseDef c;
    c.name = "sim";
    c.mode = o->passive ? scenes::CaseMode::Passive : scenes::CaseMode::Drive;
    c.q = parseQpos(o->qpos, loaded);
    loaded.checkConfiguration(c.q);
    if (!o->qvel.empty()) {
      if (!o->passive) throw UsageError("--qvel: only with --passive (a drive starts at rest)");
      c.qvel = parseValueList(o->qvel, "--qvel");
      if (c.qvel.size() != loaded.dof())
        throw UsageError("--qvel: expected " + std::to_string(loaded.dof()) + " joint velocities, got " +
                         std::to_string(c.qvel.size()));
    }
    c.length_given = o->steps > 0;
    if (c.length_given) c.steps = o->steps;
    c.tolerance = o->tolerance;
    c.dynamics_tolerance = o->dynamics_tolerance;
    c.check = !o->passive;
    scenes::SceneDef scene;
    scene.name = "sim";
    scene.source = "<command line>";
    scene.robot = o->robot.robot;
    scene.X_WR = base.X_WR;
    scene.base_auto = base.automatic;
    scene.world.fixed_base = !o->floating;
    scene.world.ground.enabled = o->floating;
    scene.world.solver_iterations = o->solver_iterations;
    scene.world.drive = o->drive == "computed_torque" ? world::Drive::ComputedTorque : world::Drive::Motors;
    scene.output.joint_states = false;
    scene.output.analytic = false;
    scene.cases.push_back(c);
    const robot::Model model = scenes::prepareRun(scene, loaded, &mesh::readMeshVertices);
    for (const std::string& w : scene.robot_warnings) std::cerr << "warning: " << w << "\n";
    const scenes::CaseDef& ready = scene.cases.front();
    if (o->passive && !sim::DynamicsCheck(model, scenes::worldConfigOf(scene)).applies())
      throw UsageError("--passive: the dynamics check takes a robot without mimic joints");
    if (!o->passive && !ready.length_given && ready.drive_time > scenes::kMaxDefaultDriveTime)
      std::cerr << "note: the joints need about " << robot::formatShort(ready.drive_time)
                << " s to arrive; the default run is " << robot::formatNumber(scenes::kMaxDefaultDriveTime) << " s ("
                << ready.steps << " steps): --steps N runs longer\n";
    Progress progress(ready.steps);
    scenes::RunControl control;
    control.progress = [&progress](long steps) { progress.at(steps); };
    scenes::PoseLog log;
    const scenes::SceneOutcome outcome = scenes::runScene(scene, model, log, control);
    progress.clear();
    const scenes::CaseOutcome& out = outcome.cases.front();
    for (const std::string& w : out.sim_warnings) std::cerr << "warning: " << w << "\n";
    if (out.diverged) return reportDivergence(out);
    return o->passive ? reportPassive(model, ready, out, o->json) : reportDrive(model, scene, out, o->json);
  };
}

}  // namespace tools
