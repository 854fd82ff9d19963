// Mesh files of URDF visuals: their names resolved against the robot's folder (package:// and relative paths,
// never escaping it), and their triangles read through assimp (STL, OBJ, Collada).
#pragma once

#include <Eigen/Core>
#include <string>

#include "sim/render/primitive_mesh.h"

namespace sim::render {

/// The largest mesh file read, bytes.
inline constexpr std::size_t kMaxMeshFileBytes = 256u << 20;

/// Resolves a mesh file name as a URDF writes it against `robot_folder` (the folder of the URDF file):
/// "package://PKG/REST" is REST in the nearest folder named PKG among robot_folder and its ancestors, else
/// robot_folder/PKG/REST or robot_folder/REST, whichever exists; "file://PATH", absolute and relative paths are
/// taken as they are, relative ones from robot_folder. The file must exist and lie inside that package folder
/// (or robot_folder), symbolic links and ".." followed.
/// @throws RenderError naming the file name: no robot folder given, a path that escapes it, a missing file.
std::string resolveMeshPath(const std::string& filename, const std::string& robot_folder);

/// Reads the triangles of the mesh file at `path` (.stl, .obj or .dae, at most kMaxMeshFileBytes) in its own
/// frame, coordinates multiplied per axis by `scale`; normals from the file, else generated per face.
/// Reads that one file only (no material or texture files).
/// @throws RenderError naming the path: an unsupported extension, a file that is not a mesh or has no triangles.
TriangleMesh loadMeshFile(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace sim::render
