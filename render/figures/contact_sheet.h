// A contact sheet: equally sized images side by side in a grid, each with a caption below it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/image.h"

namespace figures {

/// The layout of a contact sheet (pixels). Validated by composeContactSheet.
struct ContactSheetDef {
  int columns = 0;           ///< tiles per row; 0: all in one row
  int padding = 16;          ///< margin around and between tiles, pixels
  double caption_px = 16.0;  ///< font size of the captions, pixels (the title's is 1.5 times as large)
  int caption_gap = 8;       ///< space between a tile and its caption, pixels
  std::string title;         ///< drawn above the tiles when not empty
  Eigen::Vector3i background{255, 255, 255};  ///< RGB, 0 to 255
  Eigen::Vector3i text{34, 36, 40};            ///< RGB, 0 to 255
};

/// Lays out `tiles` (all the same size) left to right, top to bottom, with captions[i] centred under tile i.
/// @throws RenderError for no tiles, tiles of different sizes, a caption count other than the tile count, or a
/// negative padding or a caption size that is not positive.
render::RgbImage composeContactSheet(const std::vector<render::RgbImage>& tiles,
                                     const std::vector<std::string>& captions,
                                     const ContactSheetDef& def = {});

}  // namespace figures
