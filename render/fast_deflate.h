// A fast raw deflate (RFC 1951) encoder for filtered image rows: greedy matches found through a one-entry hash
// of four bytes, dynamic Huffman blocks (stored where those would be larger). On rendered images about twice as
// fast as zlib's level 1 and some 7% smaller; unlike libdeflate, it can end a piece of a stream on a byte boundary
// without finishing it, so that pieces compressed on several threads join into one stream. Internal to the PNG
// encoder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace render {

/// Compresses independent pieces of one deflate stream; keeps its tables from call to call (use one per thread).
class FastDeflate {
 public:
  /// Appends to `out` the deflate blocks of in[0..n), which refer to no byte before `in`. With `last` the final
  /// block ends the stream; otherwise the blocks end with an empty stored block (as zlib's sync flush), byte
  /// aligned, so that another piece may follow directly.
  void compress(const std::uint8_t* in, std::size_t n, bool last, std::string& out);

  /// Sizes the tables and buffers for pieces of up to `n` bytes, so that compress() then allocates nothing (call it
  /// on the thread whose heap should hold them).
  void reserve(std::size_t n);

  /// The most bytes compress() appends for `n` input bytes.
  static std::size_t bound(std::size_t n);

 private:
  struct Writer;
  void flushBlock(Writer& w, const std::uint8_t* in, std::size_t begin, std::size_t end, bool final);

  std::vector<std::int32_t> head_;    // hash of four bytes -> the latest position holding them, or -1
  std::vector<std::uint32_t> syms_;   // the current block: literals, or matches (flag, length - 3, distance - 1)
  std::vector<std::uint8_t> buffer_;  // the blocks as written, then appended to the output
  std::uint32_t lit_freq_[286] = {};  // literal/length symbol counts of the current block
  std::uint32_t dist_freq_[30] = {};  // distance symbol counts of the current block
};

}  // namespace render
