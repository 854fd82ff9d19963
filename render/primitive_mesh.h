// Triangle meshes of the primitive shapes, in the shape's own frame G (cylinders and capsules along z,
// centred at G), with outward normals, counter-clockwise seen from outside, and texture coordinates.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "robot/model/model.h"

namespace render {

/// The triangle meshes the renderer draws (mesh/triangle_mesh.h).
using mesh::TriangleMesh;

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
