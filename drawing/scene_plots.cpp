#include "drawing/scene_plots.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot/chart.h"

namespace drawing {
namespace {

// the logged row indices drawn: every one, or every k-th with the first and the last
std::vector<std::size_t> drawnRows(std::size_t n) {
  std::vector<std::size_t> rows;
  const std::size_t k = n <= kMaxPlotPoints ? 1 : (n + kMaxPlotPoints - 1) / kMaxPlotPoints;
  for (std::size_t i = 0; i < n; i += k) rows.push_back(i);
  if (n > 0 && rows.back() != n - 1) rows.push_back(n - 1);
  return rows;
}

const plot::Rgba kPalette[] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17}, {1.00, 0.50, 0.05},
                               {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
                               {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};

// one chart of `series` over the logged time span
image::RgbImage drawChart(const std::vector<PlotSeries>& series, const std::string& title, const std::string& y_label,
                          bool log_scale, int height) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const PlotSeries& s : series)
    for (const Eigen::Vector2d& p : s.points) {
      if (!std::isfinite(p.y())) continue;
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
      if (log_scale && !(p.y() > 0)) continue;
      y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
  if (!(x1 > x0)) x0 = std::isfinite(x0) ? x0 - 0.5 : 0, x1 = x0 + 1;
  plot::ChartDef def;
  def.width = 900, def.height = height;
  def.title = title, def.x_label = "time (s)", def.y_label = y_label;
  def.x_min = x0, def.x_max = x1;
  def.y_log = log_scale;
  if (log_scale) {
    // decades around the values; zeros (nothing to compare, or an exact match) sit on the floor
    if (!std::isfinite(y0)) y0 = 1e-16, y1 = 1e-16;
    def.y_min = std::pow(10.0, std::floor(std::log10(std::max(y0, 1e-18))));
    def.y_max = std::pow(10.0, std::ceil(std::log10(y1)) + (y1 == y0 ? 1 : 0));
    if (!(def.y_max > def.y_min)) def.y_max = def.y_min * 10;
  } else {
    if (!std::isfinite(y0)) y0 = -1, y1 = 1;
    const double pad = std::max(1e-9, 0.06 * (y1 - y0));
    def.y_min = y0 - pad, def.y_max = y1 + pad;
  }
  plot::Chart chart(def);
  std::vector<std::pair<std::string, plot::Rgba>> legend;
  for (const PlotSeries& s : series) {
    const plot::Rgba colour = kPalette[static_cast<std::size_t>(s.colour) % std::size(kPalette)];
    // NaN points (a joint without a target at some steps) break the line
    std::vector<Eigen::Vector2d> run;
    for (const Eigen::Vector2d& p : s.points) {
      if (std::isfinite(p.y())) {
        run.push_back(p);
        continue;
      }
      chart.polyline(run, colour, 2.0, false, s.dashed);
      run.clear();
    }
    chart.polyline(run, colour, 2.0, false, s.dashed);
    if (!s.dashed && legend.size() < 12) legend.emplace_back(s.label, colour);
  }
  if (!legend.empty()) chart.legend(legend);
  return chart.finishImage();
}

}  // namespace

std::vector<PlotSeries> deviationSeries(const scenes::CaseTrack& track) {
  PlotSeries p{"position (m)", {}, false, 0}, r{"rotation (rad)", {}, false, 1};
  for (std::size_t i : drawnRows(track.times.size())) {
    p.points.emplace_back(track.times[i], track.max_position_error[i]);
    r.points.emplace_back(track.times[i], track.max_rotation_error[i]);
  }
  return {p, r};
}

std::vector<PlotSeries> jointSeries(const scenes::JointTrack& track, int quantity) {
  const auto& values = quantity == 0 ? track.position : quantity == 1 ? track.velocity : track.effort;
  const std::vector<std::size_t> rows = drawnRows(track.times.size());
  std::vector<PlotSeries> out;
  for (std::size_t j = 0; j < track.joints.size(); ++j) {
    PlotSeries s{track.joints[j], {}, false, static_cast<int>(j)};
    bool any = false;
    for (std::size_t i : rows) {
      s.points.emplace_back(track.times[i], values[i][j]);
      any = any || std::isfinite(values[i][j]);
    }
    if (any) out.push_back(std::move(s));
    if (quantity != 0) continue;
    PlotSeries target{track.joints[j] + " target", {}, true, static_cast<int>(j)};
    bool targeted = false;
    for (std::size_t i : rows) {
      target.points.emplace_back(track.times[i], track.target[i][j]);
      targeted = targeted || std::isfinite(track.target[i][j]);
    }
    if (targeted) out.push_back(std::move(target));
  }
  return out;
}

std::vector<std::string> writeScenePlots(const scenes::SceneDef& scene, const std::string& folder) {
  // each log read once for all cases; a robot without movable joints logs none, and its cases get no joint plot
  const auto poses = scenes::readCaseTracks(folder + "/poses.csv");
  const auto joints = scene.output.joint_states ? scenes::readJointTracks(folder + "/joints.csv")
                                                : std::vector<std::pair<std::string, scenes::JointTrack>>{};
  const auto find = [](const auto& tracks, const std::string& name) {
    const auto it = std::find_if(tracks.begin(), tracks.end(), [&](const auto& t) { return t.first == name; });
    return it == tracks.end() ? nullptr : &it->second;
  };
  std::vector<std::string> written;
  for (const scenes::CaseDef& c : scene.cases) {
    const scenes::CaseTrack* track = find(poses, c.name);
    if (!track || track->times.size() < 2) continue;  // only the final state logged (log_every: 0): nothing to draw
    const std::string deviation = c.name + "_deviation.png";
    plot::writeStackedPng({drawChart(deviationSeries(*track), c.name + ": largest deviation from the analytic model",
                                     "deviation (m, rad)", true, 520)},
                          folder + "/" + deviation, io::ExistingPath::Replace);
    written.push_back(deviation);
    const scenes::JointTrack* joint = find(joints, c.name);
    if (!joint) continue;
    std::vector<image::RgbImage> charts = {
        drawChart(jointSeries(*joint, 0), c.name + ": joint positions (targets dashed)", "position (rad, m)", false, 420),
        drawChart(jointSeries(*joint, 1), c.name + ": joint velocities", "velocity (rad/s, m/s)", false, 420)};
    const std::vector<PlotSeries> efforts = jointSeries(*joint, 2);
    if (!efforts.empty())
      charts.push_back(drawChart(efforts, c.name + ": joint efforts (motor and feed-forward)", "effort (N m, N)", false, 420));
    const std::string name = c.name + "_joints.png";
    plot::writeStackedPng(charts, folder + "/" + name, io::ExistingPath::Replace);
    written.push_back(name);
  }
  return written;
}

}  // namespace drawing
