// PNG encoding round trips: 8-bit RGB and 16-bit grey, at every compression setting.
#include <catch2/catch.hpp>

#include "render/png_codec.h"
#include "render/render_error.h"


TEST_CASE("PNG encoding round-trips RGB and 16-bit images exactly, rows top to bottom", "[render]") {
  render::RgbImage rgb;
  rgb.resize(7, 5);
  for (size_t i = 0; i < rgb.pixels.size(); ++i) rgb.pixels[i] = static_cast<std::uint8_t>(i * 37 + 11);
  render::Image16 grey;
  grey.resize(5, 3);
  for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = static_cast<std::uint16_t>(i * 4099 + 3);
  for (render::PngOptions o : {render::PngOptions{}, render::PngOptions{9, false}, render::PngOptions{0, true}}) {
    const render::DecodedPng a = render::decodePng(render::encodePng(rgb, o));
    REQUIRE(a.width == 7);
    REQUIRE(a.height == 5);
    REQUIRE(a.channels == 3);
    CHECK(a.bit_depth == 8);
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 7; ++x)
        for (int c = 0; c < 3; ++c) CHECK(a.at(x, y, c) == rgb.at(x, y)[c]);
    const render::DecodedPng b = render::decodePng(render::encodePng(grey, o));
    REQUIRE(b.channels == 1);
    CHECK(b.bit_depth == 16);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x) CHECK(b.at(x, y) == grey.at(x, y));
  }
}

TEST_CASE("PNG encoding refuses an empty image or a bad level, decoding refuses bytes that are not a PNG",
          "[render]") {
  CHECK_THROWS_AS(render::encodePng(render::RgbImage{}), render::RenderError);
  render::RgbImage one;
  one.resize(1, 1);
  CHECK_THROWS_WITH(render::encodePng(one, {10, true}), Catch::Contains("compression_level"));
  CHECK_THROWS_WITH(render::decodePng("hello, world"), Catch::Contains("not a PNG"));
  std::string cut = render::encodePng(one);
  cut.resize(cut.size() / 2);
  CHECK_THROWS_WITH(render::decodePng(cut), Catch::Contains("not a PNG"));
}
