#include "render/figures/caption_text.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace figures {
namespace {

constexpr const char* kFontFamily = "DejaVu Sans";

struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Context = std::unique_ptr<cairo_t, CairoDeleter>;
using Surface = std::unique_ptr<cairo_surface_t, CairoDeleter>;

void setFont(cairo_t* cr, double size_px) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

struct Metrics {
  TextExtent extent;
  double ascent = 0;
};

Metrics metrics(cairo_t* cr, const std::string& text) {
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  Metrics m;
  m.extent.width = static_cast<int>(std::ceil(std::max(ext.x_advance, ext.x_bearing + ext.width)));
  m.extent.height = static_cast<int>(std::ceil(font.ascent + font.descent));
  m.ascent = font.ascent;
  return m;
}

}  // namespace

TextExtent measureText(const std::string& text, double size_px) {
  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
  const Context cr(cairo_create(surface.get()));
  setFont(cr.get(), size_px);
  return metrics(cr.get(), text).extent;
}

void drawText(render::RgbImage& image, int x, int y, const std::string& text, double size_px,
              const Eigen::Vector3i& colour) {
  if (text.empty()) return;
  Metrics m;
  {
    const Surface probe(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
    const Context cr(cairo_create(probe.get()));
    setFont(cr.get(), size_px);
    m = metrics(cr.get(), text);
  }
  const int w = m.extent.width, h = m.extent.height;
  if (w < 1 || h < 1) return;
  // the text's coverage on a surface of its own, then blended into the RGB image
  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_A8, w, h));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) return;
  {
    const Context cr(cairo_create(surface.get()));
    setFont(cr.get(), size_px);
    cairo_move_to(cr.get(), 0, m.ascent);
    cairo_show_text(cr.get(), text.c_str());
  }
  cairo_surface_flush(surface.get());
  const unsigned char* alpha = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int row = 0; row < h; ++row) {
    const int py = y + row;
    if (py < 0 || py >= image.height) continue;
    for (int col = 0; col < w; ++col) {
      const int px = x + col;
      if (px < 0 || px >= image.width) continue;
      const int a = alpha[row * stride + col];
      if (a == 0) continue;
      std::uint8_t* p = image.at(px, py);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>((p[c] * (255 - a) + colour[c] * a + 127) / 255);
    }
  }
}

}  // namespace figures
