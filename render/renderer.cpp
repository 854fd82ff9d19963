// The renderer's setup and interface: options and props checked, every visual uploaded once, poses turned into
// shape transforms per frame; the passes themselves are in colour_pass.cpp and label_pass.cpp.
#include "render/renderer.h"

#include <array>
#include <cmath>
#include <limits>

#include "mesh/mesh_file.h"
#include "image/texture_image.h"
#include "render/render_error.h"
#include "render/renderer_impl.h"
#include "render/shaders.h"
#include "render/visual_look.h"

namespace render {
namespace {

constexpr GLint kMeshTextureUnit = 3;  // after the colour pass's shadow map, samples and backdrop (0 to 2)

// colours for links whose visuals carry none: muted, distinct, pleasant on the grey ground
const std::array<Eigen::Vector3d, 8> kPalette = {{{0.90, 0.49, 0.20},
                                                  {0.22, 0.53, 0.80},
                                                  {0.35, 0.68, 0.36},
                                                  {0.80, 0.30, 0.33},
                                                  {0.55, 0.42, 0.75},
                                                  {0.85, 0.72, 0.26},
                                                  {0.30, 0.70, 0.72},
                                                  {0.60, 0.60, 0.62}}};

void validate(const RenderOptions& o) {
  if (o.samples != 1 && o.samples != 4)
    throw RenderError("render samples: expected 1 or 4, got " + std::to_string(o.samples));
  if (o.shadow_map_size < 256 || o.shadow_map_size > 8192)
    throw RenderError("render shadow_map_size: expected 256 to 8192 texels, got " +
                      std::to_string(o.shadow_map_size));
  if (!(std::isfinite(o.ground_half_size) && o.ground_half_size > 0.0))
    throw RenderError("render ground_half_size: expected a positive length in metres");
  if (!std::isfinite(o.ground_height)) throw RenderError("render ground_height: expected a finite height in metres");
  if (!o.to_light.allFinite() || !(o.to_light.z() > 1e-6 * o.to_light.norm()))
    throw RenderError("render to_light: expected a finite direction with z > 0");
}

void validate(const world::BodyDef& p) {
  const auto bad = [&](const std::string& why) { return RenderError("prop " + p.name + ": " + why); };
  const robot::Geometry& g = p.geometry;
  if (!p.rgba.allFinite() || (p.rgba.array() < 0.0).any() || (p.rgba.array() > 1.0).any())
    throw bad("expected rgba channels in [0, 1]");
  const bool sized = g.type == robot::GeometryType::Box      ? (g.box_size.array() > 0.0).all()
                     : g.type == robot::GeometryType::Mesh   ? true
                     : g.type == robot::GeometryType::Sphere ? g.radius > 0.0
                                                             : g.radius > 0.0 && g.length >= 0.0;
  if (!sized || !g.box_size.allFinite() || !std::isfinite(g.radius) || !std::isfinite(g.length))
    throw bad("expected a positive, finite size in metres");
}

void checkPoseCounts(std::size_t links, std::size_t expected_links, std::size_t props, std::size_t expected_props) {
  if (links != expected_links)
    throw RenderError("link poses: expected " + std::to_string(expected_links) + ", got " + std::to_string(links));
  if (props != expected_props)
    throw RenderError("prop poses: expected " + std::to_string(expected_props) + ", got " + std::to_string(props));
}

void appendCorners(const DrawShape& s, const Eigen::Matrix4d& X_WG, std::vector<Eigen::Vector3d>& out) {
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? s.local_max.x() : s.local_min.x(),
                                 (c & 2) ? s.local_max.y() : s.local_min.y(),
                                 (c & 4) ? s.local_max.z() : s.local_min.z());
    out.emplace_back(X_WG.block<3, 3>(0, 0) * corner + X_WG.block<3, 1>(0, 3));
  }
}

const std::vector<robot::Pose> kNoProps;

}  // namespace

Eigen::Matrix4d flippedClipFromWorld(const Camera& camera) {
  Eigen::Matrix4d m = camera.glClipFromWorld();
  m.row(1) = -m.row(1);
  return m;
}

GlProgram& Renderer::Impl::sceneProgram(bool shadows) {
  auto& p = scene[shadows ? 1 : 0];
  if (!p) {
    const std::string d = shadows ? "#define SHADOWS 1\n" : "#define SHADOWS 0\n";
    p.emplace("scene", shaders::kSceneVertex, shaders::withDefines(shaders::kSceneFragment, d).c_str(),
              &program_cache);
  }
  return *p;
}

GlProgram& Renderer::Impl::groundProgram(bool shadows) {
  auto& p = ground_program[shadows ? 1 : 0];
  if (!p) {
    const std::string d = shadows ? "#define SHADOWS 1\n" : "#define SHADOWS 0\n";
    p.emplace("ground", shaders::kGroundVertex, shaders::withDefines(shaders::kGroundFragment, d).c_str(),
              &program_cache);
  }
  return *p;
}

void Renderer::Impl::addShape(int body, const robot::Pose& X_BG, const robot::Geometry& geometry,
                              const Eigen::Vector3d& colour) {
  if (geometry.type == robot::GeometryType::Mesh) {
    addTriangles(body, X_BG, mesh::loadMeshFile(mesh::meshFileOf(geometry, options.robot_folder), geometry.mesh_scale), colour);
  } else {
    TriangleMesh tm = primitiveMesh(geometry, options.tessellation);
    tm.uvs.clear();  // untextured
    addTriangles(body, X_BG, tm, colour);
  }
}

void Renderer::Impl::addVisual(int body, const robot::Shape& visual, const Eigen::Vector3d& palette) {
  const std::string urdf_texture = urdfTextureFile(visual, options.robot_folder);
  const Eigen::Vector4d fallback(palette.x(), palette.y(), palette.z(), 1.0);
  const auto add = [&](TriangleMesh& tm, const PartLook& look) {
    if (look.texture.empty()) tm.uvs.clear();  // no texture to lay on: not uploaded
    addTriangles(body, visual.X_LG, tm, look.rgba.head<3>(), look.texture.empty() ? 0 : textureOf(look));
  };
  if (visual.geometry.type != robot::GeometryType::Mesh) {
    TriangleMesh tm = primitiveMesh(visual.geometry, options.tessellation);
    add(tm, primitiveLook(visual, urdf_texture, fallback));
    return;
  }
  const robot::Geometry& mesh = visual.geometry;
  if (!mesh.mesh_missing.empty()) return;  // found nowhere when loaded (a warning then): drawn without it, as RViz
  for (mesh::MeshPart& part : mesh::loadMeshParts(mesh::meshFileOf(mesh, options.robot_folder), mesh.mesh_scale))
    add(part.mesh, meshPartLook(part, visual, urdf_texture, fallback));
}

GLuint Renderer::Impl::textureOf(const PartLook& look) {
  const auto it = textures.find(look.texture);
  if (it != textures.end()) return it->second;
  RgbImage read;
  if (!look.texture_pixels) read = image::readTextureImage(look.texture);
  const RgbImage& image = look.texture_pixels ? *look.texture_pixels : read;
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE, image.pixels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  textures.emplace(look.texture, t);
  return t;
}

void Renderer::Impl::addTriangles(int body, const robot::Pose& X_BG, const TriangleMesh& tm,
                                  const Eigen::Vector3d& colour, GLuint texture) {
  DrawShape d;
  d.texture = texture;
  d.body = body;
  d.X_BG = X_BG;
  d.mesh = static_cast<int>(meshes.size());
  d.colour = colour;
  d.local_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  d.local_max = -d.local_min;
  for (const Eigen::Vector3f& p : tm.positions) {
    d.local_min = d.local_min.cwiseMin(p.cast<double>());
    d.local_max = d.local_max.cwiseMax(p.cast<double>());
  }
  triangles += tm.triangleCount();
  meshes.push_back(uploadMesh(tm));
  shapes.push_back(d);
}

void Renderer::Impl::worldCorners(std::vector<Eigen::Vector3d>& out) const {
  for (size_t i = 0; i < shapes.size(); ++i) appendCorners(shapes[i], X_WG[i], out);
}

void Renderer::Impl::drawShapes(const GlProgram& p, bool labels) {
  const GLint world_from_shape = p.uniform("u_world_from_shape"), normal = p.uniform("u_normal_to_world");
  const GLint colour = p.uniform("u_colour"), label_id = p.uniform("u_label");
  const GLint textured = p.uniform("u_textured");
  if (textured >= 0) {
    glUniform1i(p.uniform("u_texture"), kMeshTextureUnit);
    glActiveTexture(GL_TEXTURE0 + kMeshTextureUnit);
  }
  bool culling = false;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const DrawShape& s = shapes[i];
    const GpuMesh& g = meshes[static_cast<size_t>(s.mesh)];
    if (g.closed != culling) {
      culling = g.closed;
      if (culling)
        glEnable(GL_CULL_FACE);
      else
        glDisable(GL_CULL_FACE);
    }
    setUniform(world_from_shape, X_WG[i]);
    if (normal >= 0) setUniform(normal, Eigen::Matrix3d(X_WG[i].block<3, 3>(0, 0)));
    if (colour >= 0) setUniform(colour, s.colour);
    if (textured >= 0) {
      glUniform1i(textured, s.texture != 0);
      if (s.texture) glBindTexture(GL_TEXTURE_2D, s.texture);
    }
    if (labels) glUniform1ui(label_id, static_cast<GLuint>(s.body + 1));
    drawMesh(g, 0, g.count);
  }
  glDisable(GL_CULL_FACE);
  if (textured >= 0) {
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
  }
}

Renderer::Renderer(const robot::Model& model, const RenderOptions& options) : Renderer(model, {}, options) {}

Renderer::Renderer(const robot::Model& model, const std::vector<world::BodyDef>& props, const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  validate(options);
  Impl& m = *impl_;
  m.options = options;
  m.link_count = static_cast<int>(model.links().size());
  if (m.link_count + props.size() >= 65535)
    throw RenderError("model: expected fewer than 65535 links and props for 16-bit labels, got " +
                      std::to_string(m.link_count + props.size()));
  for (const world::BodyDef& p : props) validate(p);
  m.context.makeCurrent();
  // as RViz draws them (visual_look.h): a mesh's own materials, else the URDF's, else the link's palette colour
  for (int l = 0; l < m.link_count; ++l)
    for (const robot::Shape& s : model.links()[static_cast<size_t>(l)].visuals)
      m.addVisual(l, s, kPalette[static_cast<size_t>(l) % kPalette.size()]);
  for (size_t i = 0; i < props.size(); ++i)
    m.addShape(m.link_count + static_cast<int>(i), robot::Pose::identity(), props[i].geometry, props[i].rgba.head<3>());
  m.props = props;
  m.backdrop.create();
  glGenVertexArrays(1, &m.empty_vao);
  m.X_WG.resize(m.shapes.size());
  m.corners.reserve(8 * m.shapes.size());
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
  for (auto& [path, t] : m.textures) glDeleteTextures(1, &t);
  m.backdrop.release();
  m.backdrops.release();
  if (m.empty_vao) glDeleteVertexArrays(1, &m.empty_vao);
}

void Renderer::render(const std::vector<robot::Pose>& X_WL, const std::vector<robot::Pose>& X_WB,
                      const Camera& camera, const RenderOutputs& outputs, Frame& frame) {
  Impl& m = *impl_;
  checkPoseCounts(X_WL.size(), static_cast<size_t>(m.link_count), X_WB.size(), m.props.size());
  m.context.makeCurrent();
  for (size_t i = 0; i < m.shapes.size(); ++i) {
    const int b = m.shapes[i].body;
    const robot::Pose& X_WBody =
        b < m.link_count ? X_WL[static_cast<size_t>(b)] : X_WB[static_cast<size_t>(b - m.link_count)];
    m.X_WG[i] = (X_WBody * m.shapes[i].X_BG).matrix();
  }
  if (outputs.colour) m.renderColour(camera, frame.colour);
  if (outputs.depth || outputs.labels) m.renderLabels(camera, frame, outputs.depth, outputs.labels);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::render(const std::vector<robot::Pose>& X_WL, const Camera& camera, const RenderOutputs& outputs,
                      Frame& frame) {
  render(X_WL, kNoProps, camera, outputs, frame);
}

Frame Renderer::render(const std::vector<robot::Pose>& X_WL, const Camera& camera, const RenderOutputs& outputs) {
  Frame f;
  render(X_WL, camera, outputs, f);
  return f;
}

void Renderer::shapeCorners(const std::vector<robot::Pose>& X_WL, std::vector<Eigen::Vector3d>& corners) const {
  const Impl& m = *impl_;
  checkPoseCounts(X_WL.size(), static_cast<size_t>(m.link_count), 0, 0);
  for (const DrawShape& s : m.shapes)
    if (s.body < m.link_count) appendCorners(s, (X_WL[static_cast<size_t>(s.body)] * s.X_BG).matrix(), corners);
}

void Renderer::shapeCorners(const std::vector<robot::Pose>& X_WL, const std::vector<robot::Pose>& X_WB,
                            std::vector<Eigen::Vector3d>& corners) const {
  const Impl& m = *impl_;
  checkPoseCounts(X_WL.size(), static_cast<size_t>(m.link_count), X_WB.size(), m.props.size());
  shapeCorners(X_WL, corners);
  for (const DrawShape& s : m.shapes)
    if (s.body >= m.link_count)
      appendCorners(s, (X_WB[static_cast<size_t>(s.body - m.link_count)] * s.X_BG).matrix(), corners);
}

Aabb Renderer::bounds(const std::vector<robot::Pose>& X_WL) const {
  std::vector<Eigen::Vector3d> corners;
  shapeCorners(X_WL, corners);
  Aabb b;
  for (const Eigen::Vector3d& p : corners) b.extend(p);
  return b;
}

Aabb Renderer::bounds(const std::vector<robot::Pose>& X_WL, const std::vector<robot::Pose>& X_WB) const {
  std::vector<Eigen::Vector3d> corners;
  shapeCorners(X_WL, X_WB, corners);
  Aabb b;
  for (const Eigen::Vector3d& p : corners) b.extend(p);
  return b;
}

std::size_t Renderer::triangleCount() const { return impl_->triangles; }

const std::vector<world::BodyDef>& Renderer::props() const { return impl_->props; }

const RenderOptions& Renderer::options() const { return impl_->options; }

const std::string& Renderer::glDescription() const { return impl_->context.description(); }

}  // namespace render
