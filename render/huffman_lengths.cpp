#include "render/huffman_lengths.h"

#include <algorithm>
#include <array>

namespace render {
namespace {

constexpr int kMaxSymbols = 320;

}  // namespace

void huffmanLengths(const std::uint32_t* freqs, int n, int max_bits, std::uint8_t* lengths) {
  // the used symbols, least frequent first (ties by symbol, so that the code is deterministic)
  std::array<std::uint32_t, kMaxSymbols> weight{};
  std::array<int, kMaxSymbols> order{};
  int m = 0;
  for (int s = 0; s < n; ++s) {
    lengths[s] = 0;
    weight[static_cast<std::size_t>(s)] = freqs[s];
    if (freqs[s] > 0) order[static_cast<std::size_t>(m++)] = s;
  }
  for (int s = 0; m < 2 && s < n; ++s)  // a complete code needs two symbols
    if (weight[static_cast<std::size_t>(s)] == 0) {
      weight[static_cast<std::size_t>(s)] = 1;
      order[static_cast<std::size_t>(m++)] = s;
    }
  std::sort(order.begin(), order.begin() + m, [&](int a, int b) {
    const auto wa = weight[static_cast<std::size_t>(a)], wb = weight[static_cast<std::size_t>(b)];
    return wa != wb ? wa < wb : a < b;
  });

  // two-queue Huffman: leaves 0..m-1 in order, internal nodes m.. in creation order (their weights ascend)
  std::array<std::uint64_t, 2 * kMaxSymbols> w{};
  std::array<int, 2 * kMaxSymbols> parent{};
  for (int i = 0; i < m; ++i)
    w[static_cast<std::size_t>(i)] = weight[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
  int leaf = 0, inner = m, next = m;
  auto take = [&] {
    if (leaf < m && (inner >= next || w[static_cast<std::size_t>(leaf)] <= w[static_cast<std::size_t>(inner)]))
      return leaf++;
    return inner++;
  };
  while (next < 2 * m - 1) {
    const int a = take(), b = take();
    w[static_cast<std::size_t>(next)] = w[static_cast<std::size_t>(a)] + w[static_cast<std::size_t>(b)];
    parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(b)] = next;
    ++next;
  }
  std::array<int, 2 * kMaxSymbols> depth{};
  depth[static_cast<std::size_t>(2 * m - 2)] = 0;
  for (int i = 2 * m - 3; i >= 0; --i)
    depth[static_cast<std::size_t>(i)] = depth[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])] + 1;

  // how many leaves have each length, clamped to max_bits and then made to fill the code space exactly
  std::array<int, 32> count{};
  for (int i = 0; i < m; ++i)
    ++count[static_cast<std::size_t>(std::min(depth[static_cast<std::size_t>(i)], max_bits))];
  const long full = 1L << max_bits;
  long kraft = 0;  // in units of 2^-max_bits
  for (int l = 1; l <= max_bits; ++l)
    kraft += static_cast<long>(count[static_cast<std::size_t>(l)]) << (max_bits - l);
  while (kraft > full) {  // lengthen the longest code that can still grow
    int l = max_bits - 1;
    while (count[static_cast<std::size_t>(l)] == 0) --l;
    --count[static_cast<std::size_t>(l)];
    ++count[static_cast<std::size_t>(l + 1)];
    kraft -= 1L << (max_bits - l - 1);
  }
  while (kraft < full) {  // shorten the longest code whose gain still fits
    int l = max_bits;
    while (count[static_cast<std::size_t>(l)] == 0 || (1L << (max_bits - l)) > full - kraft) --l;
    --count[static_cast<std::size_t>(l)];
    ++count[static_cast<std::size_t>(l - 1)];
    kraft += 1L << (max_bits - l);
  }
  // the longest codes to the least frequent symbols
  int i = 0;
  for (int l = max_bits; l >= 1; --l)
    for (int k = 0; k < count[static_cast<std::size_t>(l)]; ++k)
      lengths[order[static_cast<std::size_t>(i++)]] = static_cast<std::uint8_t>(l);
}

void canonicalCodes(const std::uint8_t* lengths, int n, std::uint16_t* codes) {
  std::array<int, 16> count{};
  for (int s = 0; s < n; ++s) ++count[lengths[s]];
  count[0] = 0;
  std::array<int, 16> next{};
  int code = 0;
  for (int l = 1; l < 16; ++l) {
    code = (code + count[static_cast<std::size_t>(l - 1)]) << 1;
    next[static_cast<std::size_t>(l)] = code;
  }
  for (int s = 0; s < n; ++s) {
    const int l = lengths[s];
    if (l == 0) {
      codes[s] = 0;
      continue;
    }
    int c = next[static_cast<std::size_t>(l)]++, r = 0;
    for (int b = 0; b < l; ++b, c >>= 1) r = (r << 1) | (c & 1);
    codes[s] = static_cast<std::uint16_t>(r);
  }
}

}  // namespace render
