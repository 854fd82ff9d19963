// robosandbox sim [--robot toy_arm|FILE.urdf] --qpos A,B,C [--steps N] [--tolerance T] [--json]
#include <iostream>
#include <memory>

#include "robot/kinematics.h"
#include "scenes/qpos_format.h"
#include "sim/world.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/pose_output.h"
#include "tools/render_module.h"

namespace tools {

CommandAction addSimCommand(CLI::App& app) {
  struct Options {
    RobotSpec robot;
    std::string qpos;
    int steps = 480;
    int solver_iterations = sim::WorldConfig{}.solver_iterations;
    double tolerance = 1e-6;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sim", "Drive the joints to a configuration in Bullet, step, read every link back and compare with FK");
  addRobotOptions(cmd, o->robot, "toy_arm or a URDF file");
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)");
  cmd->add_option("--steps", o->steps, "Steps of 1/240 s to simulate")->capture_default_str()->transform(
      wholeNumber(1, 100000000));
  cmd->add_option("--solver-iterations", o->solver_iterations,
                  "Iterations of Bullet's constraint solver a step (joint motors and limits); long chains under "
                  "gravity hold their targets more closely with more")
      ->capture_default_str()
      ->transform(wholeNumber(1, 100000));
  cmd->add_option("--tolerance", o->tolerance, "Largest deviation from FK that passes, m and rad")
      ->capture_default_str()
      ->check(positiveNumber());
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o] {
    const robot::Model model = loadRobot(o->robot);
    const Eigen::VectorXd q = parseQpos(o->qpos, model);
    model.checkConfiguration(q);
    sim::WorldConfig config;
    config.solver_iterations = o->solver_iterations;
    config.mesh_vertices = moduleMeshReader();
    sim::World world(model, config);
    for (const std::string& w : world.warnings()) std::cerr << "warning: " << w << "\n";
    // motors carry the joints from q = 0 to the target under gravity
    world.setMotorTargets(q);
    for (int i = 0; i < o->steps; ++i)
      if (world.step() != sim::StepStatus::Ok) throw std::runtime_error("simulation diverged (non-finite state)");
    const std::vector<robot::Pose>& X_sim = world.readLinkPoses();
    const std::vector<robot::Pose> X_fk = robot::computeLinkPoses(model, q);
    double dp = 0, dr = 0;
    for (size_t i = 0; i < X_fk.size(); ++i) {
      dp = std::max(dp, robot::translationDistance(X_sim[i], X_fk[i]));
      dr = std::max(dr, robot::rotationDistance(X_sim[i], X_fk[i]));
    }
    const bool ok = dp <= o->tolerance && dr <= o->tolerance;
    if (o->json) {
      nlohmann::json j = posesJson(model, q, X_sim);
      j["steps"] = o->steps;
      j["max_position_deviation_m"] = dp;
      j["max_rotation_deviation_rad"] = dr;
      j["tolerance"] = o->tolerance;
      j["passed"] = ok;
      std::cout << j.dump(2) << "\n";
    } else {
      char line[160];
      std::snprintf(line, sizeof line, "largest deviation from the analytic poses: %.3g m, %.3g rad (tolerance %g): %s\n",
                    dp, dr, o->tolerance, ok ? "PASS" : "FAIL");
      std::cout << "Simulated " << model.name() << " for " << o->steps << " steps to qpos: " << scenes::formatQpos(q)
                << ".\n"
                << posesText(model, X_sim) << line;
    }
    return ok ? 0 : 1;
  };
}

}  // namespace tools
