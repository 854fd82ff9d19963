#include "render/figures/contact_sheet.h"

#include <algorithm>

#include "render/figures/caption_text.h"
#include "render/render_error.h"

namespace figures {

render::RgbImage composeContactSheet(const std::vector<render::RgbImage>& tiles,
                                     const std::vector<std::string>& captions,
                                     const ContactSheetDef& def) {
  if (tiles.empty()) throw render::RenderError("contact sheet: expected at least one image, got 0");
  if (captions.size() != tiles.size())
    throw render::RenderError("contact sheet captions: expected " + std::to_string(tiles.size()) + ", got " +
                              std::to_string(captions.size()));
  if (def.padding < 0 || def.caption_gap < 0 || !(def.caption_px > 0 && def.caption_px <= 1000) || def.columns < 0)
    throw render::RenderError("contact sheet: expected padding, caption_gap, columns >= 0 and caption_px in (0, 1000]");
  const int tw = tiles[0].width, th = tiles[0].height;
  for (const render::RgbImage& t : tiles)
    if (t.width != tw || t.height != th || t.pixels.size() != static_cast<size_t>(tw) * th * 3)
      throw render::RenderError("contact sheet: expected images of " + std::to_string(tw) + "x" + std::to_string(th) +
                        ", got " + std::to_string(t.width) + "x" + std::to_string(t.height));
  const int n = static_cast<int>(tiles.size());
  const int cols = def.columns == 0 ? n : std::min(def.columns, n), rows = (n + cols - 1) / cols;
  const double s = def.caption_px, title_px = 1.5 * def.caption_px;
  const int line = measureText("", s).height;
  const int title_h = def.title.empty() ? 0 : measureText("", title_px).height + def.padding;
  const int cell_h = th + def.caption_gap + line;
  render::RgbImage sheet;
  sheet.resize(def.padding + cols * (tw + def.padding), title_h + def.padding + rows * (cell_h + def.padding));
  for (size_t i = 0; i < sheet.pixels.size(); i += 3) {
    sheet.pixels[i] = static_cast<std::uint8_t>(def.background.x());
    sheet.pixels[i + 1] = static_cast<std::uint8_t>(def.background.y());
    sheet.pixels[i + 2] = static_cast<std::uint8_t>(def.background.z());
  }
  if (!def.title.empty())
    drawText(sheet, (sheet.width - measureText(def.title, title_px).width) / 2, def.padding, def.title, title_px,
             def.text);
  for (int i = 0; i < n; ++i) {
    const int x0 = def.padding + (i % cols) * (tw + def.padding);
    const int y0 = title_h + def.padding + (i / cols) * (cell_h + def.padding);
    const render::RgbImage& t = tiles[static_cast<size_t>(i)];
    for (int y = 0; y < th; ++y) std::copy_n(t.at(0, y), static_cast<size_t>(tw) * 3, sheet.at(x0, y0 + y));
    const std::string& c = captions[static_cast<size_t>(i)];
    drawText(sheet, x0 + (tw - measureText(c, s).width) / 2, y0 + th + def.caption_gap, c, s, def.text);
  }
  return sheet;
}

}  // namespace figures
