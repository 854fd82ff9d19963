#include "scenes/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace scenes {

namespace fs = std::filesystem;

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  const fs::path target(path_);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw OutputError(path_ + ": cannot create folder " + target.parent_path().string() + ": " + ec.message());
  }
  if (fs::is_directory(target, ec)) throw OutputError(path_ + ": is a directory");
  tmp_ = path_ + ".tmp.XXXXXX";
  fd_ = mkstemp(tmp_.data());
  if (fd_ < 0) throw OutputError(path_ + ": cannot write: " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(tmp_.c_str());
}

void AtomicFileWriter::fail(const char* what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  throw OutputError(path_ + ": " + what + ": " + std::strerror(err));
}

void AtomicFileWriter::append(std::string_view text) {
  if (fd_ < 0) throw OutputError(path_ + ": write after the file was closed");
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed", n < 0 ? errno : EIO);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void AtomicFileWriter::commit() {
  if (fd_ < 0) throw OutputError(path_ + ": committed twice");
  ::fchmod(fd_, 0644);
  if (::fsync(fd_) != 0) fail("write failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    throw OutputError(path_ + ": write failed: " + std::strerror(err));
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    throw OutputError(path_ + ": cannot rename into place: " + std::strerror(err));
  }
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFileWriter w(path);
  w.append(contents);
  w.commit();
}

void removeStaleTemporaries(const std::string& folder) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    // mkstemp's suffix: six characters after ".tmp."
    if (at != std::string::npos && at > 0 && name.size() == at + 5 + 6 && it->is_regular_file(ec))
      fs::remove(it->path(), ec);
  }
}

}  // namespace scenes
