// Loads a drawing module once: from the executable's own folder (the build tree) or from ../lib/robosandbox
// beside it (an installed tree, `cmake --install`); librobosandbox_render_module.so draws through OSMesa,
// librobosandbox_render_module_egl.so through EGL.
#include <dlfcn.h>
#include <limits.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <string>

#include "render/render_error.h"
#include "tools/cli_values.h"
#include "tools/executable_folder.h"
#include "tools/render_module_loader.h"

namespace tools {
namespace {

// the module in `file_name`. @throws render::RenderError naming the file when it cannot be found or loaded
const drawing::RenderModule& load(const char* file_name) {
  const std::filesystem::path folder = executableFolder();
  if (folder.empty()) throw render::RenderError("cannot find the render module: /proc/self/exe is not readable");
  std::string file = (folder / file_name).string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    const std::string installed = (folder.parent_path() / "lib" / "robosandbox" / file_name).string();
    if (!std::filesystem::exists(installed, ec))
      throw render::RenderError("cannot find the render module: neither " + file + " nor " + installed + " exists");
    file = installed;
  }
  // never closed: the snapshot handlers it makes run its code until the process ends
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw render::RenderError("cannot load the render module " + file + ": " + ::dlerror());
  using Entry = const drawing::RenderModule* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "robosandbox_render_module"));
  if (!entry) throw render::RenderError(file + ": not a render module (no robosandbox_render_module)");
  return *entry();
}

constexpr const char* kModuleFiles[] = {"librobosandbox_render_module.so", "librobosandbox_render_module_egl.so"};
std::atomic<GlApi> default_api{GlApi::Auto};
std::mutex loading;
const drawing::RenderModule* loaded[2] = {nullptr, nullptr};  // OSMesa's, EGL's; under `loading`

// the module of OSMesa (0) or EGL (1); a failed load throws, and the next call tries again
const drawing::RenderModule& moduleOf(int which) {
  std::lock_guard<std::mutex> lock(loading);
  if (!loaded[which]) loaded[which] = &load(kModuleFiles[which]);
  return *loaded[which];
}

// why `text` names no GL, or "" when it names one
std::string glApiProblem(const std::string& text) {
  return text == "auto" || text == "osmesa" || text == "egl" ? std::string()
                                                              : "expected auto, osmesa or egl, got '" + text + "'";
}

}  // namespace

GlApi parseGlApi(const std::string& text, const std::string& what) {
  if (const std::string problem = glApiProblem(text); !problem.empty()) throw UsageError(what + ": " + problem);
  return text == "osmesa" ? GlApi::OsMesa : text == "egl" ? GlApi::Egl : GlApi::Auto;
}

void setDefaultGlApi(GlApi api) { default_api = api; }

void addGlOption(CLI::App* cmd) {
  cmd->add_option_function<std::string>(
         "--gl", [](const std::string& text) { setDefaultGlApi(parseGlApi(text, "--gl")); },
         "The GL to draw through: osmesa, egl (Mesa's surfaceless platform or an EGL device), or auto (default: "
         "OSMesa where it is installed, else EGL)")
      ->type_name("auto|osmesa|egl")
      ->check(CLI::Validator([](std::string& text) { return glApiProblem(text); }, ""));
}

const drawing::RenderModule& renderModule(GlApi api) {
  if (api == GlApi::Auto) api = default_api;
  if (api == GlApi::OsMesa) return moduleOf(0);
  if (api == GlApi::Egl) return moduleOf(1);
  try {
    return moduleOf(0);
  } catch (const render::RenderError& osmesa) {
    try {
      return moduleOf(1);
    } catch (const render::RenderError& egl) {
      throw render::RenderError(std::string(osmesa.what()) + "; and EGL's: " + egl.what());
    }
  }
}

}  // namespace tools
