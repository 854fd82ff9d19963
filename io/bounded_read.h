// Reading a whole input file with a size limit, without ever blocking on a FIFO or a device.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace io {

/// Thrown by readBoundedFile; the message is the reason alone, without the path ("no such file", "is a FIFO, not
/// a scene file", "file is 20 bytes, larger than the limit of 10 bytes"), for the caller to prefix.
class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the regular file at `path`, of at most `max_bytes` bytes. The path is checked with stat() before it is
/// opened (non-blocking), so a FIFO or device is refused without ever blocking on it, and the file opened must be
/// the one checked. `kind` names what the file should be in the messages ("robot file", "scene file").
/// @throws ReadError for a missing path, anything but a regular file, a file over the limit (also one that grows
/// past it while read) or a failed open or read.
std::string readBoundedFile(const std::string& path, std::size_t max_bytes, const std::string& kind);

}  // namespace io
