// GlContext through EGL (render/gl_context.h), without a surface: Mesa's surfaceless platform (llvmpipe on the
// CPU, or the GPU of a render node), else the first EGL device that gives a context (a GPU driver's). Linked into
// the drawing module that calls the gl* functions of libOpenGL, which dispatch to the EGL context's driver
// (robosandbox_gl_egl).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <string>

#include "render/gl_context.h"
#include "render/render_error.h"

namespace render {
namespace {

// an OpenGL 3.3 core context on `display`, initialised here; EGL_NO_CONTEXT when it has none
EGLContext coreContext(EGLDisplay display) {
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) return EGL_NO_CONTEXT;
  if (!eglBindAPI(EGL_OPENGL_API)) return EGL_NO_CONTEXT;
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  // no config: drawing goes to framebuffer objects only (EGL_KHR_no_config_context, EGL_KHR_surfaceless_context)
  return eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
}

}  // namespace

struct GlContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext ctx = EGL_NO_CONTEXT;
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  const auto platformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!platformDisplay) throw RenderError("EGL: no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
  Impl& m = *impl_;
  m.display = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  m.ctx = coreContext(m.display);
  const auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (m.ctx == EGL_NO_CONTEXT && queryDevices) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (queryDevices(16, devices, &count))
      for (EGLint i = 0; i < count && m.ctx == EGL_NO_CONTEXT; ++i) {
        m.display = platformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        m.ctx = coreContext(m.display);
      }
  }
  if (m.ctx == EGL_NO_CONTEXT) {
    char error[16];
    std::snprintf(error, sizeof error, "0x%04x", static_cast<unsigned>(eglGetError()));
    throw RenderError(std::string("EGL: no surfaceless platform or device gives an OpenGL 3.3 core context (error ") +
                      error + ")");
  }
  try {
    makeCurrent();
    description_ = describeCurrentContext("EGL");
  } catch (...) {
    eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m.display, m.ctx);
    throw;
  }
}

GlContext::~GlContext() {
  if (impl_->ctx == EGL_NO_CONTEXT) return;
  // the display stays initialised: other contexts of the process may be on it
  if (eglGetCurrentContext() == impl_->ctx)
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(impl_->display, impl_->ctx);
}

void GlContext::makeCurrent() {
  if (eglGetCurrentContext() == impl_->ctx) return;
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->ctx))
    throw RenderError("EGL: cannot make the context current");
}

}  // namespace render
