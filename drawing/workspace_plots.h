// The workspace command's PNG plots: a top view (x-y) and a side view (radius-height) of the sampled points with
// the closed-form boundary over them when there is one, and a 3-D view of the points around the rendered robot.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/analysis/workspace.h"
#include "robot/analysis/workspace_closed_form.h"

namespace drawing {

/// Writes DIR/workspace_top.png: the samples' x and y (metres, equal scale) and, when the closed form exists and
/// its axis is vertical, its two boundary circles. @throws plot::PlotError naming the file.
std::string writeTopView(const std::string& dir, const std::string& title, const robot::WorkspaceSamples& s,
                         const std::optional<robot::AnnularWorkspace>& closed);
/// Writes DIR/workspace_side.png: each sample's radius about and height along the first joint's axis (metres),
/// with the closed form's rectangle [r_min, r_max] x [h_min, h_max]. @throws plot::PlotError naming the file.
std::string writeSideView(const std::string& dir, const std::string& title, const robot::WorkspaceSamples& s,
                          const std::optional<robot::AnnularWorkspace>& closed);
/// Writes DIR/workspace_3d.png: the robot rendered at q, the samples drawn over it where not hidden behind it.
/// @throws render::RenderError or plot::PlotError.
std::string writePerspectiveView(const std::string& dir, const std::string& title, const robot::Model& model,
                                 const Eigen::VectorXd& q, const robot::WorkspaceSamples& s);

}  // namespace drawing
