// A camera of a world, as plain data with defaults: a pinhole at a position looking at a point, its field of view
// and image size. A scene's `cameras:`, the CLI and Python fill it; render::Camera validates it once and derives
// the intrinsics and extrinsics from it.
#pragma once

#include <Eigen/Core>
#include <string>

namespace world {

/// The largest image width or height a camera takes, pixels.
inline constexpr int kMaxImageSide = 8192;

/// A camera in the world frame W (metres, degrees).
struct CameraDef {
  std::string name = "camera";                 ///< unique among a scene's cameras; names its snapshot files
  Eigen::Vector3d position{6.5, -6.5, 5.0};    ///< optical centre in W, metres
  Eigen::Vector3d look_at{0.0, 1.2, 1.0};      ///< a point on the optical axis in W, metres
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< the world direction that appears up in the image
  double fov_y_deg = 45.0;                     ///< vertical field of view, degrees, in (0, 180)
  int width = 640;                             ///< image width, pixels, 1 to kMaxImageSide
  int height = 480;                            ///< image height, pixels, 1 to kMaxImageSide
  double near_m = 0.05;                        ///< near clipping distance along the optical axis, metres
  double far_m = 500.0;                        ///< far clipping distance along the optical axis, metres
};

}  // namespace world
