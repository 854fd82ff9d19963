// The sky and the unshadowed ground are drawn once per camera and kept: a renderer whose camera moves, changes
// size and comes back must draw exactly what a fresh renderer draws for that camera and pose.
#include <catch2/catch.hpp>

#include <vector>

#include "robot/kinematics.h"
#include "robot/toy_arm.h"
#include "sim/render/renderer.h"

namespace render = sim::render;

namespace {

render::Camera camera(const Eigen::Vector3d& position, int width, int height) {
  render::CameraDef def;
  def.position = position;
  def.look_at = Eigen::Vector3d(0.5, 0.0, 0.8);
  def.width = width;
  def.height = height;
  return render::Camera::create(def);
}

}  // namespace

TEST_CASE("a renderer whose camera moves and comes back draws the bytes a fresh renderer draws", "[render]") {
  const robot::Model model = robot::toyArmModel();
  // A from high up (no sky), B low (sky above the horizon), C as A but another size
  const render::Camera a = camera({6.0, -5.0, 4.0}, 200, 150);
  const render::Camera b = camera({4.0, 4.0, 1.0}, 200, 150);
  const render::Camera c = camera({6.0, -5.0, 4.0}, 160, 120);
  const std::vector<Eigen::Vector3d> qs = {{0.2, -0.4, 0.1}, {-0.9, 0.7, 0.5}, {1.3, 0.2, 0.3}, {0.0, 0.0, 0.0}};
  const std::vector<const render::Camera*> cameras = {&a, &b, &c, &a};
  for (int samples : {1, 4})
    for (bool shadows : {false, true}) {
      INFO("samples " << samples << ", shadows " << shadows);
      render::RenderOptions o;
      o.samples = samples;
      o.shadows = shadows;
      render::Renderer kept(model, o);
      render::Frame previous;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        INFO("frame " << i);
        const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, qs[i]);
        render::Frame from_kept, from_fresh;
        kept.render(X_WL, *cameras[i], {}, from_kept);
        render::Renderer fresh(model, o);
        fresh.render(X_WL, *cameras[i], {}, from_fresh);
        CHECK(from_kept.colour.width == cameras[i]->width());
        CHECK(from_kept.colour.pixels == from_fresh.colour.pixels);
        // each frame differs from the one before: a stale backdrop could not pass for a fresh one
        if (i > 0 && previous.colour.width == from_kept.colour.width)
          CHECK(previous.colour.pixels != from_kept.colour.pixels);
        previous = from_kept;
      }
    }
}
