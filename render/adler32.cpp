#include "render/adler32.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace render {
namespace {

constexpr std::uint64_t kBase = 65521;  // the largest prime below 2^16
constexpr std::size_t kChunk = 16;      // bytes summed side by side
// chunks per block: the 32-bit lanes' sum of running sums stays below 2040 C^2 / 2 < 2^32
constexpr std::size_t kChunksPerBlock = 1024;

}  // namespace

std::uint32_t updateAdler32(std::uint32_t adler, const std::uint8_t* p, std::size_t n) {
  std::uint64_t a = adler & 0xffff, b = adler >> 16;
#if defined(__SSE2__)
  // Over a block of C chunks of 16 bytes (k = 16 C), with S_c the sum of chunk c and x_t its byte t:
  // a' = a + sum S_c, b' = b + k a + 16 sum_c (C - 1 - c) S_c + sum_c sum_t (16 - t) x_t. The middle term is the
  // sum, over the chunks, of the chunks' sum before each.
  const __m128i zero = _mm_setzero_si128();
  const __m128i weights_lo = _mm_setr_epi16(16, 15, 14, 13, 12, 11, 10, 9);
  const __m128i weights_hi = _mm_setr_epi16(8, 7, 6, 5, 4, 3, 2, 1);
  auto sum32 = [](__m128i v) {
    alignas(16) std::uint32_t lanes[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), v);
    return std::uint64_t{lanes[0]} + lanes[1] + lanes[2] + lanes[3];
  };
  while (n >= kChunk) {
    const std::size_t chunks = std::min(n / kChunk, kChunksPerBlock);
    __m128i sums = zero, sums_before = zero, weighted = zero;
    for (std::size_t c = 0; c < chunks; ++c, p += kChunk) {
      const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
      sums_before = _mm_add_epi32(sums_before, sums);
      sums = _mm_add_epi32(sums, _mm_sad_epu8(x, zero));  // two sums of eight bytes, in lanes 0 and 2
      weighted = _mm_add_epi32(weighted, _mm_madd_epi16(_mm_unpacklo_epi8(x, zero), weights_lo));
      weighted = _mm_add_epi32(weighted, _mm_madd_epi16(_mm_unpackhi_epi8(x, zero), weights_hi));
    }
    const std::uint64_t k = chunks * kChunk;
    b = (b + k * a + kChunk * sum32(sums_before) + sum32(weighted)) % kBase;
    a = (a + sum32(sums)) % kBase;
    n -= k;
  }
#endif
  // the rest byte by byte, reduced at least every 4096 bytes (far below the 32-bit overflow of b)
  while (n > 0) {
    const std::size_t k = std::min<std::size_t>(n, 4096);
    for (std::size_t i = 0; i < k; ++i) {
      a += p[i];
      b += a;
    }
    a %= kBase;
    b %= kBase;
    p += k;
    n -= k;
  }
  return static_cast<std::uint32_t>(b << 16 | a);
}

}  // namespace render
