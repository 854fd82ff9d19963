// A disk cache of linked GL programs (glGetProgramBinary), so that a new process skips the GLSL compiler, whose
// first use is costly in Mesa (docs/benchmarks.md, "Rendering"). Beside Mesa's own shader cache, which keeps the JIT-compiled code but
// not the linked program; disabled with it (MESA_SHADER_CACHE_DISABLE). Internal to the renderer.
#pragma once

#include <GL/gl.h>

#include <string>

namespace render {

/// Where linked programs are kept: $XDG_CACHE_HOME/robosandbox (else $HOME/.cache/robosandbox), one file per
/// program named by a hash of the driver and the sources. Every failure to read or write only means compiling.
class ProgramCache {
 public:
  /// The cache for programs of the driver described by `driver` (GL_RENDERER and GL_VERSION).
  explicit ProgramCache(std::string driver);

  /// False when there is no cache folder or the cache is turned off.
  bool enabled() const { return !folder_.empty(); }
  /// Loads the program linked from these sources into `program` (a fresh glCreateProgram name); true if it
  /// links. A stale or damaged file is refused by the driver (Mesa checks its build and a checksum).
  bool load(GLuint program, const char* vertex_source, const char* fragment_source) const;
  /// Stores the linked `program` built from these sources, atomically (a temporary file, then a rename).
  void store(GLuint program, const char* vertex_source, const char* fragment_source) const;

 private:
  std::string path(const char* vertex_source, const char* fragment_source) const;
  std::string driver_;
  std::string folder_;
};

}  // namespace render
