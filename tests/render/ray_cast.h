// An analytic ray caster over a model's primitive visuals and the ground plane, independent of the renderer, and
// a pinhole camera read back from the camera JSON the renderer writes.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/model/model.h"

namespace render_test {

/// The camera as the JSON describes it: intrinsics and world_to_camera, OpenCV convention.
struct JsonCamera {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Matrix4d world_to_camera = Eigen::Matrix4d::Identity();
  double depth_unit_m = 0;

  /// Parses cameraJson() text. Fails the test if a key is missing.
  static JsonCamera parse(const std::string& json);
  /// Pixel (u right, v down) and depth z of a world point.
  Eigen::Vector3d project(const Eigen::Vector3d& p_W) const;
  /// The camera centre in the world.
  Eigen::Vector3d eye() const;
  /// The unit world direction of the ray through pixel (u, v).
  Eigen::Vector3d ray(double u, double v) const;
};

/// What a ray meets first: the link index (-1 for the ground, -2 for nothing) and the distance along it.
struct Hit {
  int link = -2;
  double t = 1e300;
};

/// Casts a ray (unit direction) against every primitive visual of the model at X_WL and, if `ground`, the plane
/// z = 0 within |x|, |y| <= ground_half_size. Meshes are ignored.
Hit castRay(const robot::Model& model, const std::vector<robot::Pose>& X_WL, const Eigen::Vector3d& origin,
            const Eigen::Vector3d& dir, bool ground, double ground_half_size = 60.0);

/// A one-link model carrying a single box visual of `size` metres at X_LG.
robot::Model boxModel(const Eigen::Vector3d& size, const robot::Pose& X_LG);

}  // namespace render_test
