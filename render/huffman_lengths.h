// Length-limited Huffman code lengths and their canonical codes, as deflate (RFC 1951) needs them. Internal to
// the PNG encoder.
#pragma once

#include <cstdint>

namespace render {

/// Fills lengths[0..n) with the bit lengths of a Huffman code for the symbol frequencies freqs[0..n) (n <= 320),
/// none longer than max_bits (<= 15): 0 for an unused symbol. When at most one symbol is used, symbols 0 and 1
/// (or the used one and another) get length 1, so that the code is always complete, as zlib's inflate requires.
void huffmanLengths(const std::uint32_t* freqs, int n, int max_bits, std::uint8_t* lengths);

/// Fills codes[0..n) with the canonical codes of lengths[0..n), bit-reversed for deflate's LSB-first bit order.
void canonicalCodes(const std::uint8_t* lengths, int n, std::uint16_t* codes);

}  // namespace render
