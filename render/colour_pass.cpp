// The shaded image: the shadow map from the light; the sky and the unshadowed ground, kept per camera; over them
// the shadowed ground and the shapes (multisampled: the shapes alone, laid by a shader over the single-sampled
// backdrop, or a copy of it with the shadowed ground); read back as RGBA rows top first (the pass draws upside
// down, see flippedClipFromWorld) and put in RGB.
#include <GL/gl.h>

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cstring>

#include "render/renderer_impl.h"
#include "render/shaders.h"

namespace render {
namespace {

const Eigen::Vector3d kSkyColour(0.50, 0.66, 0.86);
const Eigen::Vector3d kHorizonColour(0.86, 0.89, 0.93);
// as in the scene shader: the hemisphere ambient on an upward face, and the light's colour
const Eigen::Vector3d kAmbientUp(0.42, 0.45, 0.50);
const Eigen::Vector3d kLightColour(1.0, 0.98, 0.94);
constexpr GLint kShadowUnit = 0, kSamplesUnit = 1, kBackdropUnit = 2;

// n RGBA pixels at `in` to n RGB pixels at `out`, two at a time (as one little-endian word: bytes 0-2 and 4-6)
void dropAlpha(const std::uint8_t* in, std::size_t n, std::uint8_t* out) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "dropAlpha reads pixels as little-endian words");
  std::size_t i = 0;
  for (; i + 2 <= n; i += 2) {
    std::uint64_t a;
    std::memcpy(&a, in + 4 * i, 8);
    const std::uint64_t b = (a & 0xFFFFFFu) | ((a >> 8) & 0xFFFFFF000000u);
    std::memcpy(out + 3 * i, &b, 6);
  }
  for (; i < n; ++i) std::memcpy(out + 3 * i, in + 4 * i, 3);
}

}  // namespace

void Renderer::Impl::renderColour(const Camera& camera, RgbImage& out) {
  const int w = camera.width(), h = camera.height();
  targets.ensureColour(w, h, options.samples);
  const Eigen::Matrix4d clip_from_world = flippedClipFromWorld(camera);
  const Eigen::Vector3d eye = camera.def().position;
  const Eigen::Vector3d to_light = options.to_light.normalized();

  // shadow pass: the shapes' depth from the light, over a rectangle fitted around them in the light's axes
  corners.clear();
  worldCorners(corners);
  const bool shadows = options.shadows && !corners.empty();
  LightFrame light;
  if (shadows) {
    targets.ensureShadowMap(options.shadow_map_size);
    light = lightFrame(to_light, corners, options.ground_height);
    if (!shadow) shadow.emplace("shadow", shaders::kShadowVertex, shaders::kShadowFragment, &program_cache);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.shadow_fbo);
    glViewport(0, 0, options.shadow_map_size, options.shadow_map_size);
    glFrontFace(GL_CCW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    shadow->use();
    setUniform(shadow->uniform("u_clip_from_world"), light.clip_from_world);
    drawShapes(*shadow, false);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  // With the eye above the ground (or no ground), the frame is laid in layers: the sky and the ground without
  // shadows (most of the frame, and the same as long as the camera stays) are drawn once per camera and kept
  // (BackdropCache); each frame copies them, draws the shadowed cells of the ground over the copy, and then the
  // shapes, cut off at the ground. With multisampling the shapes alone are multisampled and laid over the
  // backdrop by their coverage: the same image as all of it multisampled (the shapes' edges are what needs the samples; the
  // ground's checker is filtered in its shader), at a fraction of llvmpipe's per-sample cost. (The cut also hides
  // what lies below the ground's height past its edge, ground_half_size out.) With the eye below the ground:
  // shapes first, then the sky and ground where they show.
  const bool layered = !options.ground || eye.z() > options.ground_height;
  glViewport(0, 0, w, h);
  glFrontFace(GL_CW);  // the flipped projection mirrors the winding
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glActiveTexture(GL_TEXTURE0 + kShadowUnit);
  glBindTexture(GL_TEXTURE_2D, shadows ? targets.shadow_map : 0);
  const float normal_offset = static_cast<float>(1.5 * light.texel(options.shadow_map_size));
  auto common = [&](GlProgram& p) {
    p.use();
    setUniform(p.uniform("u_clip_from_world"), clip_from_world);
    setUniform(p.uniform("u_eye"), eye);
    glUniform1i(p.uniform("u_shadow_map"), kShadowUnit);
    setUniform(p.uniform("u_light_from_world"), light.texture_from_world);
    glUniform1f(p.uniform("u_normal_offset"), normal_offset);
  };
  auto clear = [&](float r, float g, float b, float a) {
    glClearColor(r, g, b, a);
    glDepthFunc(GL_LESS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  };
  auto drawLitShapes = [&](bool cut_at_ground) {
    GlProgram& lit = sceneProgram(shadows);
    common(lit);
    setUniform(lit.uniform("u_to_light"), to_light);
    // far below everything when not cutting: llvmpipe clips by a written gl_ClipDistance even when disabled
    glUniform1f(lit.uniform("u_clip_height"), cut_at_ground ? static_cast<float>(options.ground_height) : -1e30f);
    if (cut_at_ground) glEnable(GL_CLIP_DISTANCE0);
    drawShapes(lit, false);
    if (cut_at_ground) glDisable(GL_CLIP_DISTANCE0);
  };
  // the sky, exactly on the far plane (depth 1, as cleared), tested against the depth buffer (LEQUAL) if the
  // caller left the test on
  auto drawSky = [&] {
    const Eigen::Matrix4d world_from_clip = clip_from_world.inverse();
    backdrop.prepareSky(world_from_clip, eye);
    if (!sky) sky.emplace("sky", shaders::kSkyVertex, shaders::kSkyFragment, &program_cache);
    glDepthFunc(GL_LEQUAL);
    sky->use();
    setUniform(sky->uniform("u_world_from_clip"), world_from_clip);
    setUniform(sky->uniform("u_eye"), eye);
    setUniform(sky->uniform("u_sky_colour"), kSkyColour);
    setUniform(sky->uniform("u_horizon_colour"), kHorizonColour);
    backdrop.drawSky();
    glDepthFunc(GL_LESS);
  };
  // the ground faces up: its lighting is the same everywhere but for the shadow, looked up only where the shadow
  // map reaches; `lookup` picks that program, and `draw` the cells
  auto drawGround = [&](bool lookup, auto draw) {
    const double g = options.ground_half_size;
    GlProgram& p = groundProgram(lookup);
    common(p);
    setUniform(p.uniform("u_ambient"), kAmbientUp);
    setUniform(p.uniform("u_direct"), Eigen::Vector3d(0.72 * to_light.z() * kLightColour));
    setUniform(p.uniform("u_horizon_colour"), kHorizonColour);
    glUniform2f(p.uniform("u_fog_range"), static_cast<float>(0.35 * g), static_cast<float>(0.95 * g));
    draw();
  };
  const auto horizon = kHorizonColour.cast<float>();
  GLuint composite_backdrop = 0;  // the texture the shapes' samples are laid over, when multisampled
  if (layered) {
    const BackdropCache::Key key{clip_from_world, eye, w, h};
    GLuint clean = backdrops.find(key);
    if (!clean) {
      glBindFramebuffer(GL_FRAMEBUFFER, backdrops.begin(key));
      glClearColor(horizon.x(), horizon.y(), horizon.z(), 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      glDisable(GL_DEPTH_TEST);
      drawSky();
      if (options.ground)
        drawGround(false, [&] { backdrop.drawPlainGround(options.ground_half_size, options.ground_height); });
      checkGlError("drawing the backdrop");
      clean = backdrops.commit();
    }
    // the shadowed cells of the ground over a copy of the kept backdrop: the multisampled frame's backdrop, or
    // the single-sampled frame itself
    bool shadowed_ground = false;
    if (options.ground && shadows) {
      backdrop.prepareColourGround(options.ground_half_size, options.ground_height,
                                   shadowFootprint(light, options.ground_height));
      shadowed_ground = backdrop.hasShadowedGround();
    }
    const bool multisampled = options.samples > 1;
    if (!multisampled)
      glCopyImageSubData(clean, GL_TEXTURE_2D, 0, 0, 0, 0, targets.colourRenderbuffer(), GL_RENDERBUFFER, 0, 0, 0,
                         0, w, h, 1);
    else if (shadowed_ground)
      glCopyImageSubData(clean, GL_TEXTURE_2D, 0, 0, 0, 0, targets.backdrop_colour, GL_TEXTURE_2D, 0, 0, 0, 0, w,
                         h, 1);
    if (shadowed_ground) {
      glBindFramebuffer(GL_FRAMEBUFFER, multisampled ? targets.backdrop_fbo : targets.colour_fbo);
      glDisable(GL_DEPTH_TEST);
      drawGround(true, [&] { backdrop.drawShadowedGround(); });
    }
    composite_backdrop = shadowed_ground ? targets.backdrop_colour : clean;
    glBindFramebuffer(GL_FRAMEBUFFER, targets.colour_fbo);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    if (multisampled) {
      clear(0.0f, 0.0f, 0.0f, 0.0f);
    } else {
      glDepthFunc(GL_LESS);
      glClear(GL_DEPTH_BUFFER_BIT);
    }
    drawLitShapes(options.ground);
  } else {
    // neither the sky nor the ground writes depth; both are tested against the shapes'
    glBindFramebuffer(GL_FRAMEBUFFER, targets.colour_fbo);
    clear(horizon.x(), horizon.y(), horizon.z(), 1.0f);
    drawLitShapes(false);
    glDepthMask(GL_FALSE);
    drawSky();
    if (options.ground) {
      backdrop.prepareColourGround(options.ground_half_size, options.ground_height,
                                   shadows ? shadowFootprint(light, options.ground_height) : Aabb{});
      if (shadows) drawGround(true, [&] { backdrop.drawShadowedGround(); });
      drawGround(false, [&] { backdrop.drawOpenGround(); });
    }
    glDepthMask(GL_TRUE);
  }
  glFrontFace(GL_CCW);

  // resolve the samples with a shader (a blit costs more in llvmpipe), over the backdrop when layered, then read
  // the rows, already top first
  GLuint read_fbo = targets.colour_fbo;
  if (options.samples > 1) {
    std::optional<GlProgram>& program = layered ? composite : resolve;
    assert(!layered || composite_backdrop != 0);
    if (!program)
      program.emplace(layered ? "composite" : "resolve", shaders::kResolveVertex,
                      layered ? shaders::kCompositeFragment : shaders::kResolveFragment, &program_cache);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.resolve_fbo);
    glDisable(GL_DEPTH_TEST);
    program->use();
    glActiveTexture(GL_TEXTURE0 + kSamplesUnit);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, targets.colour_samples);
    glUniform1i(program->uniform("u_samples"), kSamplesUnit);
    if (layered) {
      glActiveTexture(GL_TEXTURE0 + kBackdropUnit);
      glBindTexture(GL_TEXTURE_2D, composite_backdrop);
      glUniform1i(program->uniform("u_backdrop"), kBackdropUnit);
    }
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (layered) glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0 + kSamplesUnit);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_DEPTH_TEST);
    read_fbo = targets.resolve_fbo;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  out.resize(w, h);
  // read as RGBA, llvmpipe's own layout, then dropped to RGB here: a third of the time of reading RGB
  rgba_rows.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba_rows.data());
  dropAlpha(rgba_rows.data(), static_cast<std::size_t>(w) * static_cast<std::size_t>(h), out.pixels.data());
  checkGlError("drawing the colour image");
}

}  // namespace render
