#include "drawing/workspace_plots.h"

#include <algorithm>
#include <cmath>

#include "robot/kinematics/kinematics.h"
#include "robot/math/pose.h"
#include "render/framing.h"
#include "render/renderer.h"
#include "plot/chart.h"

namespace drawing {
namespace {

constexpr size_t kMostDrawn = 40000;  // more dots only darken the picture
const plot::Rgba kSamples{0.12, 0.35, 0.75, 0.18};
const plot::Rgba kBoundary{0.85, 0.1, 0.1, 1.0};

// every k-th point, at most kMostDrawn of them
template <class F>
std::vector<Eigen::Vector2d> thinned(const std::vector<Eigen::Vector3d>& points, F project) {
  const size_t step = std::max<size_t>(1, (points.size() + kMostDrawn - 1) / kMostDrawn);
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < points.size(); i += step) out.push_back(project(points[i]));
  return out;
}

std::vector<Eigen::Vector2d> circle(const Eigen::Vector2d& centre, double r) {
  std::vector<Eigen::Vector2d> c;
  for (int i = 0; i < 360; ++i)
    c.push_back(centre + r * Eigen::Vector2d(std::cos(i * M_PI / 180), std::sin(i * M_PI / 180)));
  return c;
}

std::string samplesLabel(const robot::WorkspaceSamples& s) {
  return "sampled positions (" + std::to_string(s.points.size()) + " configurations)";
}

}  // namespace

std::string writeTopView(const std::string& dir, const std::string& title, const robot::WorkspaceSamples& s,
                         const std::optional<robot::AnnularWorkspace>& closed) {
  const bool circles = closed && std::abs(closed->axis.direction.z() - 1.0) < 1e-12;
  Eigen::Vector2d lo = s.box_min.head<2>(), hi = s.box_max.head<2>();
  if (circles) {
    lo = lo.cwiseMin(closed->axis.point.head<2>() - Eigen::Vector2d::Constant(closed->radius_max));
    hi = hi.cwiseMax(closed->axis.point.head<2>() + Eigen::Vector2d::Constant(closed->radius_max));
  }
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(0.08 * std::max((hi - lo).maxCoeff(), 1e-3));
  plot::ChartDef def;
  def.title = title + ": top view";
  def.x_label = "x (m)";
  def.y_label = "y (m)";
  def.x_min = lo.x() - pad.x();
  def.x_max = hi.x() + pad.x();
  def.y_min = lo.y() - pad.y();
  def.y_max = hi.y() + pad.y();
  def.equal_aspect = true;
  plot::Chart chart(def);
  chart.scatter(thinned(s.points, [](const Eigen::Vector3d& p) { return Eigen::Vector2d(p.head<2>()); }), kSamples,
                1.3);
  std::vector<std::pair<std::string, plot::Rgba>> legend = {{samplesLabel(s), kSamples}};
  if (circles) {
    const Eigen::Vector2d c = closed->axis.point.head<2>();
    chart.polyline(circle(c, closed->radius_min), kBoundary, 2.0, true);
    chart.polyline(circle(c, closed->radius_max), kBoundary, 2.0, true);
    legend.push_back({"closed form: r = " + robot::formatNumber(closed->radius_min) +
                          " and r = " + robot::formatNumber(closed->radius_max) + " m",
                      kBoundary});
  }
  chart.legend(legend);
  const std::string path = dir + "/workspace_top.png";
  chart.writePng(path);
  return path;
}

std::string writeSideView(const std::string& dir, const std::string& title, const robot::WorkspaceSamples& s,
                          const std::optional<robot::AnnularWorkspace>& closed) {
  double r_hi = s.radius_max, h_lo = s.height_min, h_hi = s.height_max;
  if (closed) {
    r_hi = std::max(r_hi, closed->radius_max);
    h_lo = std::min(h_lo, closed->height_min);
    h_hi = std::max(h_hi, closed->height_max);
  }
  const double size = std::max({r_hi, h_hi - h_lo, 1e-3});
  plot::ChartDef def;
  def.width = 1000;
  def.height = 700;
  def.title = title + ": side view";
  def.x_label = "radius from the first joint's axis (m)";
  def.y_label = "height along the axis (m)";
  def.x_min = 0;
  def.x_max = r_hi + 0.08 * size;
  def.y_min = h_lo - 0.1 * size;
  def.y_max = h_hi + 0.1 * size;
  def.equal_aspect = true;
  plot::Chart chart(def);
  const robot::WorkspaceAxis axis = s.axis;
  chart.scatter(
      thinned(s.points, [&axis](const Eigen::Vector3d& p) { return Eigen::Vector2d(axis.radius(p), axis.height(p)); }),
      kSamples, 1.3);
  std::vector<std::pair<std::string, plot::Rgba>> legend = {{samplesLabel(s), kSamples}};
  if (closed) {
    chart.polyline({{closed->radius_min, closed->height_min},
                    {closed->radius_max, closed->height_min},
                    {closed->radius_max, closed->height_max},
                    {closed->radius_min, closed->height_max}},
                   kBoundary, 2.0, true);
    legend.push_back({"closed form: [" + robot::formatNumber(closed->radius_min) + ", " +
                          robot::formatNumber(closed->radius_max) + "] x [" + robot::formatNumber(closed->height_min) +
                          ", " + robot::formatNumber(closed->height_max) + "] m",
                      kBoundary});
  }
  chart.legend(legend);
  const std::string path = dir + "/workspace_side.png";
  chart.writePng(path);
  return path;
}

std::string writePerspectiveView(const std::string& dir, const std::string& title, const robot::Model& model,
                                 const Eigen::VectorXd& q, const robot::WorkspaceSamples& s) {
  namespace render = render;
  render::RenderOptions options;
  options.ground = false;  // the workspace may reach below z = 0
  render::Renderer renderer(model, options);
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, q);
  render::Aabb box = renderer.bounds(X_WL);
  box.extend(s.box_min);
  box.extend(s.box_max);
  render::FramingDef framing;
  framing.width = 1000;
  framing.height = 800;
  framing.above_ground = false;
  const render::Camera camera = render::Camera::create(render::frameBox(box, framing));
  render::RenderOutputs outputs;
  outputs.depth = true;
  render::Frame frame;
  renderer.render(X_WL, camera, outputs, frame);
  // a point is drawn unless the robot's surface is in front of it (2 cm slack)
  std::vector<Eigen::Vector2d> visible;
  const size_t step = std::max<size_t>(1, (s.points.size() + kMostDrawn - 1) / kMostDrawn);
  for (size_t i = 0; i < s.points.size(); i += step) {
    const Eigen::Vector3d uvz = camera.project(s.points[i]);
    const int u = static_cast<int>(std::lround(uvz.x())), v = static_cast<int>(std::lround(uvz.y()));
    if (uvz.z() <= 0 || u < 0 || v < 0 || u >= camera.width() || v >= camera.height()) continue;
    const std::uint16_t d = frame.depth.at(u, v);
    if (d == 0 || uvz.z() / render::kDepthUnitM < d + 20.0) visible.emplace_back(uvz.x(), uvz.y());
  }
  const std::string path = dir + "/workspace_3d.png";
  plot::overlayPointsPng(
      frame.colour.width, frame.colour.height, frame.colour.pixels, visible, {0.95, 0.45, 0.05, 0.22}, 1.2,
      title + " at qpos " +
          [&q] {
            std::string t = "[";
            for (int i = 0; i < q.size(); ++i) t += (i ? ", " : "") + robot::formatNumber(q[i]);
            return t + "]";
          }(),
      path);
  return path;
}

}  // namespace drawing
