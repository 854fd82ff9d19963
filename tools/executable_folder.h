// Where the running robosandbox executable is: the folder its drawing module, viewer and (in a build tree) Python
// launcher are found from.
#pragma once

#include <filesystem>

namespace tools {

/// The folder of the running executable (through /proc/self/exe), or an empty path where that cannot be read.
std::filesystem::path executableFolder();

}  // namespace tools
