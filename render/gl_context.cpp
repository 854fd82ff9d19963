#include "render/gl_context.h"

#include <GL/osmesa.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/render_error.h"

namespace render {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  // OSMesa needs a colour buffer to bind; all drawing goes to framebuffer objects, so a small one does
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(16 * 16 * 4);
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw RenderError("OSMesa: cannot create an OpenGL 3.3 core context");
  makeCurrent();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  description_ = std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
  // the renderer copies its kept backdrop with glCopyImageSubData: core in 4.3, else an extension
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  bool copy_image = major > 4 || (major == 4 && minor >= 3);
  GLint extensions = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
  for (GLint i = 0; i < extensions && !copy_image; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    copy_image = name && std::string(name) == "GL_ARB_copy_image";
  }
  if (!copy_image) {
    OSMesaDestroyContext(impl_->ctx);
    impl_->ctx = nullptr;
    throw RenderError("OpenGL: " + description_ +
                      " has neither version 4.3 nor GL_ARB_copy_image, which the renderer needs");
  }
}

GlContext::~GlContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void GlContext::makeCurrent() {
  if (OSMesaGetCurrentContext() == impl_->ctx) return;
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16))
    throw RenderError("OSMesa: cannot make the context current");
}

void checkGlError(const char* what) {
  GLenum first = GL_NO_ERROR;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
    if (first == GL_NO_ERROR) first = e;
  if (first != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", first);
    throw RenderError(std::string("OpenGL: ") + what + " failed with error " + buf);
  }
}

}  // namespace render
