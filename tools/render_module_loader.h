// Loading the drawing module (render_module.h) from the executable's folder, on first use: the one that draws
// through OSMesa or the one that draws through EGL.
#pragma once

#include <string>

#include "sim/convex_hull.h"
#include "drawing/module.h"

namespace CLI {
class App;
}

namespace tools {

/// The GL a drawing module draws through: OSMesa, EGL (Mesa's surfaceless platform, or an EGL device), or Auto:
/// OSMesa where its module loads (libOSMesa installed), else EGL.
enum class GlApi { Auto, OsMesa, Egl };

/// "auto", "osmesa" or "egl". @throws UsageError "WHAT: expected auto, osmesa or egl, got 'TEXT'".
GlApi parseGlApi(const std::string& text, const std::string& what);

/// The GL that renderModule() draws through when asked for Auto; Auto unless a command's --gl set it.
void setDefaultGlApi(GlApi api);

/// Adds `--gl auto|osmesa|egl` to a drawing command: it sets the default of renderModule().
void addGlOption(CLI::App* cmd);

/// The module of `api` (Auto: the default, see setDefaultGlApi), loaded on first use (from any thread); each
/// API's module is loaded once and kept. @throws render::RenderError naming the file when it cannot be loaded.
const drawing::RenderModule& renderModule(GlApi api = GlApi::Auto);


}  // namespace tools
