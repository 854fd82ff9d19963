// Texture images of meshes: PNG (the project's decoder) and JPEG (libjpeg), files or bytes in memory, read into
// 8-bit RGB.
#pragma once

#include <string>

#include "image/image.h"

namespace image {

/// The largest texture side read, pixels.
inline constexpr int kMaxTextureSide = 8192;

/// Reads the PNG or JPEG file at `path` as 8-bit RGB, rows top to bottom (grey is widened, alpha dropped,
/// 16-bit samples rounded). @throws ImageError naming the file: unreadable, not an image, larger than
/// kMaxTextureSide on a side.
RgbImage readTextureImage(const std::string& path);

/// True when `bytes` begin as a PNG or a JPEG file does: the images decodeTextureImage reads.
bool isPngOrJpeg(const std::string& bytes);

/// Decodes the bytes of a PNG or JPEG file held in memory (an image a mesh file embeds) as readTextureImage reads
/// a file; `what` names the image in errors ("texture WHAT: ..."). @throws ImageError as readTextureImage does.
RgbImage decodeTextureImage(const std::string& bytes, const std::string& what);

}  // namespace image
