// Texture images of meshes: PNG (the project's decoder) and JPEG (libjpeg) read into 8-bit RGB.
#pragma once

#include <string>

#include "render/image.h"

namespace render {

/// The largest texture side read, pixels.
inline constexpr int kMaxTextureSide = 8192;

/// Reads the PNG or JPEG file at `path` as 8-bit RGB, rows top to bottom (grey is widened, alpha dropped,
/// 16-bit samples rounded). @throws RenderError naming the file: unreadable, not an image, larger than
/// kMaxTextureSide on a side.
RgbImage readTextureImage(const std::string& path);

}  // namespace render
