// Disk-backed stores for a batch's per-scene data (its scene list, names, reports), so that a batch's memory does
// not grow with its number of scenes: unlinked temporary files under $TMPDIR, gone when the process ends.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace scenes {

/// An unlinked temporary file, read and written at given offsets (pread/pwrite, safe from several threads).
class SpoolFile {
 public:
  /// Makes the file in fs::temp_directory_path() and unlinks it at once. @throws io::OutputError.
  SpoolFile();
  ~SpoolFile();
  SpoolFile(const SpoolFile&) = delete;
  SpoolFile& operator=(const SpoolFile&) = delete;
  /// Writes `n` bytes at `offset`. @throws io::OutputError (a full disk).
  void writeAt(std::uint64_t offset, const void* data, std::size_t n) const;
  /// Reads up to `n` bytes at `offset`; returns how many there were (fewer past the end, zeros in holes).
  std::size_t readAt(std::uint64_t offset, void* data, std::size_t n) const;

 private:
  int fd_ = -1;
};

/// Records of any length addressed by an index, each put once, in any order and from any thread.
class RecordSpool {
 public:
  /// Puts record `i`. @throws io::OutputError.
  void put(std::size_t i, const std::string& bytes);
  /// Record `i`; empty if it was never put.
  std::string get(std::size_t i) const;
  /// Whether record `i` was put.
  bool has(std::size_t i) const;
  /// One more than the highest index put (0 if none).
  std::size_t size() const;

 private:
  SpoolFile data_, index_;  // the records end to end; per index its offset and length + 1 (0: none)
  mutable std::mutex mutex_;
  std::uint64_t end_ = 0;
  std::size_t size_ = 0;
};

/// A set of names held on disk, each with the index of the first scene that claimed it: an open-addressing table
/// of 64-bit hashes sized for a known number of names, the names themselves in a RecordSpool.
class NameTable {
 public:
  /// A table for at most `capacity` names.
  explicit NameTable(std::size_t capacity);
  /// Claims `name` for scene `i`: returns `i` if the name is new, else the index of the scene that has it.
  /// Not thread-safe: the caller claims in the order it wants the first to win.
  std::size_t claim(const std::string& name, std::size_t i);

 private:
  std::uint64_t slots_;  // a power of two, at least twice the capacity
  SpoolFile table_;      // per slot: the name's hash (0: empty) and its index in names_
  RecordSpool names_;    // per claim: the scene index and the name
  std::size_t count_ = 0;
};

}  // namespace scenes
