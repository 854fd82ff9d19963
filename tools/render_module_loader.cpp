// Loads the render module once: from the executable's own folder (the build tree) or from
// ../lib/robosandbox beside it (an installed tree, `cmake --install`).
#include <dlfcn.h>
#include <limits.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "render/render_error.h"
#include "tools/render_module_loader.h"

namespace tools {
namespace {

constexpr const char* kModuleFile = "librobosandbox_render_module.so";

std::string executableFolder() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw render::RenderError("cannot find the render module: /proc/self/exe is not readable");
  path[n] = '\0';
  return std::filesystem::path(path).parent_path().string();
}

const RenderModule& load() {
  const std::filesystem::path folder = executableFolder();
  std::string file = (folder / kModuleFile).string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    const std::string installed = (folder.parent_path() / "lib" / "robosandbox" / kModuleFile).string();
    if (!std::filesystem::exists(installed, ec))
      throw render::RenderError("cannot find the render module: neither " + file + " nor " + installed + " exists");
    file = installed;
  }
  // never closed: the snapshot handlers it makes run its code until the process ends
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw render::RenderError("cannot load the render module " + file + ": " + ::dlerror());
  using Entry = const RenderModule* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "robosandbox_render_module"));
  if (!entry) throw render::RenderError(file + ": not a render module (no robosandbox_render_module)");
  return *entry();
}

}  // namespace

const RenderModule& renderModule() {
  static const RenderModule& module = load();  // a failed load throws, and the next call tries again
  return module;
}

sim::MeshVertexReader moduleMeshReader() {
  return [](const std::string& path, const Eigen::Vector3d& scale) { return renderModule().mesh_vertices(path, scale); };
}

}  // namespace tools
