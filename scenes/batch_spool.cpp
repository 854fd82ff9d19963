// Disk-backed stores of a batch: unlinked temporary files written and read at offsets.
#include "scenes/batch_spool.h"

#include <fcntl.h>
#include <stdlib.h>  // mkstemp
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "io/atomic_file.h"
#include "io/checksum.h"

namespace scenes {
namespace {

namespace fs = std::filesystem;

void put64(char* at, std::uint64_t v) { std::memcpy(at, &v, sizeof v); }
std::uint64_t get64(const char* at) {
  std::uint64_t v;
  std::memcpy(&v, at, sizeof v);
  return v;
}

}  // namespace

SpoolFile::SpoolFile() {
  std::error_code ec;
  const fs::path folder = fs::temp_directory_path(ec);
  std::string path = ((ec ? fs::path("/tmp") : folder) / "robosandbox_batch_XXXXXX").string();
  fd_ = ::mkstemp(path.data());
  if (fd_ < 0)
    throw io::OutputError(path + ": cannot make a temporary file for the batch (set TMPDIR to another folder): " + std::strerror(errno));
  ::unlink(path.c_str());  // gone with the process, however it ends
}

SpoolFile::~SpoolFile() {
  if (fd_ >= 0) ::close(fd_);
}

void SpoolFile::writeAt(std::uint64_t offset, const void* data, std::size_t n) const {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::pwrite(fd_, p, n, static_cast<off_t>(offset));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0)
      throw io::OutputError(std::string("the batch's temporary file (in $TMPDIR) cannot be written: ") +
                            std::strerror(w < 0 ? errno : ENOSPC));
    p += w;
    offset += static_cast<std::uint64_t>(w);
    n -= static_cast<std::size_t>(w);
  }
}

std::size_t SpoolFile::readAt(std::uint64_t offset, void* data, std::size_t n) const {
  char* p = static_cast<char*>(data);
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::pread(fd_, p + got, n - got, static_cast<off_t>(offset + got));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0)
      throw io::OutputError(std::string("the batch's temporary file (in $TMPDIR) cannot be read: ") +
                            std::strerror(errno));
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  return got;
}

void RecordSpool::put(std::size_t i, const std::string& bytes) {
  std::uint64_t offset;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    offset = end_;
    end_ += bytes.size();
    if (i + 1 > size_) size_ = i + 1;
  }
  data_.writeAt(offset, bytes.data(), bytes.size());
  char entry[16];
  put64(entry, offset);
  put64(entry + 8, bytes.size() + 1);
  index_.writeAt(static_cast<std::uint64_t>(i) * 16, entry, sizeof entry);
}

std::string RecordSpool::get(std::size_t i) const {
  char entry[16] = {};
  if (index_.readAt(static_cast<std::uint64_t>(i) * 16, entry, sizeof entry) != sizeof entry) return "";
  const std::uint64_t length = get64(entry + 8);
  if (length == 0) return "";
  std::string bytes(length - 1, '\0');
  if (data_.readAt(get64(entry), bytes.data(), bytes.size()) != bytes.size())
    throw io::OutputError("the batch's temporary file (in $TMPDIR) is shorter than written");
  return bytes;
}

bool RecordSpool::has(std::size_t i) const {
  char entry[16] = {};
  return index_.readAt(static_cast<std::uint64_t>(i) * 16, entry, sizeof entry) == sizeof entry &&
         get64(entry + 8) != 0;
}

std::size_t RecordSpool::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return size_;
}

NameTable::NameTable(std::size_t capacity) : slots_(64) {
  while (slots_ < 2 * static_cast<std::uint64_t>(capacity)) slots_ *= 2;
}

std::size_t NameTable::claim(const std::string& name, std::size_t i) {
  std::uint64_t hash = io::fnv1a64(name);
  if (hash == 0) hash = 1;  // 0 marks an empty slot
  for (std::uint64_t slot = hash & (slots_ - 1);; slot = (slot + 1) & (slots_ - 1)) {
    char entry[16] = {};
    table_.readAt(slot * 16, entry, sizeof entry);
    const std::uint64_t there = get64(entry);
    if (there == 0) {  // a new name
      // a table filled past its capacity (more names than promised) still works, only slower, until it is full
      if (count_ + 1 >= slots_) throw io::OutputError("the batch's table of scene names is full");
      std::string record(8, '\0');
      put64(record.data(), i);
      names_.put(count_, record + name);
      put64(entry, hash);
      put64(entry + 8, count_);
      table_.writeAt(slot * 16, entry, sizeof entry);
      ++count_;
      return i;
    }
    if (there != hash) continue;
    const std::string record = names_.get(get64(entry + 8));
    if (record.size() >= 8 && record.compare(8, std::string::npos, name) == 0) return get64(record.data());
  }
}

}  // namespace scenes
