// The sky and the unshadowed ground are drawn once per camera and kept for the last few cameras: a renderer whose
// camera moves, changes size, goes below the ground and comes back must draw exactly what a fresh renderer draws
// for that camera and pose, whatever it drew before.
#include <catch2/catch.hpp>

#include <vector>

#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "render/renderer.h"


namespace {

render::Camera camera(const Eigen::Vector3d& position, int width, int height, double fov_deg = 45.0) {
  render::CameraDef def;
  def.position = position;
  def.look_at = Eigen::Vector3d(0.5, 0.0, 0.8);
  def.width = width;
  def.height = height;
  def.fov_y_deg = fov_deg;
  return render::Camera::create(def);
}

}  // namespace

TEST_CASE("a renderer whose camera moves and comes back draws the bytes a fresh renderer draws", "[render]") {
  const robot::Model model = robot::toyArmModel();
  const render::Camera high = camera({6.0, -5.0, 4.0}, 200, 150);     // no sky in view
  const render::Camera low = camera({4.0, 4.0, 1.0}, 200, 150);       // sky above the horizon
  const render::Camera small = camera({6.0, -5.0, 4.0}, 160, 120);    // as `high`, another size
  const render::Camera wide = camera({6.0, -5.0, 4.0}, 200, 150, 70);  // as `high`, another field of view
  const render::Camera below = camera({5.0, 4.0, -1.0}, 200, 150);    // under the ground
  const render::Camera side = camera({0.0, -7.0, 2.0}, 200, 150);
  const render::Camera back = camera({-6.0, 2.0, 3.0}, 200, 150);
  // more cameras than are kept at once, in a cycle, then back and forth
  const std::vector<const render::Camera*> cameras = {&high, &low,  &small, &high, &wide, &below, &high, &side,
                                                      &back, &low,  &high,  &wide, &low,  &high, &low};
  for (bool ground : {true, false})
    for (int samples : {1, 4})
      for (bool shadows : {false, true}) {
        if (!ground && shadows) continue;
        INFO("ground " << ground << ", samples " << samples << ", shadows " << shadows);
        render::RenderOptions o;
        o.samples = samples;
        o.shadows = shadows;
        o.ground = ground;
        render::Renderer kept(model, o);
        render::Renderer other(model, o);  // drawn in between, in its own context
        for (std::size_t i = 0; i < cameras.size(); ++i) {
          INFO("frame " << i);
          const Eigen::Vector3d q(0.3 * static_cast<double>(i) - 1.5, 0.9 - 0.2 * static_cast<double>(i), 0.3);
          const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, q);
          // depth and labels asked for now and then: their pass must not disturb the kept images
          const render::RenderOutputs outputs{true, i % 3 == 1, i % 3 == 1};
          render::Frame from_kept, from_other, from_fresh;
          kept.render(X_WL, *cameras[i], outputs, from_kept);
          other.render(X_WL, *cameras[(i + 1) % cameras.size()], {}, from_other);
          render::Renderer fresh(model, o);
          fresh.render(X_WL, *cameras[i], {}, from_fresh);
          REQUIRE(from_kept.colour.width == cameras[i]->width());
          CHECK(from_kept.colour.pixels == from_fresh.colour.pixels);
        }
      }
}
