// Props: free bodies drawn beside the robot, in the colour, depth and label images, with shadows; and the scene
// snapshots that draw a scene's bodies.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../tools/cli_runner.h"
#include "ray_cast.h"
#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "scenes/robot_source.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_runner.h"
#include "render/camera_json.h"
#include "image/png.h"
#include "render/render_error.h"
#include "render/renderer.h"
#include "drawing/scene_snapshots.h"

using Catch::Matchers::Contains;

namespace {

// A free body to draw: its name, shape and colour (the rest, unused by the renderer, at their defaults).
world::BodyDef prop(const std::string& name, const robot::Geometry& geometry, const Eigen::Vector4d& rgba) {
  world::BodyDef b;
  b.name = name;
  b.geometry = geometry;
  b.rgba = rgba;
  return b;
}

// A box prop of 0.6 x 0.8 x 0.5 m turned 30 degrees about z, beside the toy arm (which stands at the origin).
world::BodyDef crate() {
  return prop("crate", robot::Geometry::box(Eigen::Vector3d(0.6, 0.8, 0.5)), Eigen::Vector4d(0.9, 0.2, 0.3, 1.0));
}
const robot::Pose kCrateX_WB = robot::Pose::fromRpy({0, 0, M_PI / 6}, {3.0, -2.5, 0.25});

// The pixel (u right, v down) where a world point projects, rounded to the nearest pixel centre.
std::pair<int, int> pixelOf(const render::Camera& camera, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d uvz = camera.project(p_W);
  return {static_cast<int>(std::lround(uvz.x())), static_cast<int>(std::lround(uvz.y()))};
}

}  // namespace

TEST_CASE("a box prop seen face-on shows in the depth image at the distance to its front face within 2 mm",
          "[render]") {
  const robot::Model model = robot::toyArmModel();
  render::Renderer renderer(model, {crate()});
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, Eigen::Vector3d(0, 0, 0));
  const Eigen::Vector3d n = kCrateX_WB.R.col(0), face = kCrateX_WB.p + 0.3 * n;
  for (double distance : {1.5, 4.0}) {
    render::CameraDef def;
    def.position = face + distance * n;
    def.look_at = face;
    def.width = 321;  // odd, so that the optical axis passes through a pixel centre
    def.height = 241;
    render::Frame f;
    renderer.render(X_WL, {kCrateX_WB}, render::Camera::create(def), {false, true, true}, f);
    INFO("distance " << distance << " m");
    CHECK(std::abs(f.depth.at(160, 120) * render::kDepthUnitM - distance) <= 0.002);
    CHECK(std::abs(f.depth.at(160 + 10, 120 - 8) * render::kDepthUnitM - distance) <= 0.002);
    CHECK(f.labels.at(160, 120) == render::propLabel(static_cast<int>(model.links().size()), 0));
  }
}

TEST_CASE("props get the labels after the links, and the camera JSON names them", "[render]") {
  const robot::Model model = robot::toyArmModel();
  const int links = static_cast<int>(model.links().size());
  const world::BodyDef ball = prop("ball", robot::Geometry::sphere(0.3), Eigen::Vector4d(0.2, 0.4, 0.9, 1.0));
  const world::BodyDef can = prop("can", robot::Geometry::cylinder(0.25, 0.6), Eigen::Vector4d(0.8, 0.8, 0.8, 1.0));
  render::Renderer renderer(model, {ball, can});
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, Eigen::Vector3d(0, 0, 0));
  const std::vector<robot::Pose> X_WB = {robot::Pose::fromRpy({0, 0, 0}, {3.0, -2.0, 0.3}),
                                         robot::Pose::fromRpy({0, 0, 0}, {2.0, -3.5, 0.3})};
  render::CameraDef def;
  def.position = {8.0, -8.0, 3.0};
  def.look_at = {2.5, -2.75, 0.3};
  const render::Camera camera = render::Camera::create(def);
  render::Frame f;
  renderer.render(X_WL, X_WB, camera, {false, false, true}, f);
  for (int i = 0; i < 2; ++i) {
    const auto [u, v] = pixelOf(camera, X_WB[static_cast<size_t>(i)].p);
    INFO("prop " << i);
    CHECK(f.labels.at(u, v) == render::propLabel(links, i));
  }
  const nlohmann::json j = nlohmann::json::parse(render::cameraJson(camera, model, renderer.props()));
  CHECK(j["labels"].size() == model.links().size() + 2);
  CHECK(j["labels"][std::to_string(render::propLabel(links, 0))] == "ball");
  CHECK(j["labels"][std::to_string(render::propLabel(links, 1))] == "can");
  CHECK(renderer.triangleCount() > render::Renderer(model).triangleCount());
}

TEST_CASE("a prop casts a shadow on the ground along the light", "[render]") {
  const robot::Model model = robot::toyArmModel();
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, Eigen::Vector3d(0, 0, 0));
  render::RenderOptions lit, unlit;
  unlit.shadows = false;
  render::Renderer with(model, {crate()}, lit), without(model, {crate()}, unlit);
  // the crate lifted 1 m, so that its shadow falls on open ground: its centre's shadow, seen from above
  const robot::Pose X_WB = robot::Pose::fromRpy({0, 0, 0}, {3.0, -2.5, 1.0});
  const Eigen::Vector3d l = lit.to_light.normalized();
  const Eigen::Vector3d shadow = X_WB.p - (X_WB.p.z() / l.z()) * l;
  render::CameraDef def;
  def.position = shadow + Eigen::Vector3d(0.5, -4.0, 6.0);
  def.look_at = shadow;
  const render::Camera camera = render::Camera::create(def);
  render::Frame a, b;
  with.render(X_WL, {X_WB}, camera, {}, a);
  without.render(X_WL, {X_WB}, camera, {}, b);
  const auto [u, v] = pixelOf(camera, shadow);
  const auto brightness = [](const render::RgbImage& img, int x, int y) {
    return img.at(x, y)[0] + img.at(x, y)[1] + img.at(x, y)[2];
  };
  INFO("shadow at pixel (" << u << ", " << v << ")");
  CHECK(brightness(a.colour, u, v) < 0.75 * brightness(b.colour, u, v));
  // far from the crate and its shadow, the ground looks the same either way
  const auto [u2, v2] = pixelOf(camera, shadow + Eigen::Vector3d(2.5, 0.0, 0.0));
  CHECK(std::abs(brightness(a.colour, u2, v2) - brightness(b.colour, u2, v2)) <= 6);
}

TEST_CASE("a render refuses prop poses of the wrong count, and props that cannot be drawn", "[render]") {
  const robot::Model model = robot::toyArmModel();
  render::Renderer renderer(model, {crate()});
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, Eigen::Vector3d(0, 0, 0));
  render::Frame f;
  const render::Camera camera = render::Camera::create(render::CameraDef{});
  CHECK_THROWS_WITH(renderer.render(X_WL, camera, {}, f), "prop poses: expected 1, got 0");
  CHECK_THROWS_WITH(renderer.render(X_WL, {kCrateX_WB, kCrateX_WB}, camera, {}, f), "prop poses: expected 1, got 2");
  world::BodyDef flat = crate();
  flat.name = "flat";
  flat.geometry.box_size.z() = 0.0;
  CHECK_THROWS_WITH(render::Renderer(model, {flat}), Contains("prop flat: expected a positive"));
  world::BodyDef odd = crate();
  odd.rgba.x() = 2.0;
  CHECK_THROWS_WITH(render::Renderer(model, {odd}), Contains("prop crate: expected rgba"));
}

TEST_CASE("a snapshot of the playground scene shows its bodies in their colours where they are", "[render]") {
  scenes::SceneDef scene = scenes::loadSceneFile(ROBOSANDBOX_SOURCE_DIR "/scenes/examples/playground.yaml");
  const robot::Model model = scenes::loadSceneRobot(scene.robot);
  scenes::checkSceneAgainstModel(scene, model);
  scene.cases.resize(1);  // "still": the bodies fall and settle beside the arm
  tools_test::TempDir dir;
  scenes::SnapshotFn writer = drawing::makeSnapshotWriter(scene, model, dir.path());
  REQUIRE(writer);
  std::string last_png;
  std::vector<robot::Pose> last_X_WL, last_X_WB;
  scenes::RunControl control;
  control.snapshot = [&](const scenes::CaseDef& c, long step, const std::vector<robot::Pose>& X_WL,
                         const std::vector<robot::Pose>& X_WB) {
    writer(c, step, X_WL, X_WB);
    last_png = dir.path() + "/" + c.name + "_" + std::to_string(step) + "_" + scene.cameras[0].name + ".png";
    last_X_WL = X_WL;
    last_X_WB = X_WB;
  };
  scenes::PoseLog log;
  scenes::runScene(scene, model, log, control);
  REQUIRE(!last_png.empty());
  const image::DecodedPng png = image::decodePng(tools_test::readFile(last_png));

  // which body each pixel shows, from the same camera and poses
  const render::Camera camera = render::Camera::create(scene.cameras[0]);
  REQUIRE((png.width == camera.width() && png.height == camera.height()));
  render::RenderOptions options;
  options.ground_height = scene.world.ground.height;
  render::Renderer labeller(model, scene.bodies, options);
  render::Frame f;
  labeller.render(last_X_WL, last_X_WB, camera, {false, false, true}, f);

  int coloured = 0;
  for (size_t i = 0; i < scene.bodies.size(); ++i) {
    const Eigen::Vector3d rgb = scene.bodies[i].rgba.head<3>();
    if (rgb.maxCoeff() - rgb.minCoeff() < 0.3) continue;  // greys look like the ground
    const auto [u, v] = pixelOf(camera, last_X_WB[i].p);
    if (u < 0 || v < 0 || u >= png.width || v >= png.height) continue;
    if (f.labels.at(u, v) != render::propLabel(static_cast<int>(model.links().size()), static_cast<int>(i)))
      continue;  // hidden behind something else
    // shading scales the colour; its hue, the channels relative to the brightest, stays
    const Eigen::Vector3d seen(png.at(u, v, 0), png.at(u, v, 1), png.at(u, v, 2));
    INFO(scene.bodies[i].name << " at pixel (" << u << ", " << v << "): " << seen.transpose());
    CHECK((seen / seen.maxCoeff() - rgb / rgb.maxCoeff()).cwiseAbs().maxCoeff() < 0.2);
    ++coloured;
  }
  CHECK(coloured >= 3);
}
