// Plots of a finished scene's cases, beside its logs: CASE_deviation.png (the largest simulated-vs-analytic
// position and rotation error over time, log scale) and CASE_joints.png (joint positions with their targets
// dashed, velocities and, where logged, efforts over time), drawn from the logs as written (scenes/pose_log_reader.h).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "scenes/pose_log_reader.h"
#include "scenes/scene_def.h"

namespace drawing {

/// One line of a plot: its legend label and its points (time in s, the value in the plot's unit).
struct PlotSeries {
  std::string label;
  std::vector<Eigen::Vector2d> points;
  bool dashed = false;  ///< a target, drawn dashed in its joint's colour
  int colour = 0;       ///< the palette index its colour comes from (a joint's series share one)
};

/// The most logged points a series is drawn with: longer logs are thinned to every k-th logged point (the first and
/// last kept), so every point drawn is a logged one.
inline constexpr std::size_t kMaxPlotPoints = 4000;

/// The deviation plot's series: per logged step, the largest position error (m) and rotation error (rad) over the
/// case's logged links.
std::vector<PlotSeries> deviationSeries(const scenes::CaseTrack& track);
/// The joint plots' series, per joint: `quantity` 0 positions (with the targets, dashed, where the motors had
/// one), 1 velocities, 2 efforts (none when no effort was logged).
std::vector<PlotSeries> jointSeries(const scenes::JointTrack& track, int quantity);

/// Draws the plots of every case of `scene` from the logs in `folder` (poses.csv; joints.csv when the scene writes
/// it) and writes them there atomically: CASE_deviation.png, and CASE_joints.png when joints are logged (a robot
/// without movable joints has none), for every case logged at two steps or more (log_every > 0). Returns the
/// file names written. @throws plot::PlotError or scenes::PoseLogError naming the file.
std::vector<std::string> writeScenePlots(const scenes::SceneDef& scene, const std::string& folder);

}  // namespace drawing
