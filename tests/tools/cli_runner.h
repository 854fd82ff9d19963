// Runs the robosandbox executable as a child process and captures what it prints, for the CLI tests.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tools_test {

/// What one run of the CLI gave back.
struct CliResult {
  int exit_code = -1;  ///< the process's exit status; -1 if it did not exit normally
  std::string out;     ///< everything written to stdout
  std::string err;     ///< everything written to stderr
};

/// Runs ROBOSANDBOX_CLI with `args` in the working directory `cwd` (empty: the current one), stdin empty.
CliResult runCli(const std::vector<std::string>& args, const std::string& cwd = "");
/// Runs the executable `exe` as runCli runs the CLI.
CliResult runProgram(const std::string& exe, const std::vector<std::string>& args, const std::string& cwd = "");

/// Runs ROBOSANDBOX_CLI with `args` as runCli does, but with files limited to `max_file_bytes` (RLIMIT_FSIZE,
/// SIGXFSZ ignored): a write past it fails with EFBIG, as on a full disk. The captured stdout and stderr are
/// limited too, so the run should print less than that.
CliResult runCliWithFileLimit(const std::vector<std::string>& args, std::size_t max_file_bytes);

/// A fresh empty directory under the system's temporary folder; removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// The directory's absolute path.
  const std::string& path() const { return path_; }
  /// Writes `text` to the file `name` in the directory and returns its path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::string path_;
};

/// The whole content of a file; throws std::runtime_error if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace tools_test
