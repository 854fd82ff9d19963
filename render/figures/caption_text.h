// Caption text drawn into images with cairo (a sans-serif face found through fontconfig, antialiased).
#pragma once

#include <Eigen/Core>
#include <string>

#include "render/image.h"

namespace figures {

/// The size of one line of text, pixels.
struct TextExtent {
  int width = 0;   ///< the advance of the whole text
  int height = 0;  ///< the font's ascent plus descent, the same for every text of one size
};

/// The extent of `text` (UTF-8) set at a font size of `size_px` pixels.
TextExtent measureText(const std::string& text, double size_px);

/// Draws `text` (UTF-8) at a font size of `size_px` pixels with the top-left corner of its line at pixel (x, y),
/// blended over the image in `colour` (RGB, 0 to 255) and clipped to it.
void drawText(render::RgbImage& image, int x, int y, const std::string& text, double size_px,
              const Eigen::Vector3i& colour);

}  // namespace figures
