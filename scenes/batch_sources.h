// The scenes of a batch as given on the command line: files, folders searched for scene files in path order, and
// scene list files of one path a line, gathered into a list held on disk so that a million scenes take no memory.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

#include "scenes/batch_plan.h"
#include "scenes/batch_spool.h"

namespace scenes {

/// A batch's scenes that cannot be listed: a folder without a scene file, a scene list's missing file or bad
/// line. The message names the folder, or the list and its line ("list.txt:7: ...").
class SceneListError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The scenes of a batch in order, each a SceneSource, kept in a temporary file rather than in memory.
class SceneList {
 public:
  /// Keeps only the scenes of shard k of n (1 <= k <= n, selectShard's choice) among those added from now on.
  void keepShard(int k, int n);
  /// Appends `source`, unless a shard is kept that it is not in.
  void add(const SceneSource& source);
  /// The number of scenes added (and kept).
  std::size_t size() const { return size_; }
  /// Scene `i`, 0 <= i < size().
  SceneSource at(std::size_t i) const;

 private:
  RecordSpool records_;
  std::size_t size_ = 0;
  int shard_k_ = 1, shard_n_ = 1;
};

/// Whether a file of this name is a scene file when a folder is searched: it ends in ".yaml" or ".yml".
bool isSceneFileName(const std::string& name);

/// Calls `f` with the path of every scene file in `folder` and its subfolders (isSceneFileName, not a folder),
/// sorted by path, name by name in byte order, so that every machine gives the same order. Entries whose name
/// starts with '.' are left out, and symbolic links to folders are not followed. Memory stays bounded however
/// many files a folder holds (the names are sorted in runs on disk and merged).
/// @throws SceneListError naming the folder if it cannot be read or holds no scene file.
void forEachSceneFile(const std::string& folder, const std::function<void(const std::string&)>& f);

/// Adds a scene given on the command line: a folder's scene files (forEachSceneFile), else the file itself
/// (which need not exist yet: a missing file is that scene's error when the batch loads it).
/// @throws SceneListError for a folder without scene files.
void addSceneArgument(SceneList& list, const std::string& path);

/// The longest line a scene list may hold, bytes.
inline constexpr std::size_t kMaxSceneListLine = 4096;

/// Adds the scenes of a scene list file: one path a line, relative paths taken from the list file's folder;
/// spaces and tabs around a path, empty lines and lines starting with '#' are ignored; a line may name a folder,
/// which adds its scene files (forEachSceneFile). Read as a stream, so a list of any length takes no memory.
/// @throws SceneListError naming the list when it cannot be read or names no scene, and LIST:LINE for a path
/// that does not exist, a folder without scene files, or a line longer than kMaxSceneListLine bytes.
void addSceneListFile(SceneList& list, const std::string& list_file);

}  // namespace scenes
