// robosandbox fk [--robot toy_arm|FILE.urdf] --qpos A,B,C [--json]
#include <iostream>
#include <memory>

#include "robot/kinematics.h"
#include "scenes/toy_arm_job.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/pose_output.h"

namespace tools {

CommandAction addFkCommand(CLI::App& app) {
  struct Options {
    std::string robot = "toy_arm";
    std::string qpos;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("fk", "Analytic forward kinematics: the world pose of every link");
  cmd->add_option("--robot", o->robot, "toy_arm or a URDF file")->capture_default_str();
  cmd->add_option("--qpos", o->qpos, "Joint values, movable joints in file order (rad or m; pi expressions)")
      ->required();
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o] {
    const robot::Model model = loadRobot(o->robot);
    const Eigen::VectorXd q = parseValueList(o->qpos, "--qpos");
    model.checkConfiguration(q);
    const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, q);
    if (o->json) {
      std::cout << posesJson(model, q, X_WL).dump(2) << "\n";
    } else {
      std::cout << "Forward kinematics of " << model.name() << " at qpos: " << scenes::formatQpos(q) << ".\n"
                << posesText(model, X_WL);
    }
    return 0;
  };
}

}  // namespace tools
