// The orthographic light camera of a frame's shadow map, fitted around what casts shadows in the light's own
// axes, and the part of the ground its map covers. Internal to the renderer.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "render/framing.h"

namespace render {

/// The light camera of one frame: a rectangle of half sides rx, ry across the light, looking along -l.
struct LightFrame {
  Eigen::Matrix4d texture_from_world = Eigen::Matrix4d::Identity();  ///< to [0, 1]^3 shadow map coordinates
  Eigen::Matrix4d clip_from_world = Eigen::Matrix4d::Identity();     ///< to clip space, for drawing the map
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  ///< centre of the light camera's near rectangle, W, metres
  Eigen::Vector3d x = Eigen::Vector3d::UnitX();   ///< its right axis in W
  Eigen::Vector3d y = Eigen::Vector3d::UnitY();   ///< its up axis in W
  Eigen::Vector3d l = Eigen::Vector3d::UnitZ();   ///< towards the light in W (unit)
  double rx = 0.0;                                ///< half side along x, metres
  double ry = 0.0;                                ///< half side along y, metres

  /// The larger shadow map texel side, metres, for a map of `size` texels a side.
  double texel(int size) const { return 2.0 * std::max(rx, ry) / size; }
};

/// The light camera lit from direction `to_light` (W, z > 0) whose rectangle holds every point of `points` (W,
/// metres, at least one) with a margin, deep enough to reach the ground z = ground_z under that rectangle.
LightFrame lightFrame(const Eigen::Vector3d& to_light, const std::vector<Eigen::Vector3d>& points,
                      double ground_z = 0.0);
/// The xy box on the ground z = ground_z that the light camera's rectangle covers, seen along the light.
Aabb shadowFootprint(const LightFrame& f, double ground_z = 0.0);

}  // namespace render
