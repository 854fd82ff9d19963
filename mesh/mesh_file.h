// Mesh files of URDF visuals: their names resolved as ROS resolves them (robot/urdf/resource_path.h), and their
// triangles read through assimp (STL, OBJ, Collada, glTF).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "io/located_error.h"
#include "mesh/triangle_mesh.h"
#include "robot/model/model.h"

namespace mesh {

using image::RgbImage;

/// A mesh file that cannot be found or read: the one-line message names the file and what is wrong with it.
class MeshError : public io::LocatedError {
 public:
  using io::LocatedError::LocatedError;
};

/// The largest mesh file read, bytes.
inline constexpr std::size_t kMaxMeshFileBytes = 256u << 20;

/// Resolves a mesh file name as a URDF writes it against `robot_folder` (the folder of the URDF file) through
/// robot::resolveResource: package:// through the package search path and the folder's ancestors, "file://PATH",
/// absolute and relative paths (".." allowed) as they are, relative ones from robot_folder.
/// @throws MeshError naming the file name and every place looked in when no file is found.
std::string resolveMeshPath(const std::string& filename, const std::string& robot_folder);

/// The file of a mesh geometry: the path the URDF loader resolved it to, else `filename` resolved against
/// `robot_folder` (a model built in code). @throws MeshError when the loader found no file (its places looked
/// in) or the name resolves to none.
std::string meshFileOf(const robot::Geometry& mesh, const std::string& robot_folder);

/// The triangles of a mesh file that share one material.
struct MeshPart {
  /// The triangles; their uvs are the file's texture coordinates when every vertex of the part has them (even
  /// without a texture of its own: a URDF material's texture may use them), else none.
  TriangleMesh mesh;
  std::optional<Eigen::Vector3d> diffuse;  ///< the material's diffuse colour, each channel in [0, 1]; none for
                                           ///< a file that names no material of its own (STL, OBJ without .mtl)
  /// The material's diffuse texture: an image file (PNG or JPEG), absolute; or, for an image the mesh file holds
  /// itself, the mesh's path followed by "*" and the image's index in the file ("/m/quad.glb*0"), which only names
  /// it (its pixels are in texture_pixels); "" for none, and for a part without texture coordinates.
  std::string texture;
  /// The pixels of an image the mesh file holds itself (8-bit RGB, rows top to bottom), shared by the parts that
  /// use it; null for none or an image file, which is read when drawn.
  std::shared_ptr<const RgbImage> texture_pixels;
};

/// Reads the mesh file at `path` as loadMeshFile does, one part per material, with each material's diffuse colour
/// and texture: Collada files carry their materials, OBJ files name a .mtl, glTF files hold theirs; the files they
/// name (the .mtl, the images, a .gltf's buffers) are read only from the mesh's own folder and below. Images the
/// file embeds (assimp's "*N" textures, such as a .glb's images) are decoded: compressed ones as PNG or JPEG (any
/// other format leaves the part untextured, as an image file of another format does), uncompressed texels as they
/// are.
/// @throws MeshError as loadMeshFile does, and naming an embedded PNG or JPEG image that does not decode.
std::vector<MeshPart> loadMeshParts(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// Reads the triangles of the mesh file at `path` (.stl, .obj, .dae, .gltf or .glb, at most kMaxMeshFileBytes) in
/// its own frame, coordinates multiplied per axis by `scale`; normals from the file, else generated per face.
/// Reads no texture; an OBJ's .mtl only from the mesh's folder and below.
/// @throws MeshError naming the path: an unsupported extension, a file that is not a mesh or has no triangles.
TriangleMesh loadMeshFile(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// The vertex positions of the mesh file at `path` as loadMeshFile reads them (metres, the mesh's own frame, scaled
/// per axis by `scale`): what the simulation's convex hulls are made of. @throws MeshError naming the file.
std::vector<Eigen::Vector3d> readMeshVertices(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace mesh
