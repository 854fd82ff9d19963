// An exclusive claim on an output folder for the life of one writer, so that two runs never write one folder at
// once: the second is refused at once instead of both deleting each other's files.
#pragma once

#include <string>

namespace io {

/// Holds an exclusive advisory lock (flock) on a folder, created if missing, until destroyed. The lock goes with
/// the process: a writer killed with kill -9 leaves nothing to clean up.
class FolderLock {
 public:
  /// @throws OutputError "FOLDER: another run is writing this folder" when another process (or another FolderLock
  /// of this one) holds it, or naming the reason when the folder cannot be made or opened.
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace io
