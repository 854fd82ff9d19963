// Files that are complete or absent: written to a temporary name in the same folder, flushed, then renamed.
#pragma once

#include <stdexcept>
#include <string>

namespace scenes {

/// Thrown when an output file cannot be written; the message names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `contents` to `path` atomically: a temporary file beside it, fsync, rename. On failure nothing is left
/// behind and OutputError names the path. Creates missing parent folders.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace scenes
