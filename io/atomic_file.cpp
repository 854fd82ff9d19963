#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace io {

namespace fs = std::filesystem;

namespace {

// the process's file mode creation mask, read once (umask() can only be read by setting it)
mode_t processUmask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  return mask;
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path, ExistingPath existing) : path_(std::move(path)) {
  if (path_.empty()) throw OutputError("output path: expected a file name, got an empty one");
  // "dir/", "dir/." or "..": a folder's name, not a file's (before any parent folder is made for it)
  const std::string last = fs::path(path_).filename().string();
  if (last.empty() || last == "." || last == "..")
    throw OutputError(path_ + ": names a folder; expected a file name (such as " +
                      (fs::path(path_) / "out.png").lexically_normal().string() + ")");
  std::error_code ec;
  if (existing == ExistingPath::Replace) {
    openReplacing();
    return;
  }
  // where the bytes go: the process's own standard output or error, by whatever name, through that descriptor;
  // a character device or a FIFO straight into (not renamed over: /dev/null stays a device); a regular file,
  // through any symbolic links to it, by a temporary file renamed over it (the links stay)
  fs::path target(path_);
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw OutputError(path_ + ": is a directory");
    for (int own : {STDOUT_FILENO, STDERR_FILENO}) {
      struct stat o {};
      if (::fstat(own, &o) == 0 && o.st_dev == st.st_dev && o.st_ino == st.st_ino) {
        // so that the bytes and what the process prints around them stay in order
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        fd_ = ::fcntl(own, F_DUPFD_CLOEXEC, 0);
        if (fd_ < 0) throw OutputError(path_ + ": cannot write: " + std::strerror(errno));
        direct_ = true;
        return;
      }
    }
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      // without a reader, opening a FIFO would wait for one: refuse instead
      fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
      if (fd_ < 0)
        throw OutputError(path_ + ": cannot write: " +
                          (errno == ENXIO ? "no process reads the FIFO" : std::strerror(errno)));
      ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
      direct_ = true;
      return;
    }
    if (!S_ISREG(st.st_mode))
      throw OutputError(path_ + ": is neither a regular file nor a character device or FIFO");
    target = fs::canonical(target, ec);
    if (ec) throw OutputError(path_ + ": cannot resolve: " + ec.message());
    mode_ = st.st_mode & 07777;  // the file it replaces keeps its permissions
  } else {
    // links to a file yet to be made, each relative to its own folder: make the file at the end of the chain
    for (int hops = 0;; ++hops) {
      struct stat lst {};
      if (::lstat(target.c_str(), &lst) != 0 || !S_ISLNK(lst.st_mode)) break;
      if (hops == 40) throw OutputError(path_ + ": cannot resolve: too many levels of symbolic links");
      const fs::path to = fs::read_symlink(target, ec);
      if (ec) throw OutputError(path_ + ": cannot resolve: " + ec.message());
      target = to.is_absolute() ? to : target.parent_path() / to;
    }
    mode_ = 0666 & ~processUmask();
  }
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw OutputError(path_ + ": cannot create folder " + target.parent_path().string() + ": " + ec.message());
  }
  target_ = target.string();
  tmp_ = target_ + ".tmp.XXXXXX";
  fd_ = mkstemp(tmp_.data());
  if (fd_ < 0) throw OutputError(path_ + ": cannot write: " + std::strerror(errno));
}

void AtomicFileWriter::openReplacing() {
  const fs::path target(path_);
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw OutputError(path_ + ": is a directory");
  const fs::path folder = target.parent_path();
  if (!folder.empty()) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw OutputError(path_ + ": cannot create folder " + folder.string() + ": " + ec.message());
  }
  mode_ = 0666 & ~processUmask();
  target_ = path_;  // the rename replaces a link, FIFO or device there, never what it points to
  tmp_ = target_ + ".tmp.XXXXXX";
  fd_ = mkstemp(tmp_.data());
  if (fd_ < 0) throw OutputError(path_ + ": cannot write: " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  if (!direct_) ::unlink(tmp_.c_str());
}

void AtomicFileWriter::fail(const char* what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!direct_) ::unlink(tmp_.c_str());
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
  if (direct_) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw OutputError(path_ + ": write failed: " + std::strerror(errno));
    return;
  }
  ::fchmod(fd_, mode_);
  if (::fsync(fd_) != 0) fail("write failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    throw OutputError(path_ + ": write failed: " + std::strerror(err));
  }
  if (std::rename(tmp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    throw OutputError(path_ + ": cannot rename into place: " + std::strerror(err));
  }
}

void writeFileAtomically(const std::string& path, const std::string& contents, ExistingPath existing) {
  AtomicFileWriter w(path, existing);
  w.append(contents);
  w.commit();
}

void removeWrittenFile(const std::string& path) {
  std::error_code ec;
  if (fs::symlink_status(path, ec).type() == fs::file_type::regular) fs::remove(path, ec);
}

void removeStaleTemporaries(const std::string& folder) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    // mkstemp's (and mkdtemp's) suffix: six characters after ".tmp."
    if (at == std::string::npos || at == 0 || name.size() != at + 5 + 6) continue;
    if (it->is_symlink(ec)) continue;
    if (it->is_regular_file(ec))
      fs::remove(it->path(), ec);
    else if (it->is_directory(ec))
      fs::remove_all(it->path(), ec);  // a folder a killed run was writing in
  }
}

}  // namespace io
