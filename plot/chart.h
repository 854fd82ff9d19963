// Two-dimensional charts as PNG files, drawn with cairo: a framed plot area with axes, "nice" ticks, tick
// labels, axis labels, a title and a legend; scatter points and polylines in data coordinates.
#pragma once

#include <Eigen/Core>

#include "image/image.h"
#include "io/atomic_file.h"
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace plot {

/// A chart that could not be drawn or written; the message names the file.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A colour with opacity, each channel in [0, 1].
struct Rgba {
  double r = 0, g = 0, b = 0, a = 1;
};

/// What a chart shows. Plain definition; Chart's constructor validates it.
struct ChartDef {
  int width = 900, height = 800;  ///< image size, pixels, 200 to 8192
  std::string title, x_label, y_label;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< the data ranges shown, before equal_aspect widens one
  bool equal_aspect = false;  ///< one data unit is as long on both axes (a top view keeps circles round)
  /// a logarithmic y axis (y_min > 0; ticks at powers of ten): values at or below y_min are drawn at y_min
  bool y_log = false;
};

/// "Nice" tick positions (1, 2 or 5 times a power of ten apart) covering [lo, hi], about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target = 6);

/// A chart being drawn. Data outside the ranges is clipped at the frame.
class Chart {
 public:
  /// @throws PlotError for a size out of range or an empty or non-finite range.
  explicit Chart(const ChartDef& def);
  ~Chart();
  Chart(const Chart&) = delete;
  Chart& operator=(const Chart&) = delete;

  /// Filled dots of `radius_px` pixels at each point (data coordinates), drawn one by one so that dense
  /// regions look darker when the colour is translucent.
  void scatter(const std::vector<Eigen::Vector2d>& points, const Rgba& colour, double radius_px);
  /// A line through the points (data coordinates); `closed` joins the last to the first.
  void polyline(const std::vector<Eigen::Vector2d>& points, const Rgba& colour, double width_px, bool closed = false,
                bool dashed = false);
  /// A legend box in the top-right corner of the plot area: one coloured swatch and label per entry.
  void legend(const std::vector<std::pair<std::string, Rgba>>& entries);
  /// Draws the frame, ticks and labels over the data and writes the PNG. @throws PlotError naming `path`.
  void writePng(const std::string& path);
  /// Draws the frame, ticks and labels over the data and returns the chart as an RGB image (for a figure of
  /// several charts, see writeStackedPng). @throws PlotError when cairo fails.
  image::RgbImage finishImage();

  /// The pixel position of a data point.
  Eigen::Vector2d toPixel(const Eigen::Vector2d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes images of one width one above the other as one PNG, atomically (`existing`: what a path already there is
/// taken for, io/atomic_file.h). @throws PlotError naming `path` for images of different widths or a failed write.
void writeStackedPng(const std::vector<image::RgbImage>& images, const std::string& path,
                     io::ExistingPath existing = io::ExistingPath::FollowLinks);

/// Draws points (pixel coordinates: x right, y down) as translucent dots over an 8-bit RGB image (rows top first)
/// with a title line, and writes it as a PNG. @throws PlotError naming `path`.
void overlayPointsPng(int width, int height, const std::vector<unsigned char>& rgb,
                      const std::vector<Eigen::Vector2d>& points, const Rgba& colour, double radius_px,
                      const std::string& title, const std::string& path);

}  // namespace plot
