// Images in memory: 8-bit RGB for colour, 16-bit single channel for depth and labels. Rows top to bottom.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace image {

/// Thrown for an image that cannot be encoded or bytes that cannot be decoded; the message says which.
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An 8-bit RGB image, row-major with the top row first, 3 bytes per pixel.
struct RgbImage {
  int width = 0;                      ///< pixels
  int height = 0;                     ///< pixels
  std::vector<std::uint8_t> pixels;   ///< width * height * 3 bytes, R G B

  /// Sizes the image to width x height (contents unspecified; no reallocation when the size is unchanged).
  void resize(int w, int h) {
    width = w;
    height = h;
    pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  }
  /// The first of the three bytes of pixel (x, y), x right, y down.
  std::uint8_t* at(int x, int y) { return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  /// The first of the three bytes of pixel (x, y), x right, y down.
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

/// A 16-bit single-channel image (depth, or link labels), row-major with the top row first.
struct Image16 {
  int width = 0;                      ///< pixels
  int height = 0;                     ///< pixels
  std::vector<std::uint16_t> pixels;  ///< width * height values

  /// Sizes the image to width x height (contents unspecified; no reallocation when the size is unchanged).
  void resize(int w, int h) {
    width = w;
    height = h;
    pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  }
  /// The value at pixel (x, y), x right, y down.
  std::uint16_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

}  // namespace image
