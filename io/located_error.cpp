// The formatting of located errors: the only place a "FILE:LINE:COLUMN: " prefix is written.
#include "io/located_error.h"

#include <utility>

namespace io {

std::string formatLocated(const Location& at, const std::string& what) {
  std::string out;
  if (!at.file.empty()) {
    out = at.file;
    if (at.line > 0) {
      out += ':' + std::to_string(at.line);
      if (at.column > 0) out += ':' + std::to_string(at.column);
    }
    out += ": ";
  }
  if (!at.element.empty()) out += at.element + ": ";
  return out + what;
}

LocatedError::LocatedError(Location at, const std::string& what)
    : std::runtime_error(formatLocated(at, what)), at_(std::move(at)), message_(what) {}

}  // namespace io
