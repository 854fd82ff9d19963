#include "plot/chart.h"

#include "image/png.h"
#include "io/atomic_file.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace plot {
namespace {

constexpr double kLeft = 95, kRight = 30, kTop = 60, kBottom = 80;  // margins around the plot area, pixels
const char* const kFont = "DejaVu Sans";

void setColour(cairo_t* cr, const Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

std::string tickText(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// text centred horizontally on x, its baseline at y
void centredText(cairo_t* cr, const std::string& s, double x, double y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - e.width / 2 - e.x_bearing, y);
  cairo_show_text(cr, s.c_str());
}

// the surface's pixels as RGB over white
image::RgbImage surfaceImage(cairo_surface_t* surface, const std::string& what) {
  cairo_surface_flush(surface);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    throw PlotError(what + ": cannot draw the chart (" + cairo_status_to_string(cairo_surface_status(surface)) + ")");
  const bool alpha = cairo_image_surface_get_format(surface) == CAIRO_FORMAT_ARGB32;
  image::RgbImage rgb;
  rgb.resize(cairo_image_surface_get_width(surface), cairo_image_surface_get_height(surface));
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < rgb.height; ++y)
    for (int x = 0; x < rgb.width; ++x) {
      // one native-endian 32-bit word per pixel, 0xAARRGGBB with premultiplied colour (RGB24: no alpha)
      std::uint32_t px;
      std::memcpy(&px, data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, 4);
      const unsigned white = alpha ? 255 - (px >> 24) : 0;
      std::uint8_t* out = rgb.at(x, y);
      out[0] = static_cast<std::uint8_t>(((px >> 16) & 0xff) + white);
      out[1] = static_cast<std::uint8_t>(((px >> 8) & 0xff) + white);
      out[2] = static_cast<std::uint8_t>((px & 0xff) + white);
    }
  return rgb;
}

// an image encoded by the image library in memory, then written atomically: complete or absent
void writeImage(const image::RgbImage& rgb, const std::string& path,
                io::ExistingPath existing = io::ExistingPath::FollowLinks) {
  try {
    io::writeFileAtomically(path, image::encodePng(rgb), existing);
  } catch (const io::OutputError& e) {
    throw PlotError(e.what());
  } catch (const image::ImageError& e) {
    throw PlotError(path + ": " + e.what());
  }
}

void writeSurface(cairo_surface_t* surface, const std::string& path) { writeImage(surfaceImage(surface, path), path); }

// "1e-06" for 10^-6
std::string powerText(int exponent) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "1e%d", exponent);
  return exponent == 0 ? "1" : exponent == 1 ? "10" : buf;
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(t);
  return ticks;
}

struct Chart::Impl {
  ChartDef def;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  double plot_w = 0, plot_h = 0;

  void clipToPlot() {
    cairo_save(cr);
    cairo_rectangle(cr, kLeft, kTop, plot_w, plot_h);
    cairo_clip(cr);
  }
};

Chart::Chart(const ChartDef& def) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.def = def;
  if (def.width < 200 || def.height < 200 || def.width > 8192 || def.height > 8192)
    throw PlotError("chart size " + std::to_string(def.width) + " x " + std::to_string(def.height) +
                    " is outside 200 to 8192 pixels");
  for (double v : {def.x_min, def.x_max, def.y_min, def.y_max})
    if (!std::isfinite(v)) throw PlotError("chart range has a non-finite bound");
  if (!(def.x_max > def.x_min) || !(def.y_max > def.y_min)) throw PlotError("chart range is empty");
  if (def.y_log && !(def.y_min > 0)) throw PlotError("a logarithmic y axis needs y_min > 0");
  if (def.y_log && def.equal_aspect) throw PlotError("a logarithmic y axis cannot keep an equal aspect");
  m.plot_w = def.width - kLeft - kRight;
  m.plot_h = def.height - kTop - kBottom;
  if (def.equal_aspect) {
    // widen the range whose metres per pixel are fewer, about its centre
    const double sx = (def.x_max - def.x_min) / m.plot_w, sy = (def.y_max - def.y_min) / m.plot_h;
    const double s = std::max(sx, sy);
    const double cx = (def.x_min + def.x_max) / 2, cy = (def.y_min + def.y_max) / 2;
    m.def.x_min = cx - s * m.plot_w / 2;
    m.def.x_max = cx + s * m.plot_w / 2;
    m.def.y_min = cy - s * m.plot_h / 2;
    m.def.y_max = cy + s * m.plot_h / 2;
  }
  m.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, def.width, def.height);
  m.cr = cairo_create(m.surface);
  cairo_set_source_rgb(m.cr, 1, 1, 1);
  cairo_paint(m.cr);
  cairo_select_font_face(m.cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

Chart::~Chart() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

Eigen::Vector2d Chart::toPixel(const Eigen::Vector2d& p) const {
  const Impl& m = *impl_;
  if (m.def.y_log) {
    const double lo = std::log10(m.def.y_min), hi = std::log10(m.def.y_max);
    const double y = std::log10(std::max(p.y(), m.def.y_min));
    return {kLeft + (p.x() - m.def.x_min) / (m.def.x_max - m.def.x_min) * m.plot_w,
            kTop + m.plot_h - (y - lo) / (hi - lo) * m.plot_h};
  }
  return {kLeft + (p.x() - m.def.x_min) / (m.def.x_max - m.def.x_min) * m.plot_w,
          kTop + m.plot_h - (p.y() - m.def.y_min) / (m.def.y_max - m.def.y_min) * m.plot_h};
}

void Chart::scatter(const std::vector<Eigen::Vector2d>& points, const Rgba& colour, double radius_px) {
  Impl& m = *impl_;
  m.clipToPlot();
  setColour(m.cr, colour);
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d q = toPixel(p);
    cairo_arc(m.cr, q.x(), q.y(), radius_px, 0, 2 * M_PI);
    cairo_fill(m.cr);
  }
  cairo_restore(m.cr);
}

void Chart::polyline(const std::vector<Eigen::Vector2d>& points, const Rgba& colour, double width_px, bool closed,
                     bool dashed) {
  if (points.empty()) return;
  Impl& m = *impl_;
  m.clipToPlot();
  setColour(m.cr, colour);
  cairo_set_line_width(m.cr, width_px);
  cairo_set_line_join(m.cr, CAIRO_LINE_JOIN_ROUND);
  if (dashed) {
    const double dash[] = {8.0, 5.0};
    cairo_set_dash(m.cr, dash, 2, 0);
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d q = toPixel(points[i]);
    if (i == 0)
      cairo_move_to(m.cr, q.x(), q.y());
    else
      cairo_line_to(m.cr, q.x(), q.y());
  }
  if (closed) cairo_close_path(m.cr);
  cairo_stroke(m.cr);
  cairo_restore(m.cr);
}

void Chart::legend(const std::vector<std::pair<std::string, Rgba>>& entries) {
  Impl& m = *impl_;
  cairo_set_font_size(m.cr, 15);
  double widest = 0;
  for (const auto& e : entries) {
    cairo_text_extents_t x;
    cairo_text_extents(m.cr, e.first.c_str(), &x);
    widest = std::max(widest, x.x_advance);
  }
  const double row = 22, w = widest + 46, h = row * entries.size() + 10;
  const double x0 = kLeft + m.plot_w - w - 10, y0 = kTop + 10;
  cairo_set_source_rgba(m.cr, 1, 1, 1, 0.85);
  cairo_rectangle(m.cr, x0, y0, w, h);
  cairo_fill_preserve(m.cr);
  cairo_set_source_rgb(m.cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(m.cr, 1);
  cairo_stroke(m.cr);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = y0 + 5 + row * (i + 0.5);
    Rgba swatch = entries[i].second;
    swatch.a = 1.0;
    setColour(m.cr, swatch);
    cairo_rectangle(m.cr, x0 + 8, y - 6, 22, 12);
    cairo_fill(m.cr);
    cairo_set_source_rgb(m.cr, 0, 0, 0);
    cairo_move_to(m.cr, x0 + 38, y + 5);
    cairo_show_text(m.cr, entries[i].first.c_str());
  }
}

void Chart::writePng(const std::string& path) { writeImage(finishImage(), path); }

image::RgbImage Chart::finishImage() {
  Impl& m = *impl_;
  cairo_t* cr = m.cr;
  // frame
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, kLeft, kTop, m.plot_w, m.plot_h);
  cairo_stroke(cr);
  // ticks and their labels
  cairo_set_font_size(cr, 14);
  const auto xt = niceTicks(m.def.x_min, m.def.x_max, 7), yt = niceTicks(m.def.y_min, m.def.y_max, 7);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : xt) {
    const double x = toPixel({t, m.def.y_min}).x();
    cairo_move_to(cr, x, kTop + m.plot_h);
    cairo_line_to(cr, x, kTop + m.plot_h - 7);
    cairo_stroke(cr);
    centredText(cr, tickText(t, xstep), x, kTop + m.plot_h + 22);
  }
  std::vector<std::pair<double, std::string>> yticks;  // value and label
  if (m.def.y_log) {
    const int lo = static_cast<int>(std::ceil(std::log10(m.def.y_min) - 1e-9));
    const int hi = static_cast<int>(std::floor(std::log10(m.def.y_max) + 1e-9));
    const int every = std::max(1, (hi - lo + 1) / 9);  // at most about nine labelled decades
    for (int k = lo; k <= hi; k += every) yticks.emplace_back(std::pow(10.0, k), powerText(k));
  } else {
    for (double t : yt) yticks.emplace_back(t, tickText(t, ystep));
  }
  for (const auto& [t, s] : yticks) {
    const double y = toPixel({m.def.x_min, t}).y();
    cairo_move_to(cr, kLeft, y);
    cairo_line_to(cr, kLeft + 7, y);
    cairo_stroke(cr);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, kLeft - 10 - e.x_advance, y + e.height / 2);
    cairo_show_text(cr, s.c_str());
  }
  // axis labels and title
  cairo_set_font_size(cr, 17);
  centredText(cr, m.def.x_label, kLeft + m.plot_w / 2, m.def.height - 25);
  cairo_save(cr);
  cairo_translate(cr, 28, kTop + m.plot_h / 2);
  cairo_rotate(cr, -M_PI / 2);
  centredText(cr, m.def.y_label, 0, 0);
  cairo_restore(cr);
  cairo_set_font_size(cr, 19);
  centredText(cr, m.def.title, kLeft + m.plot_w / 2, 35);
  return surfaceImage(m.surface, "chart '" + m.def.title + "'");
}

void writeStackedPng(const std::vector<image::RgbImage>& images, const std::string& path,
                     io::ExistingPath existing) {
  if (images.empty()) throw PlotError(path + ": no charts to write");
  image::RgbImage out;
  int height = 0;
  for (const image::RgbImage& im : images) {
    if (im.width != images.front().width) throw PlotError(path + ": charts of different widths");
    height += im.height;
  }
  out.resize(images.front().width, height);
  std::size_t at = 0;
  for (const image::RgbImage& im : images) {
    std::copy(im.pixels.begin(), im.pixels.end(), out.pixels.begin() + static_cast<std::ptrdiff_t>(at));
    at += im.pixels.size();
  }
  writeImage(out, path, existing);
}

void overlayPointsPng(int width, int height, const std::vector<unsigned char>& rgb,
                      const std::vector<Eigen::Vector2d>& points, const Rgba& colour, double radius_px,
                      const std::string& title, const std::string& path) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3)
    throw PlotError(path + ": the image has the wrong size");
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const unsigned char* p = rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
      row[x] = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | std::uint32_t{p[2]};
    }
  }
  cairo_surface_mark_dirty(surface);
  cairo_t* cr = cairo_create(surface);
  setColour(cr, colour);
  for (const Eigen::Vector2d& p : points) {
    cairo_arc(cr, p.x(), p.y(), radius_px, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 18);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
  cairo_rectangle(cr, 0, 0, width, 34);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  centredText(cr, title, width / 2.0, 24);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  try {
    writeSurface(surface, path);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
}

}  // namespace plot
