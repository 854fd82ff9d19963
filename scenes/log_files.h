// The log files of one scene run, written while it runs: poses.csv, poses.jsonl and (if asked) joints.csv in
// the scene's folder, each complete or absent.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "io/checksum.h"
#include "scenes/pose_log.h"

namespace scenes {

/// A LogSink writing each stream to its file through an AtomicFileWriter: the chunks go to temporary files as
/// the run goes, commit() puts the finished files in place; dropped before commit(), it leaves nothing.
class LogFiles : public LogSink {
 public:
  /// Opens the temporary files in `folder` (created if missing); joints.csv only if `joint_states`,
  /// contacts.csv only if `contacts`.
  /// @throws OutputError naming the file.
  LogFiles(const std::string& folder, bool joint_states, bool contacts = false);

  /// Appends a chunk; after a failed write it keeps the first error and drops the rest.
  void write(LogStream stream, std::string_view text) noexcept override;
  /// Whether a write has failed.
  bool failed() const noexcept override { return !error_.empty(); }
  /// @throws OutputError with the first write error, if one failed.
  void checkWrites() const;
  /// Renames the finished files into place, in stream order, and returns their paths.
  /// @throws OutputError with the first write error, or naming the file that cannot be committed.
  std::vector<std::string> commit();
  /// Each file's name (in the folder) with the size and checksum of what was written to it, in stream order.
  std::vector<std::pair<std::string, io::FileDigest>> digests() const;

 private:
  std::unique_ptr<io::AtomicFileWriter> files_[kLogStreams];  // by LogStream; joints and contacts may be null
  io::FileDigest digests_[kLogStreams];  // of what each stream wrote
  std::string error_;
};

}  // namespace scenes
