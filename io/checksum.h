// Checksums of outputs: FNV-1a (64 bit) over bytes and over whole files, so that a resumed run can tell an intact
// file from a damaged one of the same size.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace io {

/// FNV-1a's offset basis: the checksum of no bytes.
inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ull;

/// FNV-1a, 64 bit, of `bytes`, continuing from `h` (so that a file's checksum can be taken chunk by chunk).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1aOffset);

/// A file's size and checksum.
struct FileDigest {
  std::uint64_t bytes = 0;               ///< its size
  std::uint64_t fnv1a = kFnv1aOffset;    ///< fnv1a64 of its contents
  /// Adds the next chunk of the file.
  void add(std::string_view chunk) {
    bytes += chunk.size();
    fnv1a = fnv1a64(chunk, fnv1a);
  }
  bool operator==(const FileDigest& o) const { return bytes == o.bytes && fnv1a == o.fnv1a; }
};

/// The checksum as 16 lower-case hex digits.
std::string hexDigest(std::uint64_t h);

/// The size and checksum of the regular file at `path`, read in chunks; nothing when it cannot be read.
std::optional<FileDigest> digestFile(const std::string& path);

}  // namespace io
