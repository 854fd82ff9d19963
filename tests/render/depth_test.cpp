// Depth images: millimetres along the optical axis, checked against boxes and the ground of known geometry.
#include <catch2/catch.hpp>

#include "ray_cast.h"
#include "render/camera_json.h"
#include "render/renderer.h"


TEST_CASE("depth at the centre pixel of a box seen face-on equals the distance to its front face within 2 mm",
          "[render]") {
  // a 0.6 x 0.8 x 0.5 box turned 30 degrees about z, its centre 0.4 m up
  const robot::Pose X_LG = robot::Pose::fromRpy({0, 0, M_PI / 6}, {1.0, 0.5, 0.4});
  const robot::Model model = render_test::boxModel({0.6, 0.8, 0.5}, X_LG);
  render::Renderer renderer(model);
  const std::vector<robot::Pose> X_WL = {robot::Pose::identity()};
  const Eigen::Vector3d n = X_LG.R.col(0), face = X_LG.p + 0.3 * n;
  for (double distance : {1.7, 3.2, 7.5}) {
    render::CameraDef def;
    def.position = face + distance * n;
    def.look_at = face;
    def.width = 641;  // odd, so that the optical axis passes through a pixel centre
    def.height = 481;
    const render::Camera camera = render::Camera::create(def);
    const render::Frame f = renderer.render(X_WL, camera, {false, true, false});
    INFO("distance " << distance << " m");
    CHECK(std::abs(f.depth.at(320, 240) * render::kDepthUnitM - distance) <= 0.002);
    // the whole face is at that depth, since it is perpendicular to the optical axis
    CHECK(std::abs(f.depth.at(320 + 20, 240 - 15) * render::kDepthUnitM - distance) <= 0.002);
  }
}

TEST_CASE("depth of a box seen obliquely and of the ground matches the analytic surface at pixel centres",
          "[render]") {
  const robot::Pose X_LG = robot::Pose::fromRpy({0, 0, 0.4}, {0.2, -0.3, 0.5});
  const robot::Model model = render_test::boxModel({1.0, 1.0, 1.0}, X_LG);
  render::Renderer renderer(model);
  const std::vector<robot::Pose> X_WL = {robot::Pose::identity()};
  render::CameraDef def;
  def.position = {3.5, -2.5, 2.2};
  def.look_at = {0.2, -0.3, 0.5};
  const render::Camera camera = render::Camera::create(def);
  const render_test::JsonCamera cam = render_test::JsonCamera::parse(render::cameraJson(camera, model));
  const render::Frame f = renderer.render(X_WL, camera, {false, true, true});
  int compared = 0;
  for (int v = 20; v < cam.height; v += 37)
    for (int u = 15; u < cam.width; u += 41) {
      const Eigen::Vector3d dir = cam.ray(u, v);
      const render_test::Hit hit = render_test::castRay(model, X_WL, cam.eye(), dir, true);
      // skip pixels near an edge of the box, where a neighbour meets something else
      bool clear = true;
      for (auto [du, dv] : {std::pair{-2, 0}, std::pair{2, 0}, std::pair{0, -2}, std::pair{0, 2}})
        clear &= render_test::castRay(model, X_WL, cam.eye(), cam.ray(u + du, v + dv), true).link == hit.link;
      if (!clear) continue;
      INFO("pixel (" << u << ", " << v << ")");
      if (hit.link == -2) {
        CHECK(f.depth.at(u, v) == 0);
        continue;
      }
      const double z = (cam.world_to_camera * (cam.eye() + hit.t * dir).homogeneous()).z();
      if (z > 65.0) continue;  // beyond what 16-bit millimetres hold
      CHECK(std::abs(f.depth.at(u, v) * cam.depth_unit_m - z) <= 0.002 + 1e-4 * z);
      CHECK(f.labels.at(u, v) == (hit.link == 0 ? 1 : 0));
      ++compared;
    }
  CHECK(compared > 100);
}

TEST_CASE("depth is 0 wherever nothing is drawn when the ground is off", "[render]") {
  const robot::Model model = render_test::boxModel({0.5, 0.5, 0.5}, robot::Pose::identity());
  render::RenderOptions options;
  options.ground = false;
  render::Renderer renderer(model, options);
  render::CameraDef def;
  def.position = {4, 0, 0};
  def.look_at = {0, 0, 0};
  const render::Frame f = renderer.render({robot::Pose::identity()}, render::Camera::create(def), {false, true, true});
  CHECK(f.depth.at(0, 0) == 0);
  CHECK(f.depth.at(639, 479) == 0);
  CHECK(f.depth.at(320, 240) == Approx(3750).margin(2));
  CHECK(f.labels.at(320, 240) == 1);
}
