#include "io/bounded_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace io {
namespace {

std::string fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// closes a file descriptor on every path out
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string readBoundedFile(const std::string& path, std::size_t max_bytes, const std::string& kind) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) throw ReadError("no such file");
    throw ReadError(std::string("cannot access: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) throw ReadError("is " + fileKind(st.st_mode) + ", not a " + kind);
  const std::string limit = "the limit of " + std::to_string(max_bytes) + " bytes";
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw ReadError("file is " + std::to_string(st.st_size) + " bytes, larger than " + limit);

  // O_NONBLOCK: should the path have been swapped for a FIFO since stat(), open() must not wait for a writer
  Fd f{::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw ReadError(std::string("cannot open: ") + std::strerror(errno));
  struct stat fst {};
  if (::fstat(f.fd, &fst) != 0 || !S_ISREG(fst.st_mode) || fst.st_dev != st.st_dev || fst.st_ino != st.st_ino)
    throw ReadError("the file changed while it was opened");

  std::string data;
  data.reserve(static_cast<std::size_t>(fst.st_size));
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ReadError(std::string("cannot read: ") + std::strerror(errno));
    }
    if (n == 0) break;
    if (data.size() + static_cast<std::size_t>(n) > max_bytes) throw ReadError("file grew past " + limit + " while it was read");
    data.append(buf, static_cast<std::size_t>(n));
  }
  return data;
}

}  // namespace io
