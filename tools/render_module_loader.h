// Loading the drawing module (render_module.h) from the executable's folder, on first use.
#pragma once

#include "sim/convex_hull.h"
#include "tools/render_module.h"

namespace tools {

/// The module, loaded on first use (from any thread). @throws render::RenderError naming the file when it
/// cannot be loaded.
const RenderModule& renderModule();

/// A reader of collision mesh vertices for sim::WorldConfig::mesh_vertices, through the module (loaded on the
/// first mesh read). @throws std::runtime_error naming the file or the module that cannot be loaded.
sim::MeshVertexReader moduleMeshReader();

}  // namespace tools
