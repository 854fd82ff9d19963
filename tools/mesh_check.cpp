#include "tools/mesh_check.h"

#include "mesh/mesh_file.h"
#include "render/render_error.h"

namespace tools {

int checkMeshFiles(const robot::Model& model, const std::string& robot_folder) {
  int read = 0;
  for (const robot::Link& link : model.links())
    for (const auto& [shapes, kind] : {std::pair{&link.visuals, "visual"}, std::pair{&link.collisions, "collision"}})
      for (std::size_t i = 0; i < shapes->size(); ++i) {
        const robot::Geometry& g = (*shapes)[i].geometry;
        if (g.type != robot::GeometryType::Mesh || !g.mesh_missing.empty()) continue;  // missing: a load warning
        try {
          mesh::loadMeshFile(mesh::meshFileOf(g, robot_folder), g.mesh_scale);
        } catch (const mesh::MeshError& e) {
          throw mesh::MeshError("link '" + link.name + "' " + kind + " " + std::to_string(i) + ": " + e.what());
        }
        ++read;
      }
  return read;
}

}  // namespace tools
