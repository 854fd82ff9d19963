// Segmentation against an analytic ray caster: points inside every link, projected with the camera JSON.
#include <catch2/catch.hpp>
#include <random>

#include "ray_cast.h"
#include "robot/kinematics/kinematics.h"
#include "robot/builtin/toy_arm.h"
#include "render/camera_json.h"
#include "render/framing.h"
#include "render/renderer.h"


namespace {

// Points inside a visual, in the world: its centre and, for capsules, the centres of the two caps' halves.
std::vector<Eigen::Vector3d> pointsInside(const robot::Shape& s, const robot::Pose& X_WL) {
  const robot::Pose X_WG = X_WL * s.X_LG;
  std::vector<Eigen::Vector3d> pts = {X_WG.p};
  if (s.geometry.type == robot::GeometryType::Capsule) {
    const double reach = s.geometry.length / 2 + s.geometry.radius / 2;
    pts.push_back(X_WG * Eigen::Vector3d(0, 0, reach));
    pts.push_back(X_WG * Eigen::Vector3d(0, 0, -reach));
  }
  return pts;
}

}  // namespace

TEST_CASE("segmentation labels the pixel under every visible point inside each link with that link, over random "
          "configurations",
          "[render]") {
  const robot::Model model = robot::toyArmModel();
  render::Renderer renderer(model);
  const render::Camera camera = render::Camera::create(render::frameBox(render::workspaceBounds(model, renderer)));
  const render_test::JsonCamera cam = render_test::JsonCamera::parse(render::cameraJson(camera, model));
  const Eigen::Vector3d eye = cam.eye();

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> q1(0, 2 * M_PI), q2(-M_PI / 2, M_PI / 2), q3(-1, 1);
  int checked = 0, own = 0, points = 0;
  render::Frame frame;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector3d q(q1(rng), q2(rng), q3(rng));
    const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, q);
    renderer.render(X_WL, camera, {false, false, true}, frame);
    for (size_t l = 0; l < model.links().size(); ++l)
      for (const robot::Shape& s : model.links()[l].visuals)
        for (const Eigen::Vector3d& p : pointsInside(s, X_WL[l])) {
          ++points;
          const Eigen::Vector3d uvz = cam.project(p);
          const int u = static_cast<int>(std::lround(uvz.x())), v = static_cast<int>(std::lround(uvz.y()));
          if (uvz.z() <= 0 || u < 2 || v < 2 || u >= cam.width - 2 || v >= cam.height - 2) continue;
          // what the pixel centre's ray meets first; skipped near silhouettes, where the neighbours disagree
          const render_test::Hit hit = render_test::castRay(model, X_WL, eye, cam.ray(u, v), true);
          bool clear = true;
          for (auto [du, dv] : {std::pair{-2, 0}, std::pair{2, 0}, std::pair{0, -2}, std::pair{0, 2}})
            clear &= render_test::castRay(model, X_WL, eye, cam.ray(u + du, v + dv), true).link == hit.link;
          if (!clear) continue;
          const int expected = hit.link >= 0 ? hit.link + 1 : 0;
          INFO("q = " << q.transpose() << ", link " << model.links()[l].name << ", pixel (" << u << ", " << v << ")");
          CHECK(frame.labels.at(u, v) == expected);
          ++checked;
          own += hit.link == static_cast<int>(l);
        }
  }
  // most points are seen, and most of those show their own link: the check is not vacuous
  INFO(checked << " of " << points << " points checked, " << own << " on their own link");
  CHECK(checked > points / 2);
  CHECK(own > checked / 2);
}

TEST_CASE("segmentation gives the ground and the sky label 0 and no pixel a label beyond the links", "[render]") {
  const robot::Model model = robot::toyArmModel();
  render::Renderer renderer(model);
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, Eigen::Vector3d(0.3, 0.4, 0.1));
  render::CameraDef def;
  def.position = {6, -6, 3};
  def.look_at = {0, 0, 4};  // the upper half of the image is sky
  const render::Camera camera = render::Camera::create(def);
  const render::Frame f = renderer.render(X_WL, camera, {false, true, true});
  CHECK(f.labels.at(0, 0) == 0);    // sky
  CHECK(f.depth.at(0, 0) == 0);     // sky has no depth
  CHECK(f.labels.at(0, 479) == 0);  // ground
  CHECK(f.depth.at(0, 479) > 0);    // ground has depth
  std::vector<int> count(model.links().size() + 1, 0);
  for (std::uint16_t v : f.labels.pixels) {
    REQUIRE(v <= model.links().size());
    ++count[v];
  }
  CHECK(count[static_cast<size_t>(model.findLink("base") + 1)] > 100);
  CHECK(count[static_cast<size_t>(model.findLink("link2") + 1)] > 100);
  CHECK(count[static_cast<size_t>(model.findLink("joint1_frame") + 1)] == 0);  // a frame without visuals
}
