// Files that are complete or absent: written to a temporary name in the same folder, flushed, then renamed.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace io {

/// Thrown when an output file cannot be written; the message names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What an output path that is already there is taken for.
enum class ExistingPath {
  /// A file the user named (`-o FILE`): symbolic links are followed and the file, device or FIFO at the end is
  /// written (see AtomicFileWriter).
  FollowLinks,
  /// A file inside an output folder (`--out DIR`): whatever non-folder entry is at the path, a symbolic link, FIFO
  /// or device included, is replaced, never written through, so that nothing is written outside the output folder
  /// (the folder itself is the caller's to check: a scene's folder must be a real one, scenes/batch_runner.cpp).
  Replace,
};

/// A file written in pieces that is complete or absent: the pieces go to a temporary file beside `path`
/// ("PATH.tmp.XXXXXX"), which commit() flushes to disk and renames into place; a writer destroyed before its
/// commit (an error, an interruption) removes the temporary file. A symbolic link is written through: its target
/// is replaced (keeping its permissions; a new file gets 0666 less the umask), the link kept. The process's own
/// standard output or error, by whatever name (/dev/stdout, a link to it, the file it is redirected to), is
/// written through that descriptor; a character device or a FIFO (/dev/null, a named pipe with a reader) straight
/// into, as a rename would replace the device or miss the open file.
class AtomicFileWriter {
 public:
  /// Creates missing parent folders and the temporary file (opens the device or FIFO).
  /// @throws OutputError naming the path: an empty path, a folder, a FIFO nobody reads, a block device or socket.
  explicit AtomicFileWriter(std::string path, ExistingPath existing = ExistingPath::FollowLinks);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Appends `text` to the temporary file. @throws OutputError naming the path when the write fails.
  void append(std::string_view text);
  /// fsyncs the temporary file and renames it to the path; once only. @throws OutputError naming the path.
  void commit();
  /// The final path.
  const std::string& path() const { return path_; }

 private:
  // ExistingPath::Replace: checks the folder and opens the temporary file beside the path itself
  void openReplacing();
  // closes and removes the temporary file, then throws OutputError "PATH: WHAT: strerror(err)"
  [[noreturn]] void fail(const char* what, int err);
  std::string path_, target_, tmp_;  // as given; where the file lands (the link's target); the temporary file
  int fd_ = -1;
  bool direct_ = false;  // writing straight into a device or FIFO
  unsigned mode_ = 0644;  // the permissions the file gets
};

/// Writes `contents` to `path` atomically: a temporary file beside it, fsync, rename. On failure nothing is left
/// behind and OutputError names the path. Creates missing parent folders.
void writeFileAtomically(const std::string& path, const std::string& contents,
                         ExistingPath existing = ExistingPath::FollowLinks);

/// Takes back a file that writeFileAtomically wrote, as when a later one of a set fails: removes `path` if it is a
/// regular file; a device, a FIFO or a symbolic link (written through, not made) is left as it is.
void removeWrittenFile(const std::string& path);

/// Removes temporary files that writers killed before their commit (kill -9, a power cut) left in `folder`
/// ("NAME.tmp.XXXXXX"), and temporary folders of that name with what they hold (a run's staging folder); nothing
/// else is touched (a symbolic link of that name neither), and a missing folder is fine.
void removeStaleTemporaries(const std::string& folder);

}  // namespace io
