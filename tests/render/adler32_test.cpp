// The encoder's Adler-32 against zlib's, on every length up to a few blocks and from any starting value.
#include <catch2/catch.hpp>
#include <zlib.h>

#include <random>
#include <vector>

#include "render/adler32.h"

TEST_CASE("the encoder's adler-32 equals zlib's for any length, content and starting value", "[render][png]") {
  std::mt19937 rng(7);
  std::vector<std::uint8_t> data(200000);
  for (auto& v : data) v = static_cast<std::uint8_t>(rng());
  std::vector<std::uint8_t> ones(data.size(), 0xff);  // the largest sums
  for (const auto* d : {&data, &ones}) {
    for (std::size_t n = 0; n < 600; ++n) {
      for (std::uint32_t start : {1u, 0xfff0fff0u, 0x12345678u % (65521u << 16)}) {
        INFO("n " << n << ", start " << start);
        REQUIRE(render::updateAdler32(start, d->data(), n) ==
                adler32(start, d->data(), static_cast<uInt>(n)));
      }
    }
    // more than a block (65536 bytes), and not a whole number of chunks
    for (std::size_t n : {65535u, 65536u, 65537u, 131085u, 200000u})
      REQUIRE(render::updateAdler32(1, d->data(), n) == adler32(1, d->data(), static_cast<uInt>(n)));
  }
}
