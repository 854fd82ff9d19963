// Triangle meshes on the GL side: static link meshes (position and normal) and position-only meshes rebuilt
// every frame. Internal to the renderer; every call needs its GL context current.
#pragma once

#include <GL/gl.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/primitive_mesh.h"

namespace render {

/// An uploaded mesh: a vertex array with interleaved position and normal (locations 0 and 1), 32-bit indices.
struct GpuMesh {
  GLuint vao = 0;          ///< vertex array object
  GLuint vbo = 0;          ///< vertex buffer
  GLuint ebo = 0;          ///< index buffer
  GLsizei count = 0;       ///< number of indices
  bool closed = true;      ///< back faces may be culled
};

/// Uploads `mesh` once (static draw).
GpuMesh uploadMesh(const TriangleMesh& mesh);
/// Deletes the GL objects of `mesh` and zeroes it.
void releaseMesh(GpuMesh& mesh);
/// Draws `count` indices of `mesh` from index `first` as triangles.
void drawMesh(const GpuMesh& mesh, GLsizei first, GLsizei count);

/// A position-only mesh (location 0) whose vertices and indices are replaced by every upload.
class DynamicMesh {
 public:
  /// Creates the GL objects.
  void create();
  /// Replaces the contents (positions in metres or normalised device coordinates, three indices a triangle).
  void upload(const std::vector<Eigen::Vector3f>& positions, const std::vector<std::uint32_t>& indices);
  /// Binds the vertex array, for drawMesh-like calls through draw().
  void draw(GLsizei first, GLsizei count) const;
  /// Deletes the GL objects.
  void release();

 private:
  GpuMesh mesh_;
};

}  // namespace render
