// A pinhole camera: where it is, where it looks, its field of view and image size, and the intrinsics and
// extrinsics that follow in the OpenCV convention (x right, y down, z forward, pixel centres at integers).
#pragma once

#include <Eigen/Core>

#include "robot/math/pose.h"
#include "world/camera_def.h"

namespace render {

using world::kMaxImageSide;
/// A camera definition in the world frame W (metres, degrees): world::CameraDef. Validated once by Camera::create.
using world::CameraDef;

/// A validated camera. Square pixels: fx = fy = (height / 2) / tan(fov_y / 2); the principal point is the
/// image centre, cx = (width - 1) / 2, cy = (height - 1) / 2, since pixel centres sit at integer coordinates.
class Camera {
 public:
  /// Validates `def` and derives the intrinsics and X_CW.
  /// @throws RenderError naming the field: a size outside 1..kMaxImageSide, a field of view outside (0, 180),
  /// look_at equal to position, up parallel to the viewing direction, near <= 0 or far <= near, a non-finite
  /// value.
  static Camera create(const CameraDef& def);

  /// The definition it was created from.
  const CameraDef& def() const { return def_; }
  /// Image width, pixels.
  int width() const { return def_.width; }
  /// Image height, pixels.
  int height() const { return def_.height; }
  /// Focal length along x, pixels.
  double fx() const { return f_; }
  /// Focal length along y, pixels.
  double fy() const { return f_; }
  /// Principal point x, pixels.
  double cx() const { return (def_.width - 1) / 2.0; }
  /// Principal point y, pixels.
  double cy() const { return (def_.height - 1) / 2.0; }
  /// The world in the camera frame C (OpenCV axes): p_C = X_CW * p_W. This is the "world_to_camera" matrix.
  const robot::Pose& X_CW() const { return X_CW_; }
  /// The pixel coordinates (u right, v down) of a world point, and its depth z_C in metres (<= 0: behind).
  Eigen::Vector3d project(const Eigen::Vector3d& p_W) const;
  /// The OpenGL clip-from-world matrix that draws exactly the image this camera's intrinsics describe.
  Eigen::Matrix4d glClipFromWorld() const;

 private:
  CameraDef def_;
  robot::Pose X_CW_;
  double f_ = 0.0;
};

}  // namespace render
