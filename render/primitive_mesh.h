// Triangle meshes of the primitive shapes, in the shape's own frame G (cylinders and capsules along z,
// centred at G), with outward normals, counter-clockwise seen from outside, and texture coordinates.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/model/model.h"

namespace render {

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

/// Tessellation of the curved primitives.
struct TessellationDef {
  int segments = 40;  ///< divisions around the z axis (cylinders, capsules, spheres), at least 8
  int rings = 10;     ///< divisions of a quarter circle from equator to pole (spheres, capsule caps), at least 2
};

// Texture coordinates of the primitives: a box shows the whole image on each face, not mirrored seen from outside,
// its up along +z on the four sides and along +y on the top and bottom; spheres, cylinders and capsules wrap it
// once around z (u from 0 at +x, counter-clockwise seen from above) from v = 0 at the bottom to 1 at the top, in
// proportion to the length along the surface; a cylinder's caps show the image's square fitted around them, its up
// along +y.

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
