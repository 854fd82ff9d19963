// The renderer's framebuffers: the (multisampled) colour target and its resolve, the label and depth target,
// and the shadow map. Each is created on first use and recreated when its size changes. Internal.
#pragma once

#include <GL/gl.h>

namespace render {

/// Gives `texture` (made if 0) RGBA8 storage of w x h, read texel by texel, and attaches it to `fbo` (made if 0),
/// which stays bound; the texture bound to the active unit is left as it was.
/// @throws RenderError "OpenGL: the WHAT framebuffer is incomplete".
void makeColourTexture(int w, int h, GLuint& texture, GLuint& fbo, const char* what);

/// Framebuffer objects and their storage, owned by the renderer's GL context.
class RenderTargets {
 public:
  /// Makes the colour target width x height with `samples` (1 or 4): RGBA8 and 24-bit depth; when multisampled
  /// its colour is the texture colour_samples, resolved by a shader into resolve_fbo, and a single-sampled
  /// backdrop target (texture backdrop_colour, no depth) is made beside it.
  /// @throws RenderError when the size exceeds GL_MAX_RENDERBUFFER_SIZE or a framebuffer is incomplete.
  void ensureColour(int width, int height, int samples);
  /// Makes the label target: attachment 0 R16UI labels, attachment 1 R16UI camera depth in depth units, a
  /// 24-bit depth buffer.
  void ensureLabels(int width, int height);
  /// Makes the size x size 16-bit shadow map with depth comparison and bilinear filtering.
  void ensureShadowMap(int size);
  /// Deletes everything.
  void release();

  GLuint colour_fbo = 0;      ///< draw the shaded image here
  GLuint colour_samples = 0;  ///< its multisampled RGBA8 texture (0 when not multisampled)
  GLuint resolve_fbo = 0;     ///< the single-sampled copy to read back (0 when not multisampled)
  /// a kept backdrop with the shadowed ground drawn over it, under the multisampled shapes (0 when not
  /// multisampled)
  GLuint backdrop_fbo = 0;
  GLuint backdrop_colour = 0; ///< its RGBA8 texture (0 when not multisampled)
  GLuint label_fbo = 0;    ///< draw labels and depth here
  GLuint shadow_fbo = 0;   ///< draw the light's depth here
  GLuint shadow_map = 0;   ///< the shadow map texture

  /// The single-sampled colour target's RGBA8 renderbuffer (0 when multisampled).
  GLuint colourRenderbuffer() const { return colour_rb_; }

 private:
  int colour_w_ = 0, colour_h_ = 0, colour_samples_ = 0, label_w_ = 0, label_h_ = 0, shadow_size_ = 0;
  GLuint colour_rb_ = 0, depth_rb_ = 0, resolve_rb_ = 0, label_ids_ = 0, label_z_ = 0, label_depth_ = 0;
  void releaseColour();
  void releaseLabels();
  void releaseShadowMap();
};

}  // namespace render
