// The fast path works on the exact value of the double, v = m * 2^e, scaled by 10^k so that it has 17 or 18
// digits before the point: with m < 2^54 and 10^k <= 10^22 every product fits in 128 bits, so the value, and the
// bounds of the interval of decimals that read back as v (halfway to each neighbour), are exact fractions over
// 2^s. The shortest decimal is the multiple of the largest power of ten inside that interval; among those, the
// one nearest v. The rare cases that need more care (an exact tie, a power of two whose lower neighbour is
// nearer) are handed to std::to_chars, as are the magnitudes outside the fast path.
#include "scenes/shortest_double.h"

#include <charconv>
#include <cstdint>
#include <cstring>

namespace scenes {
namespace {

__extension__ using u128 = unsigned __int128;  // GCC and Clang

constexpr int kMaxScale = 22;  // the largest k: (2m + 1) * 10^k < 2^54 * 10^22 < 2^128

constexpr std::uint64_t kPow10[20] = {1ull,
                                      10ull,
                                      100ull,
                                      1000ull,
                                      10000ull,
                                      100000ull,
                                      1000000ull,
                                      10000000ull,
                                      100000000ull,
                                      1000000000ull,
                                      10000000000ull,
                                      100000000000ull,
                                      1000000000000ull,
                                      10000000000000ull,
                                      100000000000000ull,
                                      1000000000000000ull,
                                      10000000000000000ull,
                                      100000000000000000ull,
                                      1000000000000000000ull,
                                      10000000000000000000ull};

struct WidePowers {
  u128 values[kMaxScale + 1];
  constexpr WidePowers() : values() {
    u128 p = 1;
    for (int k = 0; k <= kMaxScale; ++k, p *= 10) values[k] = p;
  }
};
constexpr WidePowers kPow10Wide;

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

char* fallback(double v, char* out) { return std::to_chars(out, out + kShortestDoubleMaxChars, v).ptr; }

// writes the 8 decimal digits of x (x < 10^8, leading zeros written) at out[0, 8)
void writeEightDigits(std::uint32_t x, char* out) {
  const std::uint32_t high = x / 10000, low = x % 10000;  // two independent halves, pair by pair
  std::memcpy(out, kDigitPairs + 2 * (high / 100), 2);
  std::memcpy(out + 2, kDigitPairs + 2 * (high % 100), 2);
  std::memcpy(out + 4, kDigitPairs + 2 * (low / 100), 2);
  std::memcpy(out + 6, kDigitPairs + 2 * (low % 100), 2);
}

// the digits c (n of them, n <= 19) times 10^exp10, laid out as std::to_chars does: fixed or scientific, the
// shorter. The digits go right-aligned into a scratch block and are moved by copies of fixed size, which may write
// past the text's end (within kShortestDoubleBuffer).
char* layOut(std::uint64_t c, int n, int exp10, char* out) {
  char block[48];
  const auto last8 = static_cast<std::uint32_t>(c % 100000000);
  const std::uint64_t rest = c / 100000000;
  writeEightDigits(static_cast<std::uint32_t>(rest / 100000000), block);
  writeEightDigits(static_cast<std::uint32_t>(rest % 100000000), block + 8);
  writeEightDigits(last8, block + 16);
  const char* digits = block + 24 - n;  // digits[0, n); what follows is scratch

  const int sci_exp = n - 1 + exp10;
  const int sci_exp_abs = sci_exp < 0 ? -sci_exp : sci_exp;
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (sci_exp_abs >= 100 ? 3 : 2);
  const int point = n + exp10;  // digits before the decimal point
  const int fixed_len = exp10 >= 0 ? n + exp10 : point > 0 ? n + 1 : 2 - point + n;
  if (fixed_len <= sci_len) {
    if (exp10 >= 0) {  // an integer below 2^53: n + exp10 <= 16
      std::memcpy(out, digits, 16);
      std::memset(out + n, '0', 16);
    } else if (point > 0) {
      std::memcpy(out, digits, 24);
      out[point] = '.';
      std::memcpy(out + point + 1, digits + point, 24);
    } else {  // -point < 8: the fast path's values are 1e-6 and more
      std::memcpy(out, "0.0000000", 8);
      std::memcpy(out + 2 - point, digits, 24);
    }
    return out + fixed_len;
  }
  out[0] = digits[0];
  char* p = out + 1;
  if (n > 1) {
    *p++ = '.';
    std::memcpy(p, digits + 1, 24);
    p += n - 1;
  }
  *p++ = 'e';
  *p++ = sci_exp < 0 ? '-' : '+';
  if (sci_exp_abs >= 100) *p++ = static_cast<char>('0' + sci_exp_abs / 100);
  std::memcpy(p, kDigitPairs + 2 * (sci_exp_abs % 100), 2);
  return p + 2;
}

}  // namespace

char* writeShortest(double v, char* out) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  const int e = biased - 1075;  // v = m * 2^e
  // not for: zero, subnormals, infinities and NaN (biased 0 or 2047), integers of 2^53 and more (e >= 0), and
  // powers of two (fraction 0), whose interval is lopsided
  if (biased == 0 || e >= 0 || fraction == 0) return fallback(v, out);
  const std::uint64_t m = fraction | (std::uint64_t{1} << 52);
  // d = floor(log10(2^(e + 52))) <= log10|v| < d + 2; scaling by 10^(16 - d) puts |v| in [10^16, 2 * 10^17)
  const int d = ((e + 52) * 78913) >> 18;
  const int k = 16 - d;
  if (k > kMaxScale) return fallback(v, out);
  const int s = 1 - e;  // everything below is over 2^s: the value is 2m * 10^k / 2^s
  if (s > 127) return fallback(v, out);
  const u128 scale = kPow10Wide.values[k];
  const u128 value = u128{2 * m} * scale;
  const u128 upper = value + scale, lower = value - scale;  // halfway to the neighbours
  const u128 mask = (u128{1} << s) - 1;
  const bool inclusive = (m & 1) == 0;  // a decimal halfway reads back as the even neighbour
  auto hi = static_cast<std::uint64_t>(upper >> s);
  if ((upper & mask) == 0 && !inclusive) --hi;
  auto lo = static_cast<std::uint64_t>(lower >> s);
  if ((lower & mask) != 0 || !inclusive) ++lo;
  // the largest power of ten with a multiple in [lo, hi], dropping the value's digits along the way: c is the
  // value over 10^p rounded down, `dropped` the last digit dropped, `below` whether anything after it is nonzero
  auto c = static_cast<std::uint64_t>(value >> s);
  bool below = (value & mask) != 0;
  int dropped = 0, p = 0;
  for (;;) {
    const std::uint64_t lo_next = (lo + 9) / 10, hi_next = hi / 10;
    if (lo_next > hi_next) break;
    lo = lo_next;
    hi = hi_next;
    below = below || dropped != 0;
    dropped = static_cast<int>(c % 10);
    c /= 10;
    ++p;
  }
  // the multiple nearest the value
  if (p == 0) {
    const u128 part = value & mask, half = u128{1} << (s - 1);
    if (part == half) return fallback(v, out);
    if (part > half) ++c;
  } else {
    if (dropped == 5 && !below) return fallback(v, out);
    if (dropped >= 5) ++c;
  }
  if (c < lo || c > hi) return fallback(v, out);
  if ((bits >> 63) != 0) *out++ = '-';
  int n = 17 - p;  // the scaled value has 17 or 18 digits, one more if rounding carried
  while (n < 19 && c >= kPow10[n]) ++n;
  return layOut(c, n, p - k, out);
}

}  // namespace scenes
