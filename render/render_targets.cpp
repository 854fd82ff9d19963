#include "render/render_targets.h"

#include <string>

#include "render/gl_context.h"
#include "render/render_error.h"

namespace render {
namespace {

GLuint renderbuffer(GLenum format, int samples, int w, int h) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  return rb;
}

void checkComplete(const char* what) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError(std::string("OpenGL: the ") + what + " framebuffer is incomplete");
}

void checkSize(int w, int h) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (w > max_size || h > max_size)
    throw RenderError("camera size: expected at most " + std::to_string(max_size) + " pixels a side, got " +
                      std::to_string(w) + "x" + std::to_string(h));
}

void deleteFbo(GLuint& f) {
  if (f) glDeleteFramebuffers(1, &f);
  f = 0;
}

void deleteRb(GLuint& r) {
  if (r) glDeleteRenderbuffers(1, &r);
  r = 0;
}

}  // namespace

void makeColourTexture(int w, int h, GLuint& texture, GLuint& fbo, const char* what) {
  GLint bound = 0;  // put back after: the caller may have a texture bound on the active unit
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  if (!texture) glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
  if (!fbo) glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  checkComplete(what);
}

void RenderTargets::ensureColour(int w, int h, int samples) {
  if (w == colour_w_ && h == colour_h_ && samples == colour_samples_) return;
  releaseColour();
  checkSize(w, h);
  depth_rb_ = renderbuffer(GL_DEPTH_COMPONENT24, samples, w, h);
  glGenFramebuffers(1, &colour_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, colour_fbo);
  if (samples > 1) {
    // a texture, so that a shader resolves it: much cheaper in llvmpipe than a blit, which also compiles its own
    // shaders on every start
    glGenTextures(1, &colour_samples);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, colour_samples);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, w, h, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, colour_samples, 0);
  } else {
    colour_rb_ = renderbuffer(GL_RGBA8, 1, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb_);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  checkComplete("colour");
  if (samples > 1) {
    resolve_rb_ = renderbuffer(GL_RGBA8, 1, w, h);
    glGenFramebuffers(1, &resolve_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
    checkComplete("resolve");
    makeColourTexture(w, h, backdrop_colour, backdrop_fbo, "backdrop");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  checkGlError("creating the colour framebuffer");
  colour_w_ = w;
  colour_h_ = h;
  colour_samples_ = samples;
}

void RenderTargets::ensureLabels(int w, int h) {
  if (w == label_w_ && h == label_h_) return;
  releaseLabels();
  checkSize(w, h);
  label_ids_ = renderbuffer(GL_R16UI, 1, w, h);
  label_z_ = renderbuffer(GL_R16UI, 1, w, h);
  label_depth_ = renderbuffer(GL_DEPTH_COMPONENT24, 1, w, h);
  glGenFramebuffers(1, &label_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, label_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, label_ids_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, label_z_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, label_depth_);
  const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, both);
  checkComplete("label");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  checkGlError("creating the label framebuffer");
  label_w_ = w;
  label_h_ = h;
}

void RenderTargets::ensureShadowMap(int size) {
  if (size == shadow_size_) return;
  releaseShadowMap();
  glGenTextures(1, &shadow_map);
  glBindTexture(GL_TEXTURE_2D, shadow_map);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, size, size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_map, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  checkComplete("shadow map");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  checkGlError("creating the shadow map");
  shadow_size_ = size;
}

void RenderTargets::releaseColour() {
  deleteFbo(colour_fbo);
  deleteFbo(resolve_fbo);
  deleteFbo(backdrop_fbo);
  if (backdrop_colour) glDeleteTextures(1, &backdrop_colour);
  backdrop_colour = 0;
  deleteRb(colour_rb_);
  if (colour_samples) glDeleteTextures(1, &colour_samples);
  colour_samples = 0;
  deleteRb(depth_rb_);
  deleteRb(resolve_rb_);
  colour_w_ = colour_h_ = colour_samples_ = 0;
}

void RenderTargets::releaseLabels() {
  deleteFbo(label_fbo);
  deleteRb(label_ids_);
  deleteRb(label_z_);
  deleteRb(label_depth_);
  label_w_ = label_h_ = 0;
}

void RenderTargets::releaseShadowMap() {
  deleteFbo(shadow_fbo);
  if (shadow_map) glDeleteTextures(1, &shadow_map);
  shadow_map = 0;
  shadow_size_ = 0;
}

void RenderTargets::release() {
  releaseColour();
  releaseLabels();
  releaseShadowMap();
}

}  // namespace render
