#include "render/figures/label_preview.h"

#include <cmath>

namespace figures {

Eigen::Vector3i labelColour(std::uint16_t label) {
  if (label == 0) return {28, 30, 34};
  // hue by the golden ratio, saturation 0.65, value 0.95, as HSV to RGB
  const double h = std::fmod(0.07 + 0.6180339887498949 * (label - 1), 1.0) * 6.0, s = 0.65, v = 0.95;
  const int sector = static_cast<int>(h) % 6;
  const double f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  return {static_cast<int>(std::lround(r * 255)), static_cast<int>(std::lround(g * 255)),
          static_cast<int>(std::lround(b * 255))};
}

render::RgbImage colourLabels(const render::Image16& labels) {
  render::RgbImage out;
  out.resize(labels.width, labels.height);
  // labels repeat over large areas: remember the last colour
  std::uint16_t last = 0;
  Eigen::Vector3i c = labelColour(0);
  for (size_t i = 0; i < labels.pixels.size(); ++i) {
    if (labels.pixels[i] != last) {
      last = labels.pixels[i];
      c = labelColour(last);
    }
    out.pixels[3 * i] = static_cast<std::uint8_t>(c.x());
    out.pixels[3 * i + 1] = static_cast<std::uint8_t>(c.y());
    out.pixels[3 * i + 2] = static_cast<std::uint8_t>(c.z());
  }
  return out;
}

}  // namespace figures
