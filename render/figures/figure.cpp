#include "render/figures/figure.h"

#include "robot/kinematics/kinematics.h"
#include "render/camera_json.h"
#include "render/render_error.h"

namespace figures {

FigureImages renderFigure(const robot::Model& model, const std::vector<Eigen::VectorXd>& qs,
                          const std::vector<std::string>& captions, const FigureDef& def) {
  if (qs.empty()) throw render::RenderError("figure: expected at least one configuration, got 0");
  if (captions.size() != qs.size())
    throw render::RenderError("figure captions: expected " + std::to_string(qs.size()) + ", got " +
                              std::to_string(captions.size()));
  for (const Eigen::VectorXd& q : qs) model.checkConfiguration(q);

  render::Renderer renderer(model, def.render);
  render::FramingDef framing = def.framing;
  framing.width = def.tile_width;
  framing.height = def.tile_height;
  framing.fov_y_deg = def.fov_y_deg;
  // the workspace plus the configurations themselves, so that every image shows the whole arm
  std::vector<Eigen::Vector3d> points = render::workspacePoints(model, renderer, def.workspace_samples);
  robot::KinematicsData data(model);
  for (const Eigen::VectorXd& q : qs) {
    robot::forwardKinematics(model, q, data);
    renderer.shapeCorners(data.X_WL, points);
  }
  FigureImages out;
  out.camera = render::Camera::create(render::framePoints(points, framing));
  out.camera_json = render::cameraJson(out.camera, model);

  std::vector<render::RgbImage> tiles;
  render::Frame frame;
  for (const Eigen::VectorXd& q : qs) {
    robot::forwardKinematics(model, q, data);
    renderer.render(data.X_WL, out.camera, render::RenderOutputs{}, frame);
    out.configuration_pngs.push_back(image::encodePng(frame.colour, def.png));
    tiles.push_back(frame.colour);
  }
  out.sheet_png = image::encodePng(composeContactSheet(tiles, captions, def.sheet), def.png);
  return out;
}

}  // namespace figures
