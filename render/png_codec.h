// PNG encoding of the renderer's images in memory (libpng), and decoding for tests and tools.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace render {

/// How PNGs are compressed. Validated by the encoders.
struct PngOptions {
  /// zlib level 0 (none) to 9 (smallest); 1 is about 4x faster than the default 6, and with sub_filter_only
  /// twice as fast again (FastDeflate in place of zlib, slightly smaller)
  int compression_level = 1;
  /// The SUB row filter alone, compressed in four segments on up to four threads (fast); false lets libpng
  /// choose a filter per row on one thread (smaller files).
  bool sub_filter_only = true;
};

/// An 8-bit RGB PNG of `image`. @throws RenderError for an empty image or a bad compression level.
std::string encodePng(const RgbImage& image, const PngOptions& options = {});
/// A 16-bit greyscale PNG of `image` (depth in millimetres, or labels). @throws RenderError likewise.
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

/// Decodes PNG bytes (no palette expansion beyond RGB). @throws RenderError "not a PNG: ..." on bad input.
DecodedPng decodePng(const std::string& bytes);

}  // namespace render
