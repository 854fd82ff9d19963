// robosandbox check FILE.urdf
#include <filesystem>
#include <iostream>
#include <memory>

#include "robot/urdf_loader.h"
#include "sim/render/render_error.h"
#include "tools/commands.h"
#include "tools/render_module.h"

namespace tools {

CommandAction addCheckCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("check", "Load a URDF with every check and print a summary (exit 2 if invalid)");
  cmd->add_option("file", *path, "URDF file")->required();
  return [path] {
    const robot::Model m = robot::loadUrdfFile(*path);
    // the mesh files too, read as the renderer reads them (through the drawing module, only when there are any)
    int meshes = 0;
    for (const robot::Link& l : m.links())
      for (const auto* shapes : {&l.visuals, &l.collisions})
        for (const robot::Shape& s : *shapes) meshes += s.geometry.type == robot::GeometryType::Mesh;
    std::string unchecked;  // why the meshes could not be checked: the module is not there
    if (meshes > 0) {
      const RenderModule* module = nullptr;
      try {
        module = &renderModule();
      } catch (const sim::render::RenderError& e) {
        unchecked = e.what();
      }
      try {
        if (module) module->check_meshes(m, std::filesystem::absolute(*path).parent_path().string());
      } catch (const sim::render::RenderError& e) {
        throw sim::render::RenderError(*path + ": " + e.what());
      }
    }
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
    if (meshes > 0 && unchecked.empty())
      std::cout << "mesh files: " << meshes << ", all found inside the robot's folder and readable\n";
    else if (meshes > 0)
      std::cout << "mesh files: " << meshes << ", not checked (" << unchecked << ")\n";
    return 0;
  };
}

}  // namespace tools
