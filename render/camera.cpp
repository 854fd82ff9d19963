#include "render/camera.h"

#include <cmath>
#include <string>

#include "render/render_error.h"

namespace render {
namespace {

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string format(const Eigen::Vector3d& v) {
  return "(" + format(v.x()) + ", " + format(v.y()) + ", " + format(v.z()) + ")";
}

void checkFinite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) throw RenderError(std::string("camera ") + what + ": expected finite values, got " + format(v));
}

// points farther out than this lose their centimetres in the GPU's float32 arithmetic
constexpr double kMaxCoordinate = 1e6;  // metres

void checkPoint(const Eigen::Vector3d& p, const char* what) {
  checkFinite(p, what);
  if (p.cwiseAbs().maxCoeff() > kMaxCoordinate)
    throw RenderError(std::string("camera ") + what + ": expected coordinates within 1e6 m of the origin, got " +
                      format(p));
}

}  // namespace

Camera Camera::create(const CameraDef& def) {
  for (auto [side, what] : {std::pair{def.width, "width"}, std::pair{def.height, "height"}})
    if (side < 1 || side > kMaxImageSide)
      throw RenderError(std::string("camera ") + what + ": expected 1 to " + std::to_string(kMaxImageSide) +
                        " pixels, got " + std::to_string(side));
  if (!(def.fov_y_deg > 0.0 && def.fov_y_deg < 180.0))
    throw RenderError("camera fov: expected a vertical field of view in (0, 180) degrees, got " +
                      format(def.fov_y_deg));
  checkPoint(def.position, "position");
  checkPoint(def.look_at, "look_at");
  checkFinite(def.up, "up");
  if (!(def.near_m > 0.0 && std::isfinite(def.far_m) && def.far_m > def.near_m))
    throw RenderError("camera clipping: expected 0 < near < far, got near " + format(def.near_m) + " m, far " +
                      format(def.far_m) + " m");
  const Eigen::Vector3d forward = def.look_at - def.position;
  if (forward.norm() < 1e-9)
    throw RenderError("camera look_at: expected a point other than the camera position, got " + format(def.look_at));
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x_raw = z.cross(def.up);
  if (def.up.norm() < 1e-12 || x_raw.norm() < 1e-9 * def.up.norm())
    throw RenderError("camera up: expected a direction not parallel to the viewing direction, got " + format(def.up));
  const Eigen::Vector3d x = x_raw.normalized();  // right
  const Eigen::Vector3d y = z.cross(x);           // down
  Camera c;
  c.def_ = def;
  // R_WC has the camera axes as columns; X_CW is its inverse
  robot::Pose X_WC;
  X_WC.R.col(0) = x;
  X_WC.R.col(1) = y;
  X_WC.R.col(2) = z;
  X_WC.p = def.position;
  c.X_CW_ = X_WC.inverse();
  c.f_ = (def.height / 2.0) / std::tan(def.fov_y_deg * M_PI / 360.0);
  return c;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_C = X_CW_ * p_W;
  return {f_ * p_C.x() / p_C.z() + cx(), f_ * p_C.y() / p_C.z() + cy(), p_C.z()};
}

Eigen::Matrix4d Camera::glClipFromWorld() const {
  // GL eye axes are (x, -y, -z) of the OpenCV camera axes. With pixel centres at integers and the principal
  // point at the image centre the frustum is symmetric: x_ndc = 2 fx X / (W Z), y_ndc = -2 fy Y / (H Z).
  const double n = def_.near_m, f = def_.far_m;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * f_ / def_.width;
  P(1, 1) = 2.0 * f_ / def_.height;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;
  Eigen::Matrix4d gl_from_cv = Eigen::Matrix4d::Identity();
  gl_from_cv(1, 1) = -1.0;
  gl_from_cv(2, 2) = -1.0;
  return P * gl_from_cv * X_CW_.matrix();
}

}  // namespace render
