// Camera placement around what is to be seen: boxes in the world, the box a robot can sweep, and a camera
// definition that frames a box from a given direction.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "robot/model/model.h"
#include "render/camera.h"

namespace render {

class Renderer;

/// An axis-aligned box in the world frame, metres; empty until a point is added.
struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());   ///< lowest corner
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());  ///< highest corner

  /// True when no point has been added.
  bool empty() const { return !(min.array() <= max.array()).all(); }
  /// Grows the box to hold `p`.
  void extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  /// Grows the box to hold `b`.
  void extend(const Aabb& b) {
    if (!b.empty()) {
      extend(b.min);
      extend(b.max);
    }
  }
  /// The centre, metres.
  Eigen::Vector3d centre() const { return (min + max) / 2.0; }
};

/// How to frame a box: the direction to look from and the image it must fit in.
struct FramingDef {
  Eigen::Vector3d view_direction{1.0, -0.85, 0.78};  ///< from the box centre towards the camera, W, any length
  double fov_y_deg = 40.0;                           ///< vertical field of view, degrees
  int width = 640;                                   ///< image width, pixels
  int height = 480;                                  ///< image height, pixels
  double fill = 0.92;   ///< the largest fraction of the image width and height the box's projection may span
  bool above_ground = true;  ///< ignore the part of the box below z = 0 (hidden under the ground)
};

/// The nearest camera on the line from the centre of the points' box along view_direction that sees every point
/// within `fill` of the image, looking at that centre with +z up.
/// @throws RenderError for no points, a vertical or zero view_direction, fill outside (0, 1], a bad size.
CameraDef framePoints(const std::vector<Eigen::Vector3d>& points, const FramingDef& def = {});
/// framePoints of the eight corners of `box`.
CameraDef frameBox(const Aabb& box, const FramingDef& def = {});

/// The corners of every visual's bounding box of `model` (world frame, metres) over `samples` configurations
/// drawn uniformly within the joint limits (continuous joints over [-pi, pi]) with a fixed `seed`, plus q = 0;
/// `renderer` must draw `model`. Corners below the ground (z < 0) are lifted onto it.
std::vector<Eigen::Vector3d> workspacePoints(const robot::Model& model, const Renderer& renderer, int samples = 512,
                                             unsigned seed = 1);
/// The box around workspacePoints.
Aabb workspaceBounds(const robot::Model& model, const Renderer& renderer, int samples = 512, unsigned seed = 1);

}  // namespace render
