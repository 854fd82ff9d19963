// The orthographic light camera of a frame's shadow map, fitted around what casts shadows, and the part of the
// ground its map covers. Internal to the renderer.
#pragma once

#include <Eigen/Core>

#include "sim/render/framing.h"

namespace sim::render {

/// The light camera of one frame: a square of half side r around a sphere, looking along -l.
struct LightFrame {
  Eigen::Matrix4d texture_from_world = Eigen::Matrix4d::Identity();  ///< to [0, 1]^3 shadow map coordinates
  Eigen::Matrix4d clip_from_world = Eigen::Matrix4d::Identity();     ///< to clip space, for drawing the map
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();                     ///< the light camera's position, W, metres
  Eigen::Vector3d x = Eigen::Vector3d::UnitX();                      ///< its right axis in W
  Eigen::Vector3d y = Eigen::Vector3d::UnitY();                      ///< its up axis in W
  Eigen::Vector3d l = Eigen::Vector3d::UnitZ();                      ///< towards the light in W (unit)
  double r = 0.0;                                                    ///< half side of the square, metres
};

/// The light camera around the sphere of centre `c` and radius `r` (metres), lit from direction `to_light`,
/// deep enough to reach the ground z = 0 below the sphere.
LightFrame lightFrame(const Eigen::Vector3d& to_light, const Eigen::Vector3d& c, double r);
/// The xy box on the ground z = 0 that the light camera's square covers, seen along the light.
Aabb shadowFootprint(const LightFrame& f);

}  // namespace sim::render
