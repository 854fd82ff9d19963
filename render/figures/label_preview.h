// A coloured preview of a label image, for people: one distinct colour per label, background dark.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "render/image.h"

namespace figures {

/// The preview colour of a label (RGB, 0 to 255): dark grey for 0, otherwise hues spread by the golden ratio
/// so that neighbouring labels differ clearly.
Eigen::Vector3i labelColour(std::uint16_t label);
/// The label image with every pixel replaced by its labelColour.
render::RgbImage colourLabels(const render::Image16& labels);

}  // namespace figures
