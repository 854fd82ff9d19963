// The Adler-32 checksum that ends a zlib stream (RFC 1950), sixteen bytes at a time. Internal to the
// PNG encoder.
#pragma once

#include <cstddef>
#include <cstdint>

namespace render {

/// The Adler-32 of the bytes whose checksum so far is `adler` (1 for none) followed by p[0..n); the same value
/// as zlib's adler32(adler, p, n), several times as fast (SSE2 where the compiler targets it).
std::uint32_t updateAdler32(std::uint32_t adler, const std::uint8_t* p, std::size_t n);

}  // namespace render
