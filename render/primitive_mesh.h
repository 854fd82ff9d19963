// Triangle meshes of the primitive shapes, in the shape's own frame G (cylinders and capsules along z,
// centred at G), with outward normals, counter-clockwise seen from outside.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/model.h"

namespace render {

/// An indexed triangle mesh with one normal per vertex. Coordinates in metres in the shape frame G.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  ///< vertex positions, metres
  std::vector<Eigen::Vector3f> normals;    ///< unit vertex normals, one per position
  std::vector<std::uint32_t> indices;      ///< three per triangle, counter-clockwise seen from outside
  std::vector<Eigen::Vector2f> uvs;        ///< texture coordinates, one per position, or none
  bool closed = true;  ///< true when the surface is closed and consistently wound (back faces may be culled)

  /// The number of triangles.
  std::size_t triangleCount() const { return indices.size() / 3; }
};

/// Tessellation of the curved primitives.
struct TessellationDef {
  int segments = 40;  ///< divisions around the z axis (cylinders, capsules, spheres), at least 8
  int rings = 10;     ///< divisions of a quarter circle from equator to pole (spheres, capsule caps), at least 2
};

/// A box of full edge lengths `size` (metres), flat-shaded.
TriangleMesh boxMesh(const Eigen::Vector3d& size);
/// A sphere of `radius` metres, smooth-shaded.
TriangleMesh sphereMesh(double radius, const TessellationDef& t = {});
/// A cylinder along z of `radius` and `length` metres: a smooth side and two flat caps.
TriangleMesh cylinderMesh(double radius, double length, const TessellationDef& t = {});
/// A capsule along z: a cylinder of `length` capped by hemispheres of `radius` (metres), one smooth surface.
TriangleMesh capsuleMesh(double radius, double length, const TessellationDef& t = {});
/// The mesh of a primitive geometry (box, cylinder, sphere, capsule). @throws RenderError for a Mesh geometry.
TriangleMesh primitiveMesh(const robot::Geometry& g, const TessellationDef& t = {});

}  // namespace render
