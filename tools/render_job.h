// The render command's drawing, which runs in the render module (see render_module.h).
#pragma once

#include <string>
#include <vector>

#include "tools/render_module.h"

namespace tools {

/// Renders `job` and writes its files; see RenderModule::render.
std::vector<std::string> renderJob(const RenderJob& job);

}  // namespace tools
