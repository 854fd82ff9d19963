// Resource names of robot files (mesh and texture file names in a URDF) resolved to files as ROS resolves them:
// package:// through the package search path, relative names against the URDF's folder.
#pragma once

#include <string>
#include <vector>

namespace robot {

/// Where package:// names are looked up, besides the URDF's own ancestors.
struct PackageSearch {
  /// Folders searched first, in order (--package-path, a scene's package_path): each is a package itself (its
  /// package.xml names the package, or the folder is named like it) or is searched below for one.
  std::vector<std::string> package_paths;
  /// Whether ROS_PACKAGE_PATH (folders searched below for a package.xml naming the package) and
  /// AMENT_PREFIX_PATH (PREFIX/share/PACKAGE) are searched after package_paths.
  bool use_environment = true;
};

/// The outcome of resolving one resource name.
struct ResolvedResource {
  std::string path;                 ///< the absolute path of the file found; empty when none was found
  std::vector<std::string> looked;  ///< every place looked in, in order (for the message when none was found)
  std::string problem;              ///< why nothing was found: "no such file", or a malformed name
};

/// Resolves a resource name as a URDF writes it, relative to `urdf_folder` (the folder of the URDF file; may be
/// empty for a robot not read from a file, then only absolute names and packages found through `search` resolve):
/// - "package://PKG/PATH": PATH inside package PKG, looked up in search.package_paths, ROS_PACKAGE_PATH,
///   AMENT_PREFIX_PATH (share/PKG), then urdf_folder's ancestors (nearest first) and the folders just below them
///   (a folder holding a package.xml whose <name> is PKG, or a folder named PKG); "package:///PKG/PATH" is read
///   as "package://PKG/PATH"; it and a package found nowhere fall back to PATH (PKG/PATH for three slashes)
///   relative to urdf_folder and its ancestors, as PyBullet reads them;
/// - "file://PATH", absolute paths and relative paths (".." allowed), relative ones from urdf_folder.
/// Never throws for a missing file: the result's `path` is then empty and `looked` lists where it was looked for.
/// Package folders found are kept for the process (thread-safe).
ResolvedResource resolveResource(const std::string& name, const std::string& urdf_folder,
                                 const PackageSearch& search = {});

/// The one-line explanation of a failed resolution: "not found (looked in A, B, C)" or the problem.
std::string describeMissing(const ResolvedResource& r);

}  // namespace robot
