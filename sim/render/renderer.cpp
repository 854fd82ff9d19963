#include "sim/render/renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>

#include "sim/render/gl_context.h"
#include "sim/render/gl_program.h"
#include "sim/render/gpu_mesh.h"
#include "sim/render/light_frame.h"
#include "sim/render/mesh_file.h"
#include "sim/render/render_error.h"
#include "sim/render/render_targets.h"
#include "sim/render/shaders.h"

namespace sim::render {
namespace {

// colours for links whose visuals carry none: muted, distinct, pleasant on the grey ground
const std::array<Eigen::Vector3d, 8> kPalette = {{{0.90, 0.49, 0.20},
                                                  {0.22, 0.53, 0.80},
                                                  {0.35, 0.68, 0.36},
                                                  {0.80, 0.30, 0.33},
                                                  {0.55, 0.42, 0.75},
                                                  {0.85, 0.72, 0.26},
                                                  {0.30, 0.70, 0.72},
                                                  {0.60, 0.60, 0.62}}};
const Eigen::Vector3d kSkyColour(0.50, 0.66, 0.86);
const Eigen::Vector3d kHorizonColour(0.86, 0.89, 0.93);
// as in the scene shader: the hemisphere ambient on an upward face, and the light's colour
const Eigen::Vector3d kAmbientUp(0.42, 0.45, 0.50);
const Eigen::Vector3d kLightColour(1.0, 0.98, 0.94);
constexpr int kGroundCells = 24;  // per side
constexpr int kSkyCells = 12;     // per side, over the screen

// one visual: which link carries it, where, what it looks like
struct DrawShape {
  int link = 0;
  robot::Pose X_LG;
  int mesh = 0;
  Eigen::Vector3d colour;
  Eigen::Vector3d local_min, local_max;  // bounds in G, metres
};

void validate(const RenderOptions& o) {
  if (o.samples != 1 && o.samples != 4)
    throw RenderError("render samples: expected 1 or 4, got " + std::to_string(o.samples));
  if (o.shadow_map_size < 256 || o.shadow_map_size > 8192)
    throw RenderError("render shadow_map_size: expected 256 to 8192 texels, got " +
                      std::to_string(o.shadow_map_size));
  if (!(std::isfinite(o.ground_half_size) && o.ground_half_size > 0.0))
    throw RenderError("render ground_half_size: expected a positive length in metres");
  if (!o.to_light.allFinite() || !(o.to_light.z() > 1e-6 * o.to_light.norm()))
    throw RenderError("render to_light: expected a finite direction with z > 0");
}

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  GlContext context;
  int link_count = 0;
  std::vector<GpuMesh> meshes;
  std::vector<DrawShape> shapes;
  std::size_t triangles = 0;
  RenderTargets targets;
  DynamicMesh ground, sky;
  GLsizei ground_inner = 0;  // the first ground indices, the cells the shadow map reaches; the rest follow
  // programs are compiled on first use: llvmpipe compiles each at a cost, and many runs need only some
  std::optional<GlProgram> scene[2], ground_program[2], shadow, label, sky_program;

  // per frame, reused
  std::vector<Eigen::Matrix4d> X_WG;
  std::vector<Eigen::Vector3f> positions;
  std::vector<std::uint32_t> indices, outer;
  std::vector<float> xs, ys;
  std::vector<float> z;
  std::vector<std::uint8_t> row;

  GlProgram& sceneProgram(bool shadows);
  GlProgram& groundProgram(bool shadows);
  Aabb linkBounds() const;
  void buildGround(const Aabb& inner);
  void buildSky(const Eigen::Matrix4d& world_from_clip, const Eigen::Vector3d& eye);
  void drawShapes(const GlProgram& p, bool labels);
  void renderColour(const Camera& camera, RgbImage& out);
  void renderLabels(const Camera& camera, Frame& frame, bool depth, bool labels);
};

GlProgram& Renderer::Impl::sceneProgram(bool shadows) {
  auto& p = scene[shadows ? 1 : 0];
  if (!p) {
    const std::string d = shadows ? "#define SHADOWS 1\n" : "#define SHADOWS 0\n";
    p.emplace("scene", shaders::kSceneVertex, shaders::withDefines(shaders::kSceneFragment, d).c_str());
  }
  return *p;
}

GlProgram& Renderer::Impl::groundProgram(bool shadows) {
  auto& p = ground_program[shadows ? 1 : 0];
  if (!p) {
    const std::string d = shadows ? "#define SHADOWS 1\n" : "#define SHADOWS 0\n";
    p.emplace("ground", shaders::kGroundVertex, shaders::withDefines(shaders::kGroundFragment, d).c_str());
  }
  return *p;
}

Renderer::Renderer(const robot::Model& model, const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  validate(options);
  Impl& m = *impl_;
  m.options = options;
  m.link_count = static_cast<int>(model.links().size());
  if (m.link_count >= 65535)
    throw RenderError("model: expected fewer than 65535 links for 16-bit labels, got " +
                      std::to_string(m.link_count));
  for (int l = 0; l < m.link_count; ++l) {
    const robot::Link& link = model.links()[static_cast<size_t>(l)];
    for (const robot::Shape& s : link.visuals) {
      TriangleMesh tm;
      if (s.geometry.type == robot::GeometryType::Mesh) {
        const std::string path = resolveMeshPath(s.geometry.mesh_filename, options.robot_folder);
        tm = loadMeshFile(path, s.geometry.mesh_scale);
      } else {
        tm = primitiveMesh(s.geometry, options.tessellation);
      }
      DrawShape d;
      d.link = l;
      d.X_LG = s.X_LG;
      d.mesh = static_cast<int>(m.meshes.size());
      d.colour = s.rgba ? Eigen::Vector3d(s.rgba->head<3>()) : kPalette[static_cast<size_t>(l) % kPalette.size()];
      d.local_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
      d.local_max = -d.local_min;
      for (const Eigen::Vector3f& p : tm.positions) {
        d.local_min = d.local_min.cwiseMin(p.cast<double>());
        d.local_max = d.local_max.cwiseMax(p.cast<double>());
      }
      m.triangles += tm.triangleCount();
      m.meshes.push_back(uploadMesh(tm));
      m.shapes.push_back(d);
    }
  }
  m.ground.create();
  m.sky.create();
  m.X_WG.resize(m.shapes.size());
  checkGlError("uploading the model");
}

Renderer::~Renderer() {
  Impl& m = *impl_;
  try {
    m.context.makeCurrent();
  } catch (const RenderError&) {
    return;  // nothing can be released without the context; it goes with it
  }
  m.targets.release();
  for (GpuMesh& g : m.meshes) releaseMesh(g);
  m.ground.release();
  m.sky.release();
}

Aabb Renderer::Impl::linkBounds() const {
  Aabb b;
  for (size_t i = 0; i < shapes.size(); ++i)
    for (int c = 0; c < 8; ++c) {
      const DrawShape& s = shapes[i];
      const Eigen::Vector3d corner((c & 1) ? s.local_max.x() : s.local_min.x(),
                                   (c & 2) ? s.local_max.y() : s.local_min.y(),
                                   (c & 4) ? s.local_max.z() : s.local_min.z());
      b.extend(Eigen::Vector3d((X_WG[i] * corner.homogeneous()).head<3>()));
    }
  return b;
}

// The ground square as a grid whose lines include the edges of `inner` (an xy box, possibly empty): the cells
// inside it come first in the index buffer (ground_inner indices), the others after.
void Renderer::Impl::buildGround(const Aabb& inner) {
  const float h = static_cast<float>(options.ground_half_size);
  auto lines = [&](std::vector<float>& v, double lo, double hi) {
    v.clear();
    for (int i = 0; i <= kGroundCells; ++i) v.push_back(h * (2.0f * static_cast<float>(i) / kGroundCells - 1.0f));
    if (!inner.empty())
      for (double e : {lo, hi}) v.push_back(static_cast<float>(std::clamp(e, -double(h), double(h))));
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  lines(xs, inner.min.x(), inner.max.x());
  lines(ys, inner.min.y(), inner.max.y());
  positions.clear();
  for (float y : ys)
    for (float x : xs) positions.emplace_back(x, y, 0.0f);
  indices.clear();
  outer.clear();
  const auto nx = static_cast<std::uint32_t>(xs.size());
  for (std::uint32_t j = 0; j + 1 < ys.size(); ++j)
    for (std::uint32_t i = 0; i + 1 < nx; ++i) {
      const std::uint32_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
      const bool in = !inner.empty() && cx > inner.min.x() && cx < inner.max.x() && cy > inner.min.y() &&
                      cy < inner.max.y();
      (in ? indices : outer).insert((in ? indices : outer).end(), {a, b, d, a, d, c});
    }
  ground_inner = static_cast<GLsizei>(indices.size());
  indices.insert(indices.end(), outer.begin(), outer.end());
  ground.upload(positions, indices);
}

// A grid over the screen, keeping only the cells that reach above the horizon; the rest shows the clear colour
// (the horizon's) or the ground.
void Renderer::Impl::buildSky(const Eigen::Matrix4d& world_from_clip, const Eigen::Vector3d& eye) {
  positions.clear();
  std::vector<float>& up = z;  // elevation of each vertex's view ray
  up.clear();
  for (int j = 0; j <= kSkyCells; ++j)
    for (int i = 0; i <= kSkyCells; ++i) {
      const double x = 2.0 * i / kSkyCells - 1.0, y = 2.0 * j / kSkyCells - 1.0;
      positions.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.0f);
      const Eigen::Vector4d p = world_from_clip * Eigen::Vector4d(x, y, 1.0, 1.0);
      up.push_back(static_cast<float>((p.head<3>() / p.w() - eye).normalized().z()));
    }
  indices.clear();
  const std::uint32_t n = kSkyCells + 1;
  for (std::uint32_t j = 0; j < kSkyCells; ++j)
    for (std::uint32_t i = 0; i < kSkyCells; ++i) {
      const std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      if (std::max({up[a], up[b], up[c], up[d]}) > -0.02f) indices.insert(indices.end(), {a, b, d, a, d, c});
    }
  sky.upload(positions, indices);
}

void Renderer::Impl::drawShapes(const GlProgram& p, bool labels) {
  const GLint world_from_shape = p.uniform("u_world_from_shape"), normal = p.uniform("u_normal_to_world");
  const GLint colour = p.uniform("u_colour"), label_id = p.uniform("u_label");
  for (size_t i = 0; i < shapes.size(); ++i) {
    const DrawShape& s = shapes[i];
    const GpuMesh& g = meshes[static_cast<size_t>(s.mesh)];
    if (g.closed)
      glEnable(GL_CULL_FACE);
    else
      glDisable(GL_CULL_FACE);
    setUniform(world_from_shape, X_WG[i]);
    if (normal >= 0) setUniform(normal, Eigen::Matrix3d(X_WG[i].block<3, 3>(0, 0)));
    if (colour >= 0) setUniform(colour, s.colour);
    if (labels) glUniform1ui(label_id, static_cast<GLuint>(s.link + 1));
    drawMesh(g, 0, g.count);
  }
  glDisable(GL_CULL_FACE);
}

void Renderer::Impl::renderColour(const Camera& camera, RgbImage& out) {
  const int w = camera.width(), h = camera.height();
  targets.ensureColour(w, h, options.samples);
  const Eigen::Matrix4d clip_from_world = camera.glClipFromWorld();
  const Eigen::Vector3d eye = camera.def().position;
  const Eigen::Vector3d to_light = options.to_light.normalized();

  // shadow pass: the links' depth from the light, over a sphere around them
  const Aabb box = linkBounds();
  const bool shadows = options.shadows && !box.empty();
  LightFrame light;
  if (shadows) {
    targets.ensureShadowMap(options.shadow_map_size);
    light = lightFrame(to_light, box.centre(), std::max(0.5 * (box.max - box.min).norm(), 0.05) * 1.02);
    if (!shadow) shadow.emplace("shadow", shaders::kShadowVertex, shaders::kShadowFragment);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.shadow_fbo);
    glViewport(0, 0, options.shadow_map_size, options.shadow_map_size);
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
  if (options.ground) buildGround(shadows ? shadowFootprint(light) : Aabb{});

  // colour pass: links first, then the ground around them, then the sky where it shows
  glBindFramebuffer(GL_FRAMEBUFFER, targets.colour_fbo);
  glViewport(0, 0, w, h);
  glClearColor(static_cast<float>(kHorizonColour.x()), static_cast<float>(kHorizonColour.y()),
               static_cast<float>(kHorizonColour.z()), 1.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadows ? targets.shadow_map : 0);
  const float normal_offset = static_cast<float>(1.5 * 2.0 * light.r / options.shadow_map_size);
  auto common = [&](GlProgram& p) {
    p.use();
    setUniform(p.uniform("u_clip_from_world"), clip_from_world);
    setUniform(p.uniform("u_eye"), eye);
    glUniform1i(p.uniform("u_shadow_map"), 0);
    setUniform(p.uniform("u_light_from_world"), light.texture_from_world);
    glUniform1f(p.uniform("u_normal_offset"), normal_offset);
  };
  GlProgram& links = sceneProgram(shadows);
  common(links);
  setUniform(links.uniform("u_to_light"), to_light);
  drawShapes(links, false);
  if (options.ground) {
    // the ground faces up: its lighting is the same everywhere but for the shadow, looked up only where the
    // shadow map reaches
    const double g = options.ground_half_size;
    for (bool lookup : {true, false}) {
      if (lookup && ground_inner == 0) continue;
      GlProgram& p = groundProgram(lookup && shadows);
      common(p);
      setUniform(p.uniform("u_ambient"), kAmbientUp);
      setUniform(p.uniform("u_direct"), Eigen::Vector3d(0.72 * to_light.z() * kLightColour));
      setUniform(p.uniform("u_horizon_colour"), kHorizonColour);
      glUniform2f(p.uniform("u_fog_range"), static_cast<float>(0.35 * g), static_cast<float>(0.95 * g));
      const GLsizei total = static_cast<GLsizei>(indices.size());
      if (lookup)
        ground.draw(0, ground_inner);
      else
        ground.draw(ground_inner, total - ground_inner);
    }
  }
  // the sky sits exactly on the far plane (depth 1, as cleared)
  const Eigen::Matrix4d world_from_clip = clip_from_world.inverse();
  buildSky(world_from_clip, eye);
  if (!sky_program) sky_program.emplace("sky", shaders::kSkyVertex, shaders::kSkyFragment);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  sky_program->use();
  setUniform(sky_program->uniform("u_world_from_clip"), world_from_clip);
  setUniform(sky_program->uniform("u_eye"), eye);
  setUniform(sky_program->uniform("u_sky_colour"), kSkyColour);
  setUniform(sky_program->uniform("u_horizon_colour"), kHorizonColour);
  sky.draw(0, static_cast<GLsizei>(indices.size()));
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);

  // resolve the samples with a blit, then read RGB bottom-up straight into the image and flip it
  GLuint read_fbo = targets.colour_fbo;
  if (options.samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, targets.colour_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, targets.resolve_fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    read_fbo = targets.resolve_fbo;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  out.resize(w, h);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, out.pixels.data());
  checkGlError("drawing the colour image");
  const size_t stride = static_cast<size_t>(w) * 3;
  row.resize(stride);
  for (int y = 0; y < h / 2; ++y) {
    std::uint8_t* top = out.at(0, y);
    std::uint8_t* bottom = out.at(0, h - 1 - y);
    std::memcpy(row.data(), top, stride);
    std::memcpy(top, bottom, stride);
    std::memcpy(bottom, row.data(), stride);
  }
}

void Renderer::Impl::renderLabels(const Camera& camera, Frame& frame, bool want_depth, bool want_labels) {
  const int w = camera.width(), h = camera.height();
  targets.ensureLabels(w, h);
  if (!label) label.emplace("label", shaders::kLabelVertex, shaders::kLabelFragment);
  glBindFramebuffer(GL_FRAMEBUFFER, targets.label_fbo);
  glViewport(0, 0, w, h);
  const GLuint zero_id[4] = {0, 0, 0, 0};
  const GLfloat zero_z[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, zero_id);
  glClearBufferfv(GL_COLOR, 1, zero_z);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  label->use();
  setUniform(label->uniform("u_clip_from_world"), camera.glClipFromWorld());
  setUniform(label->uniform("u_camera_from_world"), camera.X_CW().matrix());
  drawShapes(*label, true);
  if (options.ground) {
    setUniform(label->uniform("u_world_from_shape"), Eigen::Matrix4d(Eigen::Matrix4d::Identity()));
    glUniform1ui(label->uniform("u_label"), 0u);
    buildGround(Aabb{});
    ground.draw(0, static_cast<GLsizei>(indices.size()));
  }

  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets.label_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h), stride = static_cast<size_t>(w);
  if (want_labels) {
    frame.labels.resize(w, h);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_SHORT, frame.labels.pixels.data());
    std::uint16_t* p = frame.labels.pixels.data();
    for (int y = 0; y < h / 2; ++y) std::swap_ranges(p + y * stride, p + (y + 1) * stride, p + (h - 1 - y) * stride);
  }
  if (want_depth) {
    z.resize(n);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, z.data());
    frame.depth.resize(w, h);
    const double per_unit = 1.0 / kDepthUnitM;
    for (int y = 0; y < h; ++y) {
      const float* src = &z[static_cast<size_t>(h - 1 - y) * stride];
      std::uint16_t* dst = &frame.depth.pixels[static_cast<size_t>(y) * stride];
      for (int x = 0; x < w; ++x) {
        const double v = std::round(static_cast<double>(src[x]) * per_unit);
        dst[x] = v <= 0.0 ? 0 : v >= 65535.0 ? 65535 : static_cast<std::uint16_t>(v);
      }
    }
  }
  checkGlError("drawing the depth and label images");
}

void Renderer::render(const std::vector<robot::Pose>& X_WL, const Camera& camera, const RenderOutputs& outputs,
                      Frame& frame) {
  Impl& m = *impl_;
  if (static_cast<int>(X_WL.size()) != m.link_count)
    throw RenderError("link poses: expected " + std::to_string(m.link_count) + ", got " +
                      std::to_string(X_WL.size()));
  m.context.makeCurrent();
  for (size_t i = 0; i < m.shapes.size(); ++i)
    m.X_WG[i] = (X_WL[static_cast<size_t>(m.shapes[i].link)] * m.shapes[i].X_LG).matrix();
  if (outputs.colour) m.renderColour(camera, frame.colour);
  if (outputs.depth || outputs.labels) m.renderLabels(camera, frame, outputs.depth, outputs.labels);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Frame Renderer::render(const std::vector<robot::Pose>& X_WL, const Camera& camera, const RenderOutputs& outputs) {
  Frame f;
  render(X_WL, camera, outputs, f);
  return f;
}

void Renderer::shapeCorners(const std::vector<robot::Pose>& X_WL, std::vector<Eigen::Vector3d>& corners) const {
  const Impl& m = *impl_;
  if (static_cast<int>(X_WL.size()) != m.link_count)
    throw RenderError("link poses: expected " + std::to_string(m.link_count) + ", got " +
                      std::to_string(X_WL.size()));
  for (const DrawShape& s : m.shapes) {
    const robot::Pose X = X_WL[static_cast<size_t>(s.link)] * s.X_LG;
    for (int c = 0; c < 8; ++c)
      corners.push_back(X * Eigen::Vector3d((c & 1) ? s.local_max.x() : s.local_min.x(),
                                            (c & 2) ? s.local_max.y() : s.local_min.y(),
                                            (c & 4) ? s.local_max.z() : s.local_min.z()));
  }
}

Aabb Renderer::bounds(const std::vector<robot::Pose>& X_WL) const {
  std::vector<Eigen::Vector3d> corners;
  shapeCorners(X_WL, corners);
  Aabb b;
  for (const Eigen::Vector3d& p : corners) b.extend(p);
  return b;
}

std::size_t Renderer::triangleCount() const { return impl_->triangles; }

const RenderOptions& Renderer::options() const { return impl_->options; }

const std::string& Renderer::glDescription() const { return impl_->context.description(); }

}  // namespace sim::render
