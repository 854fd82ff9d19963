// A built-in 5x7 pixel font for captions on contact sheets: ASCII letters, digits and common punctuation.
#pragma once

#include <Eigen/Core>
#include <string>

#include "render/image.h"

namespace render {

/// The width in pixels of `text` drawn at integer `scale` (each glyph 5 x 7 cells of scale pixels, 1 cell apart).
int textWidth(const std::string& text, int scale);
/// The height in pixels of one line drawn at `scale`.
int textHeight(int scale);
/// Draws `text` with its top-left corner at pixel (x, y) in `colour` (RGB, 0 to 255), clipped to the image.
/// Characters without a glyph are drawn as '?'.
void drawText(RgbImage& image, int x, int y, const std::string& text, int scale, const Eigen::Vector3i& colour);

}  // namespace render
