// The PNG encoder's own deflate: complete length-limited Huffman codes, and lossless PNGs of large images of
// every kind (noise that falls back to stored blocks, flat areas, gradients, 16-bit), cut into segments.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "render/huffman_lengths.h"
#include "render/png_codec.h"


namespace {

// The Kraft sum of `lengths` in units of 2^-15: 32768 for a complete code.
long kraft(const std::vector<std::uint8_t>& lengths) {
  long k = 0;
  for (std::uint8_t l : lengths)
    if (l) k += 1L << (15 - l);
  return k;
}

}  // namespace

TEST_CASE("Huffman code lengths are complete and within the limit, even for very skewed frequencies", "[render]") {
  std::vector<std::uint32_t> fib(40);  // Fibonacci frequencies make the deepest unlimited trees
  fib[0] = fib[1] = 1;
  for (size_t i = 2; i < fib.size(); ++i) fib[i] = fib[i - 1] + fib[i - 2];
  for (int limit : {7, 15}) {
    std::vector<std::uint8_t> lengths(fib.size());
    render::huffmanLengths(fib.data(), static_cast<int>(fib.size()), limit, lengths.data());
    CHECK(kraft(lengths) == 32768);
    for (std::uint8_t l : lengths) CHECK((l >= 1 && l <= limit));
  }
  std::vector<std::uint32_t> one(30, 0);
  one[7] = 100;  // a single used symbol still gets a complete code of two
  std::vector<std::uint8_t> lengths(30);
  render::huffmanLengths(one.data(), 30, 15, lengths.data());
  CHECK(lengths[7] == 1);
  CHECK(kraft(lengths) == 32768);
  std::vector<std::uint16_t> codes(30);
  render::canonicalCodes(lengths.data(), 30, codes.data());
  int used = 0;
  for (std::uint8_t l : lengths) used += l > 0;
  CHECK(used == 2);
}

TEST_CASE("PNGs of large images of every kind decode to the same pixels and repeat byte for byte", "[render]") {
  std::mt19937 rng(7);
  for (int kind = 0; kind < 5; ++kind) {
    render::RgbImage rgb;
    rgb.resize(641, 479);  // over the size from which the data is cut into segments
    for (int y = 0; y < rgb.height; ++y)
      for (int x = 0; x < rgb.width; ++x)
        for (int c = 0; c < 3; ++c) {
          std::uint8_t v = 0;
          switch (kind) {
            case 0:
              v = static_cast<std::uint8_t>(rng());
              break;  // noise: stored
            case 1:
              v = 200;
              break;  // flat
            case 2:
              v = static_cast<std::uint8_t>(x / 3 + y / 2 + 40 * c);
              break;  // gradient
            case 3:
              v = static_cast<std::uint8_t>(((x / 37 + y / 23) & 1) ? 180 : 90);
              break;  // checker
            default:
              v = static_cast<std::uint8_t>(rng() % 7 == 0 ? rng() : 128 + c);
              break;  // sparse noise
          }
          rgb.pixels[(static_cast<size_t>(y) * rgb.width + x) * 3 + static_cast<size_t>(c)] = v;
        }
    const std::string png = render::encodePng(rgb);
    CHECK(render::encodePng(rgb) == png);
    const render::DecodedPng d = render::decodePng(png);
    REQUIRE(d.width == rgb.width);
    REQUIRE(d.height == rgb.height);
    bool same = true;
    for (size_t i = 0; i < rgb.pixels.size(); ++i) same = same && d.samples[i] == rgb.pixels[i];
    CHECK(same);
    if (kind == 1) CHECK(png.size() < 8000);  // of 922 KB
    if (kind == 0) CHECK(png.size() < rgb.pixels.size() + 1000);
  }
  render::Image16 depth;
  depth.resize(700, 480);
  for (size_t i = 0; i < depth.pixels.size(); ++i)
    depth.pixels[i] = static_cast<std::uint16_t>(i % 5 == 0 ? rng() : 1500 + i % 640);
  const render::DecodedPng d = render::decodePng(render::encodePng(depth));
  REQUIRE(d.bit_depth == 16);
  bool same = true;
  for (size_t i = 0; i < depth.pixels.size(); ++i) same = same && d.samples[i] == depth.pixels[i];
  CHECK(same);
}

TEST_CASE("PNGs of tiny images, one segment each, decode to the same pixels", "[render]") {
  std::mt19937 rng(11);
  for (int w = 1; w <= 7; ++w)
    for (int h = 1; h <= 6; ++h) {
      render::RgbImage rgb;
      rgb.resize(w, h);
      for (std::uint8_t& v : rgb.pixels) v = static_cast<std::uint8_t>(rng() % 3 == 0 ? rng() : 77);
      const render::DecodedPng d = render::decodePng(render::encodePng(rgb));
      INFO(w << "x" << h);
      REQUIRE(d.width == w);
      REQUIRE(d.height == h);
      CHECK(std::equal(rgb.pixels.begin(), rgb.pixels.end(), d.samples.begin(), d.samples.end()));
    }
}
