// PNG encoding round trips: 8-bit RGB and 16-bit grey, through both deflaters and at the ends of their levels.
#include <catch2/catch.hpp>

#include "image/png.h"


TEST_CASE("PNG encoding round-trips RGB and 16-bit images exactly, rows top to bottom", "[image][png]") {
  image::RgbImage rgb;
  rgb.resize(7, 5);
  for (size_t i = 0; i < rgb.pixels.size(); ++i) rgb.pixels[i] = static_cast<std::uint8_t>(i * 37 + 11);
  image::Image16 grey;
  grey.resize(5, 3);
  for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = static_cast<std::uint16_t>(i * 4099 + 3);
  using Deflater = image::PngOptions::Deflater;
  for (image::PngOptions o : {image::PngOptions{}, image::PngOptions{12, Deflater::libdeflate},
                              image::PngOptions{0, Deflater::libdeflate}, image::PngOptions{1, Deflater::zlib},
                              image::PngOptions{9, Deflater::zlib}}) {
    const image::DecodedPng a = image::decodePng(image::encodePng(rgb, o));
    REQUIRE(a.width == 7);
    REQUIRE(a.height == 5);
    REQUIRE(a.channels == 3);
    CHECK(a.bit_depth == 8);
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 7; ++x)
        for (int c = 0; c < 3; ++c) CHECK(a.at(x, y, c) == rgb.at(x, y)[c]);
    const image::DecodedPng b = image::decodePng(image::encodePng(grey, o));
    REQUIRE(b.channels == 1);
    CHECK(b.bit_depth == 16);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x) CHECK(b.at(x, y) == grey.at(x, y));
  }
}

TEST_CASE("PNG encoding refuses an empty image or a bad level, decoding refuses bytes that are not a PNG",
          "[image][png]") {
  using Deflater = image::PngOptions::Deflater;
  CHECK_THROWS_AS(image::encodePng(image::RgbImage{}), image::ImageError);
  image::RgbImage one;
  one.resize(1, 1);
  CHECK_THROWS_WITH(image::encodePng(one, {13, Deflater::libdeflate}), Catch::Contains("expected 0 to 12, got 13"));
  CHECK_THROWS_WITH(image::encodePng(one, {10, Deflater::zlib}), Catch::Contains("expected 0 to 9, got 10"));
  CHECK_THROWS_WITH(image::decodePng("hello, world"), Catch::Contains("not a PNG"));
  std::string cut = image::encodePng(one);
  cut.resize(cut.size() / 2);
  CHECK_THROWS_WITH(image::decodePng(cut), Catch::Contains("not a PNG"));
}
