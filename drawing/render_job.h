// The render command's drawing, which runs in the render module (see render_module.h).
#pragma once

#include <string>
#include <vector>

#include "drawing/module.h"

namespace drawing {

/// Renders `job` and writes its files; see RenderModule::render.
std::vector<std::string> renderJob(const RenderJob& job);

}  // namespace drawing
