// PNG files in memory: encoding of RGB and 16-bit images (libpng, with the image data compressed by
// libdeflate), and decoding (libpng) for textures, tests and tools.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"

namespace image {

/// How PNGs are compressed. Validated by the encoders.
struct PngOptions {
  /// libdeflate level, 0 (stored) to 12 (smallest); 1 is the fastest that compresses
  int compression_level = 1;
  /// Which library compresses the image data; both leave the rows unfiltered (filter type 0).
  enum class Deflater {
    libdeflate,  ///< libdeflate, the whole image in one call (the default: see png.cpp for the measured reason)
    zlib,        ///< libpng's own zlib stream, levels 0 to 9
  } deflater = Deflater::libdeflate;
};

/// An 8-bit RGB PNG of `image`. @throws ImageError for an empty image or a bad compression level.
std::string encodePng(const RgbImage& image, const PngOptions& options = {});
/// A 16-bit greyscale PNG of `image` (depth or labels). @throws ImageError likewise.
std::string encodePng(const Image16& image, const PngOptions& options = {});
/// encodePng into `out`, replacing its contents and reusing its capacity: no allocation when images repeat.
void encodePng(const RgbImage& image, std::string& out, const PngOptions& options = {});
/// encodePng of a 16-bit image into `out`, likewise.
void encodePng(const Image16& image, std::string& out, const PngOptions& options = {});

/// A decoded PNG: every sample widened to 16 bits, rows top to bottom, channels interleaved.
struct DecodedPng {
  int width = 0;                       ///< pixels
  int height = 0;                      ///< pixels
  int channels = 0;                    ///< 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bit_depth = 0;                   ///< bits per sample in the file: 1, 2, 4, 8 or 16
  std::vector<std::uint16_t> samples;  ///< width * height * channels values

  /// Sample `c` of pixel (x, y).
  std::uint16_t at(int x, int y, int c = 0) const {
    return samples[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
};

/// Decodes PNG bytes (a palette is expanded to RGB). @throws ImageError "not a PNG: ..." on bad input.
DecodedPng decodePng(const std::string& bytes);

}  // namespace image
