// The renderer's state behind its interface: the GL context, the uploaded shapes, the framebuffers and the
// programs, compiled on first use. Internal to render: renderer.cpp sets it up, colour_pass.cpp draws the
// shaded image, label_pass.cpp the depth and label images.
#pragma once

#include <GL/gl.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "render/backdrop.h"
#include "render/backdrop_cache.h"
#include "render/gl_context.h"
#include "render/gl_program.h"
#include "render/gpu_mesh.h"
#include "render/light_frame.h"
#include "mesh/mesh_file.h"
#include "render/program_cache.h"
#include "render/renderer.h"
#include "render/render_targets.h"
#include "render/visual_look.h"

namespace render {

/// One visual: which body carries it (a link, or a prop after the links: its label - 1), where, how it looks.
struct DrawShape {
  int body = 0;                           ///< link index, or link count + prop index
  robot::Pose X_BG;                       ///< the shape frame G in the body frame
  int mesh = 0;                           ///< index into Renderer::Impl::meshes
  Eigen::Vector3d colour;                 ///< linear RGB in [0, 1]
  GLuint texture = 0;                     ///< a texture that gives the colour instead (its mesh has uvs), or 0
  Eigen::Vector3d local_min, local_max;   ///< bounds in G, metres
};

struct Renderer::Impl {
  RenderOptions options;
  GlContext context;
  ProgramCache program_cache{context.description()};
  int link_count = 0;
  std::vector<world::BodyDef> props;
  std::vector<GpuMesh> meshes;
  std::vector<DrawShape> shapes;
  std::map<std::string, GLuint> textures;  // texture images by PartLook::texture, each uploaded once
  std::size_t triangles = 0;
  RenderTargets targets;
  Backdrop backdrop;
  GLuint empty_vao = 0;  // for the resolve's screen triangle, which has no vertex data
  // compiled on first use: llvmpipe compiles each program at a cost, and many runs need only some
  std::optional<GlProgram> scene[2], ground_program[2], shadow, label, sky, resolve, composite;

  BackdropCache backdrops;  // the sky and unshadowed ground of the last few cameras

  // per frame, reused
  std::vector<Eigen::Matrix4d> X_WG;   // every shape in the world
  std::vector<Eigen::Vector3d> corners;
  std::vector<std::uint8_t> rgba_rows;  // the colour image as read back, before its alpha is dropped

  /// The program of the links and props, with or without the shadow lookup.
  GlProgram& sceneProgram(bool shadows);
  /// The program of the ground, with or without the shadow lookup.
  GlProgram& groundProgram(bool shadows);
  /// Uploads one shape of body `body` at X_BG in one colour (a prop).
  void addShape(int body, const robot::Pose& X_BG, const robot::Geometry& geometry, const Eigen::Vector3d& colour);
  /// Uploads a URDF visual of link `body`, its parts looking as visual_look.h decides, `palette` (linear RGB in
  /// [0, 1]) for a visual without a colour of its own or its URDF's.
  void addVisual(int body, const robot::Shape& visual, const Eigen::Vector3d& palette);
  // uploads triangles as one shape of `body`, coloured by `texture` when it is not 0
  void addTriangles(int body, const robot::Pose& X_BG, const TriangleMesh& tm, const Eigen::Vector3d& colour,
                    GLuint texture = 0);
  // the texture of a part's look (its image file, or the pixels its mesh file embeds), uploaded on first use
  // (mipmapped, repeating); throws RenderError naming an image file that cannot be read
  GLuint textureOf(const PartLook& look);
  /// Appends the corners of every shape's bounding box at X_WG to `out` (world, metres).
  void worldCorners(std::vector<Eigen::Vector3d>& out) const;
  /// Draws every shape with `p` bound; `labels` also sets u_label.
  void drawShapes(const GlProgram& p, bool labels);
  /// The shadow map, the colour pass and its resolve, read into `out`.
  void renderColour(const Camera& camera, RgbImage& out);
  /// The depth and label pass, read into the images asked for.
  void renderLabels(const Camera& camera, Frame& frame, bool depth, bool labels);
};

/// The camera's clip-from-world matrix with the image's rows upside down, so that GL's bottom-up framebuffer
/// rows read back top row first. Draw with glFrontFace(GL_CW) under it, since it mirrors the winding.
Eigen::Matrix4d flippedClipFromWorld(const Camera& camera);

}  // namespace render
