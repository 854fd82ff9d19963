// A figure of one robot at several configurations: every configuration rendered from one camera that frames the
// whole reachable workspace, each as its own PNG, and all of them on a captioned contact sheet.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "render/camera.h"
#include "render/figures/contact_sheet.h"
#include "render/framing.h"
#include "image/png.h"
#include "render/renderer.h"

namespace figures {

/// What a figure looks like. The tile size and field of view replace those in `framing`.
struct FigureDef {
  int tile_width = 480;           ///< pixels per configuration image
  int tile_height = 400;          ///< pixels per configuration image
  double fov_y_deg = 40.0;        ///< vertical field of view, degrees
  render::FramingDef framing;             ///< direction the camera looks from, and how much of the image to fill
  int workspace_samples = 512;    ///< random configurations that outline the reachable workspace
  render::RenderOptions render;           ///< shadows, samples, mesh folder
  ContactSheetDef sheet;          ///< layout and title of the sheet
  image::PngOptions png;                 ///< compression of every PNG
};

/// The encoded images of a figure, in memory; the caller writes them.
struct FigureImages {
  std::vector<std::string> configuration_pngs;  ///< one RGB PNG per configuration, in order
  std::string sheet_png;                        ///< the contact sheet
  render::Camera camera;                                ///< the camera every configuration was seen from
  std::string camera_json;                      ///< that camera as render::cameraJson()
};

/// Renders `model` at every configuration in `qs` (one value per movable joint, rad or m) and lays them side by
/// side with captions[i] under image i.
/// @throws robot::ModelError for a configuration of the wrong size or outside the limits, RenderError for no
/// configurations, a caption count other than the configuration count, or bad options.
FigureImages renderFigure(const robot::Model& model, const std::vector<Eigen::VectorXd>& qs,
                          const std::vector<std::string>& captions, const FigureDef& def = {});

}  // namespace figures
