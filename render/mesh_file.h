// Mesh files of URDF visuals: their names resolved as ROS resolves them (robot/resource_path.h), and their
// triangles read through assimp (STL, OBJ, Collada).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "robot/model.h"
#include "render/primitive_mesh.h"

namespace render {

/// The largest mesh file read, bytes.
inline constexpr std::size_t kMaxMeshFileBytes = 256u << 20;

/// Resolves a mesh file name as a URDF writes it against `robot_folder` (the folder of the URDF file) through
/// robot::resolveResource: package:// through the package search path and the folder's ancestors, "file://PATH",
/// absolute and relative paths (".." allowed) as they are, relative ones from robot_folder.
/// @throws RenderError naming the file name and every place looked in when no file is found.
std::string resolveMeshPath(const std::string& filename, const std::string& robot_folder);

/// The file of a mesh geometry: the path the URDF loader resolved it to, else `filename` resolved against
/// `robot_folder` (a model built in code). @throws RenderError when the loader found no file (its places looked
/// in) or the name resolves to none.
std::string meshFileOf(const robot::Geometry& mesh, const std::string& robot_folder);

/// The triangles of a mesh file that share one material.
struct MeshPart {
  TriangleMesh mesh;
  std::optional<Eigen::Vector3d> diffuse;  ///< the material's diffuse colour, each channel in [0, 1]; none for
                                           ///< a file that names no material of its own (STL, OBJ without .mtl)
  std::string texture;  ///< the material's diffuse texture image (PNG or JPEG), absolute; "" for none (the mesh
                        ///< then has no uvs either)
};

/// Reads the mesh file at `path` as loadMeshFile does, one part per material, with each material's diffuse colour
/// and texture: Collada files carry their materials, OBJ files name a .mtl; the files they name (the .mtl, the
/// images) are read only from the mesh's own folder and below.
/// @throws RenderError as loadMeshFile does.
std::vector<MeshPart> loadMeshParts(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// Reads the triangles of the mesh file at `path` (.stl, .obj or .dae, at most kMaxMeshFileBytes) in its own
/// frame, coordinates multiplied per axis by `scale`; normals from the file, else generated per face.
/// Reads no texture; an OBJ's .mtl only from the mesh's folder and below.
/// @throws RenderError naming the path: an unsupported extension, a file that is not a mesh or has no triangles.
TriangleMesh loadMeshFile(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace render
