// Indexed triangle meshes with vertex normals and texture coordinates: what mesh files are read into and what
// the renderer draws.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mesh {

/// An indexed triangle mesh with one normal per vertex. Coordinates in metres in the shape frame G.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  ///< vertex positions, metres
  std::vector<Eigen::Vector3f> normals;    ///< unit vertex normals, one per position
  std::vector<std::uint32_t> indices;      ///< three per triangle, counter-clockwise seen from outside
  /// texture coordinates, one per position, or none: (0, 0) at the image's bottom left corner, (1, 1) at its top
  /// right
  std::vector<Eigen::Vector2f> uvs;
  bool closed = true;  ///< true when the surface is closed and consistently wound (back faces may be culled)

  /// The number of triangles.
  std::size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace mesh
