// The 4x multisampled image, whose shapes are drawn multisampled over a single-sampled ground and sky: it is the
// single-sampled image but at the shapes' edges, and shapes sunk into the ground are hidden below it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>

#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "render/renderer.h"


namespace {

// a red 1 m crate
world::BodyDef redCrate() {
  world::BodyDef crate;
  crate.name = "crate";
  crate.geometry = robot::Geometry::box(Eigen::Vector3d(1.0, 1.0, 1.0));
  crate.rgba = Eigen::Vector4d(0.9, 0.2, 0.3, 1.0);
  return crate;
}

// the largest difference of the three channels at pixel i
int channelDifference(const render::RgbImage& a, const render::RgbImage& b, std::size_t i) {
  int d = 0;
  for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a.pixels[3 * i + c]} - int{b.pixels[3 * i + c]}));
  return d;
}

// whether pixel (x, y) of `image` is away from any edge: its 8 neighbours within `tolerance` of it
bool awayFromEdges(const render::RgbImage& image, int x, int y, int tolerance) {
  const auto i = static_cast<std::size_t>(y) * image.width + x;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const auto j = static_cast<std::size_t>(y + dy) * image.width + (x + dx);
      for (std::size_t c = 0; c < 3; ++c)
        if (std::abs(int{image.pixels[3 * i + c]} - int{image.pixels[3 * j + c]}) > tolerance) return false;
    }
  return true;
}

}  // namespace

TEST_CASE("a multisampled frame is the single-sampled one but at edges, with a sunk prop cut off at the ground",
          "[render]") {
  const robot::Model model = robot::toyArmModel();
  // a crate sunk half into the ground, seen obliquely: drawn whole, its lower half would show over the ground
  const std::vector<world::BodyDef> props = {redCrate()};
  const std::vector<robot::Pose> X_WB = {robot::Pose::fromRpy({0, 0, 0.4}, {2.5, -2.0, 0.0})};
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, Eigen::Vector3d(0.6, -0.3, 0.2));
  render::CameraDef def;
  def.position = Eigen::Vector3d(7.0, -6.0, 2.5);
  def.look_at = Eigen::Vector3d(1.0, -1.0, 0.8);
  def.width = 320;
  def.height = 240;
  const render::Camera camera = render::Camera::create(def);
  for (bool shadows : {false, true}) {
    INFO("shadows " << shadows);
    render::RenderOptions one, four;
    one.samples = 1;
    four.samples = 4;
    one.shadows = four.shadows = shadows;
    render::Renderer single(model, props, one), multi(model, props, four);
    render::Frame a, b;
    single.render(X_WL, X_WB, camera, {}, a);
    multi.render(X_WL, X_WB, camera, {}, b);
    REQUIRE(a.colour.pixels.size() == b.colour.pixels.size());
    // the shapes' edges differ (antialiased); away from them, ground and sky included, the images are the same
    // but for rounding: no part of the crate below the ground shows
    std::size_t edges = 0, elsewhere = 0;
    for (int y = 1; y + 1 < def.height; ++y)
      for (int x = 1; x + 1 < def.width; ++x) {
        if (channelDifference(a.colour, b.colour, static_cast<std::size_t>(y) * def.width + x) <= 12) continue;
        if (awayFromEdges(a.colour, x, y, 12))
          ++elsewhere;
        else
          ++edges;
      }
    CHECK(edges > 100);
    CHECK(elsewhere < 20);
  }
}

TEST_CASE("without a ground, shapes below its height are drawn, multisampled or not", "[render]") {
  const robot::Model model = robot::toyArmModel();
  const std::vector<world::BodyDef> props = {redCrate()};
  const std::vector<robot::Pose> X_WB = {robot::Pose::fromRpy({0, 0, 0}, {2.5, -2.0, -3.0})};
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, Eigen::Vector3d(0.6, -0.3, 0.2));
  render::CameraDef def;
  def.position = Eigen::Vector3d(7.0, -6.0, 1.0);
  def.look_at = X_WB[0].p;
  def.width = 161;  // odd: the optical axis, through the crate's centre, passes through the middle pixel
  def.height = 121;
  const render::Camera camera = render::Camera::create(def);
  for (int samples : {1, 4}) {
    INFO(samples << " samples");
    render::RenderOptions o;
    o.samples = samples;
    o.ground = false;
    render::Renderer renderer(model, props, o);
    render::Frame f;
    renderer.render(X_WL, X_WB, camera, {}, f);
    const std::uint8_t* centre = f.colour.at(80, 60);
    CHECK(centre[0] > 2 * centre[1]);  // the red crate, not the sky
    CHECK(centre[0] > 2 * centre[2]);
  }
}
