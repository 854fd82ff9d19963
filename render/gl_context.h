// An OpenGL 3.3+ core context with glCopyImageSubData (4.3, or GL_ARB_copy_image) for drawing into framebuffer
// objects, made current on demand. Made through OSMesa (gl_context_osmesa.cpp) or EGL (gl_context_egl.cpp): each
// drawing module links one of them with the GL library its gl* calls go to (render/CMakeLists.txt).
#pragma once

#include <memory>
#include <string>

namespace render {

/// An OpenGL core-profile context of its own; not copyable, not shared between threads.
class GlContext {
 public:
  /// Creates the context. @throws RenderError when OSMesa or EGL cannot create or bind a core 3.3 context, or
  /// the context has no glCopyImageSubData.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread (cheap when it already is).
  /// @throws RenderError when OSMesa or EGL refuses.
  void makeCurrent();
  /// The GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa".
  const std::string& description() const { return description_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string description_;
};

/// The current context's GL_RENDERER and GL_VERSION; `api` names it in errors.
/// @throws RenderError when it has no glCopyImageSubData (4.3, or GL_ARB_copy_image).
std::string describeCurrentContext(const char* api);

/// Throws RenderError naming `what` if glGetError reports an error (clearing every pending one).
void checkGlError(const char* what);

}  // namespace render
