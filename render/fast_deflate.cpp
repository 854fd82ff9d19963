#include "render/fast_deflate.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "render/huffman_lengths.h"

namespace render {
namespace {

constexpr int kHashBits = 14;  // a 64 KB table: 15% faster than 128 KB, 0.4% more output on rendered frames
constexpr std::size_t kWindow = 32768;
constexpr std::size_t kMinMatch = 4, kMaxMatch = 258;
constexpr std::size_t kBlockSymbols = 1u << 15;
constexpr std::size_t kInsertedInMatch = 4;
constexpr std::uint32_t kMatchFlag = 1u << 31;

// RFC 1951 3.2.5: the length and distance codes' bases and extra bits
constexpr std::array<int, 29> kLengthBase = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                             31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<int, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                              2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<int, 30> kDistBase = {1,    2,    3,    4,    5,    7,    9,    13,    17,    25,
                                           33,   49,   65,   97,   129,  193,  257,  385,   513,   769,
                                           1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<int, 30> kDistExtra = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                            6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// the order in which the code length code's lengths are sent
constexpr std::array<int, 19> kCodeLengthOrder = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

// length - 3 -> length code - 257; distance - 1 -> distance code (below 256 directly, else by (d - 1) >> 7)
struct Tables {
  std::array<std::uint8_t, 256> length_code{};
  std::array<std::uint8_t, 512> dist_code{};
  Tables() {
    for (int c = 0; c < 29; ++c)
      for (int l = kLengthBase[c]; l < (c == 28 ? 259 : kLengthBase[c + 1]); ++l)
        length_code[static_cast<std::size_t>(l - 3)] = static_cast<std::uint8_t>(c);
    for (int c = 0; c < 30; ++c)
      for (int d = kDistBase[c] - 1; d < (c == 29 ? 32768 : kDistBase[c + 1] - 1); ++d)
        dist_code[static_cast<std::size_t>(d < 256 ? d : 256 + (d >> 7))] = static_cast<std::uint8_t>(c);
  }
  int distCode(std::uint32_t d) const { return dist_code[d < 256 ? d : 256 + (d >> 7)]; }
};
const Tables kTables;

std::uint32_t load32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

std::uint64_t load64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

std::uint32_t hash(std::uint32_t four_bytes) { return (four_bytes * 2654435761u) >> (32 - kHashBits); }

// the length of the common prefix of a and b, up to `max` bytes
std::size_t matchLength(const std::uint8_t* a, const std::uint8_t* b, std::size_t max) {
  std::size_t len = 0;
  while (len + 8 <= max) {
    const std::uint64_t x = load64(a + len) ^ load64(b + len);
    if (x) return len + static_cast<std::size_t>(__builtin_ctzll(x) >> 3);
    len += 8;
  }
  while (len < max && a[len] == b[len]) ++len;
  return len;
}

}  // namespace

// LSB-first bit output into memory sized by bound(), which leaves room for put()'s eight-byte stores
struct FastDeflate::Writer {
  std::uint8_t* p;
  std::uint64_t acc = 0;
  int bits = 0;  // below 8 between calls

  // count <= 56 bits of `value` (nothing above them set); stores the whole bytes at once, without a branch
  void put(std::uint64_t value, int count) {
    acc |= value << bits;
    bits += count;
    std::memcpy(p, &acc, 8);
    p += bits >> 3;
    acc >>= bits & ~7;
    bits &= 7;
  }
  void alignToByte() {
    while (bits > 0) {
      *p++ = static_cast<std::uint8_t>(acc);
      acc >>= 8;
      bits -= 8;
    }
    acc = 0;
    bits = 0;
  }
  // stored blocks of in[0..n), the last of them final when `final`
  void stored(const std::uint8_t* in, std::size_t n, bool final) {
    do {
      const std::size_t k = std::min<std::size_t>(n, 65535);
      n -= k;
      put(final && n == 0 ? 1 : 0, 3);
      alignToByte();
      const std::uint8_t header[4] = {static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(k >> 8),
                                      static_cast<std::uint8_t>(~k), static_cast<std::uint8_t>(~k >> 8)};
      std::memcpy(p, header, 4);
      if (k > 0) std::memcpy(p + 4, in, k);
      p += 4 + k;
      in += k;
    } while (n > 0);
  }
};

std::size_t FastDeflate::bound(std::size_t n) { return n + 10 * (n / 32768 + 2) + 64; }

void FastDeflate::flushBlock(Writer& w, const std::uint8_t* in, std::size_t begin, std::size_t end, bool final) {
  lit_freq_[256] = 1;  // end of block
  std::uint8_t lit_len[286], dist_len[30];
  huffmanLengths(lit_freq_, 286, 15, lit_len);
  huffmanLengths(dist_freq_, 30, 15, dist_len);
  int hlit = 286, hdist = 30;
  while (hlit > 257 && lit_len[hlit - 1] == 0) --hlit;
  while (hdist > 1 && dist_len[hdist - 1] == 0) --hdist;

  // the code lengths, run-length coded: (symbol, extra value) pairs
  std::uint8_t all[286 + 30];
  std::memcpy(all, lit_len, static_cast<std::size_t>(hlit));
  std::memcpy(all + hlit, dist_len, static_cast<std::size_t>(hdist));
  const int total = hlit + hdist;
  std::uint8_t rle_sym[286 + 30], rle_extra[286 + 30];
  int rle = 0;
  std::uint32_t cl_freq[19] = {};
  for (int i = 0; i < total;) {
    const std::uint8_t l = all[i];
    int run = 1;
    while (i + run < total && all[i + run] == l) ++run;
    i += run;
    if (l == 0) {
      while (run >= 11) {
        const int k = std::min(run, 138);
        rle_sym[rle] = 18, rle_extra[rle++] = static_cast<std::uint8_t>(k - 11), run -= k;
      }
      if (run >= 3) rle_sym[rle] = 17, rle_extra[rle++] = static_cast<std::uint8_t>(run - 3), run = 0;
    } else {
      rle_sym[rle] = l, rle_extra[rle++] = 0, --run;
      while (run >= 3) {
        const int k = std::min(run, 6);
        rle_sym[rle] = 16, rle_extra[rle++] = static_cast<std::uint8_t>(k - 3), run -= k;
      }
    }
    while (run-- > 0) rle_sym[rle] = l, rle_extra[rle++] = 0;
  }
  for (int i = 0; i < rle; ++i) ++cl_freq[rle_sym[i]];
  std::uint8_t cl_len[19];
  huffmanLengths(cl_freq, 19, 7, cl_len);
  int hclen = 19;
  while (hclen > 4 && cl_len[kCodeLengthOrder[static_cast<std::size_t>(hclen - 1)]] == 0) --hclen;

  // the dynamic block's size in bits against stored blocks'
  std::uint64_t bits = 3 + 5 + 5 + 4 + 3 * static_cast<std::uint64_t>(hclen);
  static constexpr int kClExtra[19] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 3, 7};
  for (int s = 0; s < 19; ++s) bits += static_cast<std::uint64_t>(cl_freq[s]) * (cl_len[s] + kClExtra[s]);
  for (int s = 0; s < 286; ++s)
    bits += static_cast<std::uint64_t>(lit_freq_[s]) *
            (lit_len[s] + (s > 256 ? kLengthExtra[static_cast<std::size_t>(s - 257)] : 0));
  for (int s = 0; s < 30; ++s)
    bits += static_cast<std::uint64_t>(dist_freq_[s]) * (dist_len[s] + kDistExtra[static_cast<std::size_t>(s)]);
  const std::size_t n = end - begin;
  const std::uint64_t stored_bits = 8 * (static_cast<std::uint64_t>(n) + 5 * (n / 65535 + 1)) + 7;
  if (bits >= stored_bits) {
    w.stored(in + begin, n, final);
  } else {
    std::uint16_t lit_code[286], dist_code[30], cl_code[19];
    canonicalCodes(lit_len, 286, lit_code);
    canonicalCodes(dist_len, 30, dist_code);
    canonicalCodes(cl_len, 19, cl_code);
    w.put(final ? 1 : 0, 1);
    w.put(2, 2);  // dynamic Huffman
    w.put(static_cast<std::uint32_t>(hlit - 257), 5);
    w.put(static_cast<std::uint32_t>(hdist - 1), 5);
    w.put(static_cast<std::uint32_t>(hclen - 4), 4);
    for (int i = 0; i < hclen; ++i) w.put(cl_len[kCodeLengthOrder[static_cast<std::size_t>(i)]], 3);
    for (int i = 0; i < rle; ++i) {
      const int s = rle_sym[i];
      w.put(cl_code[s], cl_len[s]);
      if (s >= 16) w.put(rle_extra[i], kClExtra[s]);
    }
    // every match length's code and extra bits as one value, and its bit count
    std::uint32_t length_value[256];
    std::uint8_t length_bits[256];
    for (std::uint32_t l = 0; l < 256; ++l) {
      const std::size_t lc = kTables.length_code[l];
      length_value[l] = lit_code[257 + lc] | (l + 3 - static_cast<std::uint32_t>(kLengthBase[lc])) << lit_len[257 + lc];
      length_bits[l] = static_cast<std::uint8_t>(lit_len[257 + lc] + kLengthExtra[lc]);
    }
    for (const std::uint32_t sym : syms_) {
      if (!(sym & kMatchFlag)) {
        w.put(lit_code[sym], lit_len[sym]);
        continue;
      }
      // the length's and the distance's codes with their extra bits, at most 20 + 28 bits, in one put
      const std::uint32_t l = (sym >> 16) & 0xff, d = sym & 0xffff;
      const auto dc = static_cast<std::size_t>(kTables.distCode(d));
      const std::uint64_t dist =
          dist_code[dc] | (d + 1 - static_cast<std::uint32_t>(kDistBase[dc])) << dist_len[dc];
      w.put(length_value[l] | dist << length_bits[l], length_bits[l] + dist_len[dc] + kDistExtra[dc]);
    }
    w.put(lit_code[256], lit_len[256]);
  }
  syms_.clear();
  std::memset(lit_freq_, 0, sizeof lit_freq_);
  std::memset(dist_freq_, 0, sizeof dist_freq_);
}

void FastDeflate::reserve(std::size_t n) {
  head_.reserve(std::size_t{1} << kHashBits);
  syms_.reserve(kBlockSymbols);
  if (buffer_.size() < bound(n)) buffer_.resize(bound(n));  // grows once: zero-filling it per call would cost
}

void FastDeflate::compress(const std::uint8_t* in, std::size_t n, bool last, std::string& out) {
  reserve(n);  // nothing to do if reserved before
  head_.assign(std::size_t{1} << kHashBits, -1);
  syms_.clear();
  std::memset(lit_freq_, 0, sizeof lit_freq_);
  std::memset(dist_freq_, 0, sizeof dist_freq_);
  Writer w{buffer_.data()};
  std::size_t i = 0, block = 0;
  while (i < n) {
    if (syms_.size() == kBlockSymbols) {
      flushBlock(w, in, block, i, false);
      block = i;
    }
    if (i + kMinMatch <= n) {
      const std::uint32_t v = load32(in + i);
      const std::uint32_t h = hash(v);
      const std::int32_t cand = head_[h];
      head_[h] = static_cast<std::int32_t>(i);
      if (cand >= 0 && i - static_cast<std::size_t>(cand) <= kWindow && load32(in + cand) == v) {
        const std::size_t len = kMinMatch + matchLength(in + cand + kMinMatch, in + i + kMinMatch,
                                                        std::min(kMaxMatch, n - i) - kMinMatch);
        const auto d = static_cast<std::uint32_t>(i - static_cast<std::size_t>(cand) - 1);
        syms_.push_back(kMatchFlag | static_cast<std::uint32_t>(len - 3) << 16 | d);
        ++lit_freq_[257 + kTables.length_code[len - 3]];
        ++dist_freq_[kTables.distCode(d)];
        // the match's first positions into the hash too: 7% less output on rendered frames for 2% more time (8 of
        // them would save 2% more for 10% more time)
        for (std::size_t k = 1; k <= kInsertedInMatch && k < len && i + k + kMinMatch <= n; ++k)
          head_[hash(load32(in + i + k))] = static_cast<std::int32_t>(i + k);
        i += len;
        continue;
      }
    }
    syms_.push_back(in[i]);
    ++lit_freq_[in[i]];
    ++i;
  }
  if (!syms_.empty() || last) flushBlock(w, in, block, n, last);
  if (!last) {
    w.put(0, 3);  // an empty stored block, not final: the stream goes on on a byte boundary
    w.alignToByte();
    const std::uint8_t empty[4] = {0, 0, 0xff, 0xff};
    std::memcpy(w.p, empty, 4);
    w.p += 4;
  }
  w.alignToByte();
  out.append(reinterpret_cast<const char*>(buffer_.data()), static_cast<std::size_t>(w.p - buffer_.data()));
}

}  // namespace render
