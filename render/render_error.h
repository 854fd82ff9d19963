// The error type of the renderer: a bad camera or option, a mesh that cannot be used, a GL failure.
#pragma once

#include <stdexcept>

namespace render {

/// Thrown for an invalid camera or render option, an unusable mesh file or a failure of the GL context; the
/// one-line message names the argument or file at fault.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace render
