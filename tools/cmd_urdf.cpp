// robosandbox urdf toy_arm [-o FILE]
#include <iostream>
#include <memory>

#include "robot/builtin/builtin_robots.h"
#include "io/atomic_file.h"
#include "tools/cli_checks.h"
#include "tools/cli_values.h"
#include "tools/commands.h"

namespace tools {

CommandAction addUrdfCommand(CLI::App& app) {
  struct Options {
    std::string robot;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("urdf", "Write the generated URDF of a built-in robot");
  cmd->add_option("robot", o->robot, "Built-in robot: " + robot::builtinRobotNames())->required();
  cmd->add_option("-o,--output", o->out, "Write to FILE instead of standard output")->check(nonEmpty("a file name"));
  return [o] {
    const robot::BuiltinRobot* builtin = robot::findBuiltinRobot(o->robot);
    if (!builtin)
      throw UsageError("urdf: unknown built-in robot '" + o->robot + "' (known: " + robot::builtinRobotNames() + ")");
    const std::string& text = robot::builtinRobotUrdf(*builtin);
    if (o->out.empty()) {
      std::cout << text;
    } else {
      io::writeFileAtomically(o->out, text);
      std::cout << "wrote " << o->out << "\n";
    }
    return 0;
  };
}

}  // namespace tools
