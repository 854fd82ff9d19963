// GlContext through OSMesa (render/gl_context.h): Mesa's llvmpipe in the process, no display or device. Linked
// into the drawing module that calls OSMesa's own gl* functions (robosandbox_gl_osmesa).
#include <GL/osmesa.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/gl_context.h"
#include "render/render_error.h"

namespace render {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  // OSMesa needs a colour buffer to bind; all drawing goes to framebuffer objects, so a small one does
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(16 * 16 * 4);
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,  OSMESA_RGBA, OSMESA_DEPTH_BITS,           0,
                         OSMESA_STENCIL_BITS, 0,      OSMESA_ACCUM_BITS,           0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw RenderError("OSMesa: cannot create an OpenGL 3.3 core context");
  try {
    makeCurrent();
    description_ = describeCurrentContext("OSMesa");
  } catch (...) {
    OSMesaDestroyContext(impl_->ctx);
    throw;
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

}  // namespace render
