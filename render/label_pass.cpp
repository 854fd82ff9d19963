// The depth and label images: one pass writing each pixel's body label and its camera depth, already in depth
// units, into two 16-bit attachments that are read straight into the images (the pass draws upside down, so the
// rows come back top first).
#include <GL/gl.h>

#include "render/renderer_impl.h"
#include "render/shaders.h"

namespace render {

void Renderer::Impl::renderLabels(const Camera& camera, Frame& frame, bool want_depth, bool want_labels) {
  const int w = camera.width(), h = camera.height();
  targets.ensureLabels(w, h);
  if (!label) label.emplace("label", shaders::kLabelVertex, shaders::kLabelFragment, &program_cache);
  glBindFramebuffer(GL_FRAMEBUFFER, targets.label_fbo);
  glViewport(0, 0, w, h);
  glFrontFace(GL_CW);  // the flipped projection mirrors the winding
  const GLuint zero[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, zero);
  glClearBufferuiv(GL_COLOR, 1, zero);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  label->use();
  setUniform(label->uniform("u_clip_from_world"), flippedClipFromWorld(camera));
  setUniform(label->uniform("u_camera_from_world"), camera.X_CW().matrix());
  glUniform1f(label->uniform("u_per_depth_unit"), static_cast<float>(1.0 / kDepthUnitM));
  drawShapes(*label, true);
  if (options.ground) {
    setUniform(label->uniform("u_world_from_shape"), Eigen::Matrix4d(Eigen::Matrix4d::Identity()));
    glUniform1ui(label->uniform("u_label"), 0u);
    backdrop.drawPlainGround(options.ground_half_size, options.ground_height);
  }
  glFrontFace(GL_CCW);

  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets.label_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);
  if (want_labels) {
    frame.labels.resize(w, h);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_SHORT, frame.labels.pixels.data());
  }
  if (want_depth) {
    frame.depth.resize(w, h);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_SHORT, frame.depth.pixels.data());
  }
  checkGlError("drawing the depth and label images");
}

}  // namespace render
