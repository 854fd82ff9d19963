#include "tools/executable_folder.h"

#include <climits>
#include <unistd.h>

namespace tools {

std::filesystem::path executableFolder() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return {};
  path[n] = '\0';
  return std::filesystem::path(path).parent_path();
}

}  // namespace tools
