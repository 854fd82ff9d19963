// The camera: validation of its definition, OpenCV intrinsics and extrinsics, and the JSON written beside images.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ray_cast.h"
#include "robot/builtin/toy_arm.h"
#include "render/camera_json.h"
#include "render/framing.h"
#include "render/render_error.h"
#include "render/renderer.h"

using Catch::Matchers::Contains;

TEST_CASE("a camera definition with a bad size, field of view, look-at, up or clipping is refused naming the field",
          "[render]") {
  auto refused = [](render::CameraDef def, const char* what) {
    INFO(what);
    CHECK_THROWS_WITH(render::Camera::create(def), Contains(what));
  };
  render::CameraDef d;
  d.width = 0;
  refused(d, "camera width: expected 1 to 8192 pixels, got 0");
  d = {};
  d.height = 100000;
  refused(d, "camera height: expected 1 to 8192 pixels, got 100000");
  d = {};
  d.fov_y_deg = 180;
  refused(d, "camera fov");
  d = {};
  d.look_at = d.position;
  refused(d, "camera look_at");
  d = {};
  d.up = d.look_at - d.position;
  refused(d, "camera up");
  d = {};
  d.near_m = 0;
  refused(d, "camera clipping");
  d = {};
  d.position.x() = NAN;
  refused(d, "camera position");
}

TEST_CASE("camera intrinsics follow OpenCV: square pixels from the vertical field of view, centre at (W-1)/2",
          "[render]") {
  render::CameraDef d;
  d.width = 800;
  d.height = 600;
  d.fov_y_deg = 60;
  d.position = {1, 2, 3};
  d.look_at = {1, 7, 3};  // looking along +y, z up
  const render::Camera c = render::Camera::create(d);
  CHECK(c.fy() == Approx(300.0 / std::tan(M_PI / 6)));
  CHECK(c.fx() == c.fy());
  CHECK(c.cx() == 399.5);
  CHECK(c.cy() == 299.5);
  // looking along +y with z up: image right is world +x, image down is world -z
  const Eigen::Matrix3d R = c.X_CW().R;
  CHECK(R.row(0).transpose().isApprox(Eigen::Vector3d(1, 0, 0)));
  CHECK(R.row(1).transpose().isApprox(Eigen::Vector3d(0, 0, -1)));
  CHECK(R.row(2).transpose().isApprox(Eigen::Vector3d(0, 1, 0)));
  const Eigen::Vector3d uvz = c.project({1, 7, 3});
  CHECK(uvz.x() == Approx(399.5));
  CHECK(uvz.y() == Approx(299.5));
  CHECK(uvz.z() == Approx(5.0));
}

TEST_CASE("camera JSON carries the documented keys, a rigid world_to_camera and every link's label", "[render]") {
  const robot::Model model = robot::toyArmModel();
  render::CameraDef d;
  const render::Camera c = render::Camera::create(d);
  const nlohmann::json j = nlohmann::json::parse(render::cameraJson(c, model));
  for (const char* key : {"width", "height", "fx", "fy", "cx", "cy", "world_to_camera", "depth_unit_m", "labels"})
    CHECK(j.contains(key));
  CHECK(j.size() == 9);
  CHECK(j["width"] == 640);
  CHECK(j["height"] == 480);
  CHECK(j["depth_unit_m"] == 0.001);
  CHECK(j["labels"].size() == model.links().size());
  for (size_t i = 0; i < model.links().size(); ++i) CHECK(j["labels"][std::to_string(i + 1)] == model.links()[i].name);
  const render_test::JsonCamera cam = render_test::JsonCamera::parse(j.dump());
  const Eigen::Matrix3d R = cam.world_to_camera.block<3, 3>(0, 0);
  CHECK((R * R.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  CHECK(cam.world_to_camera.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)));
  CHECK(cam.eye().isApprox(d.position, 1e-12));
}

TEST_CASE("the pixel a sphere's centre projects to with the camera JSON is covered by that sphere", "[render]") {
  robot::ModelDef def;
  def.name = "ball";
  robot::LinkDef link;
  link.name = "ball";
  robot::Shape s;
  s.geometry = robot::Geometry::sphere(0.05);
  link.visuals.push_back(s);
  def.links.push_back(link);
  const robot::Model model = robot::Model::create(def);
  render::Renderer renderer(model);
  render::CameraDef d;
  d.position = {2.5, -1.5, 1.5};
  d.look_at = {0, 0, 0.8};
  const render::Camera camera = render::Camera::create(d);
  const render_test::JsonCamera cam = render_test::JsonCamera::parse(render::cameraJson(camera, model));
  // off-centre positions, so that a flipped or shifted axis shows
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.4, 0.5, 1.3), Eigen::Vector3d(-0.6, -0.2, 0.5),
                                   Eigen::Vector3d(0.3, -0.7, 0.9)}) {
    const render::Frame f = renderer.render({robot::Pose::translation(p)}, camera, {false, false, true});
    const Eigen::Vector3d uvz = cam.project(p);
    INFO("sphere at " << p.transpose() << " projects to " << uvz.head<2>().transpose());
    CHECK(f.labels.at(static_cast<int>(std::lround(uvz.x())), static_cast<int>(std::lround(uvz.y()))) == 1);
    // and nowhere far from it
    int far = 0;
    for (int v = 0; v < f.labels.height; ++v)
      for (int u = 0; u < f.labels.width; ++u)
        if (f.labels.at(u, v) == 1 && std::hypot(u - uvz.x(), v - uvz.y()) > 30) ++far;
    CHECK(far == 0);
  }
}

TEST_CASE("framing a box puts all its corners inside the image from the requested direction", "[render]") {
  render::Aabb box;
  box.extend(Eigen::Vector3d(-1, -2, 0));
  box.extend(Eigen::Vector3d(3, 1, 2.5));
  render::FramingDef f;
  const render::Camera c = render::Camera::create(render::frameBox(box, f));
  double max_u = 0, max_v = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(),
                            (k & 4) ? box.max.z() : box.min.z());
    const Eigen::Vector3d uvz = c.project(p);
    CHECK(uvz.z() > 0);
    max_u = std::max(max_u, std::abs(uvz.x() - c.cx()) / (c.width() / 2.0));
    max_v = std::max(max_v, std::abs(uvz.y() - c.cy()) / (c.height() / 2.0));
  }
  CHECK(std::max(max_u, max_v) <= f.fill + 1e-6);
  CHECK(std::max(max_u, max_v) >= f.fill - 1e-3);  // as close as it may be
  CHECK((c.def().position - box.centre()).normalized().isApprox(f.view_direction.normalized(), 1e-9));
  CHECK_THROWS_AS(render::frameBox(render::Aabb{}, f), render::RenderError);
}
