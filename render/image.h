// The renderer's images: the image library's RGB and 16-bit types, and the unit of depth images.
#pragma once

#include "image/image.h"

namespace render {

/// The unit of a depth image's values, metres: depth images hold millimetres along the camera's z axis.
inline constexpr double kDepthUnitM = 0.001;

using image::Image16;
using image::RgbImage;

}  // namespace render
