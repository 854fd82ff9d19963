// robosandbox check FILE.urdf
#include <iostream>
#include <memory>

#include "robot/urdf_loader.h"
#include "tools/commands.h"

namespace tools {

CommandAction addCheckCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("check", "Load a URDF with every check and print a summary (exit 2 if invalid)");
  cmd->add_option("file", *path, "URDF file")->required();
  return [path] {
    const robot::Model m = robot::loadUrdfFile(*path);
    std::cout << *path << ": valid\n"
              << "robot: " << m.name() << "\n"
              << "links: " << m.links().size() << " (root " << m.links()[m.rootLink()].name << ")\n"
              << "joints: " << m.joints().size() << " (" << m.dof() << " movable)\n"
              << "degrees of freedom: " << m.dof() << "\n";
    for (int qi = 0; qi < m.dof(); ++qi) {
      const robot::Joint& j = m.joints()[m.movableJoints()[qi]];
      std::cout << "  q" << qi + 1 << ": " << j.name << " (" << robot::jointTypeName(j.type);
      if (j.limited()) std::cout << ", [" << robot::formatNumber(j.lower) << ", " << robot::formatNumber(j.upper) << "]";
      std::cout << ")\n";
    }
    std::cout << "total mass: " << robot::formatNumber(m.totalMass()) << " kg\n";
    return 0;
  };
}

}  // namespace tools
