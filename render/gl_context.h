// An OSMesa (llvmpipe) OpenGL 3.3+ core context with glCopyImageSubData (4.3, or GL_ARB_copy_image) for drawing
// into framebuffer objects, made current on demand.
#pragma once

#include <memory>
#include <string>

namespace render {

/// A software OpenGL core-profile context of its own; not copyable, not shared between threads.
class GlContext {
 public:
  /// Creates the context. @throws RenderError when OSMesa cannot create or bind a core 3.3 context, or the
  /// context has no glCopyImageSubData.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread (cheap when it already is).
  /// @throws RenderError when OSMesa refuses.
  void makeCurrent();
  /// The GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa".
  const std::string& description() const { return description_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string description_;
};

/// Throws RenderError naming `what` if glGetError reports an error (clearing every pending one).
void checkGlError(const char* what);

}  // namespace render
