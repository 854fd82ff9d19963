// Collision meshes simulated as convex hulls: a robot whose only collision shape is a mesh stands on the ground,
// each file's hull is built once, and a mesh that cannot be read is left out with a warning, never silently.
#include <catch2/catch.hpp>
#include <atomic>
#include <stdexcept>

#include "robot/urdf/urdf_loader.h"
#include "sim/convex_hull.h"
#include "sim/world.h"

using Catch::Matchers::Contains;

namespace {

// a 0.4 m cube whose collision is the mesh `path` (the reader below gives its vertices), with an interior point
robot::Model crate(const std::string& path) {
  robot::ModelDef def;
  def.name = "crate";
  robot::LinkDef l;
  l.name = "crate";
  robot::Inertial in;
  in.mass = 2.0;
  in.I_I = Eigen::Matrix3d::Identity() * 0.05;
  l.inertial = in;
  robot::Shape s;
  s.geometry.type = robot::GeometryType::Mesh;
  s.geometry.mesh_filename = path;
  s.geometry.mesh_path = path;
  s.geometry.mesh_scale = Eigen::Vector3d::Constant(0.4);
  l.collisions.push_back(s);
  def.links.push_back(l);
  return robot::Model::create(def);
}

std::atomic<int> reads{0};

// the unit cube's corners and its centre, scaled, for any file name but "broken"
std::vector<Eigen::Vector3d> cubeVertices(const std::string& path, const Eigen::Vector3d& scale) {
  ++reads;
  if (path.find("broken") != std::string::npos) throw std::runtime_error("mesh " + path + ": not a readable mesh");
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(Eigen::Vector3d((i & 1) - 0.5, ((i >> 1) & 1) - 0.5, ((i >> 2) & 1) - 0.5).cwiseProduct(scale));
  v.push_back(Eigen::Vector3d::Zero());
  return v;
}

sim::WorldConfig onGround() {
  sim::WorldConfig c;
  c.fixed_base = false;
  c.ground.enabled = true;
  c.X_WR.p = Eigen::Vector3d(0, 0, 0.5);
  c.mesh_vertices = cubeVertices;
  return c;
}

}  // namespace

TEST_CASE("a robot whose collision is a mesh falls onto the ground and rests on its convex hull", "[sim][mesh]") {
  const robot::Model m = crate("/virtual/cube_a.stl");
  sim::World w(m, onGround());
  CHECK(w.warnings().empty());
  CHECK(w.collisionShapes().mesh_hulls == 1);
  CHECK(w.collisionShapes().hull_points == 8);  // the interior point is not a hull vertex
  CHECK(w.collisionShapes().left_out == 0);
  for (int i = 0; i < 480; ++i) REQUIRE(w.step() == sim::StepStatus::Ok);
  const double z = w.basePose().p.z();
  CHECK(z > 0.2 - 0.01);
  CHECK(z < 0.2 + 0.01);
}

TEST_CASE("a collision mesh's hull is read once per file and scale in a process", "[sim][mesh]") {
  const robot::Model m = crate("/virtual/cube_b.stl");
  const int before = reads.load();
  sim::World first(m, onGround());
  sim::World second(m, onGround());
  CHECK(reads.load() - before == 1);
  const auto a = sim::convexHullPoints("/virtual/cube_b.stl", Eigen::Vector3d::Constant(0.4), cubeVertices);
  const auto b = sim::convexHullPoints("/virtual/cube_b.stl", Eigen::Vector3d::Constant(0.8), cubeVertices);
  CHECK(a->size() == 8);
  CHECK(b->size() == 8);
  CHECK(reads.load() - before == 2);
}

TEST_CASE("a collision mesh that cannot be simulated is left out with a warning naming it", "[sim][mesh]") {
  const robot::Model broken = crate("/virtual/broken.stl");
  sim::World w(broken, onGround());
  REQUIRE(w.warnings().size() == 1);
  CHECK_THAT(w.warnings()[0], Contains("link 'crate' collision 0: mesh '/virtual/broken.stl' cannot be read"));
  CHECK(w.collisionShapes().left_out == 1);
  sim::WorldConfig no_reader = onGround();
  no_reader.mesh_vertices = nullptr;
  sim::World unread(crate("/virtual/cube_c.stl"), no_reader);
  REQUIRE(unread.warnings().size() == 1);
  CHECK_THAT(unread.warnings()[0], Contains("no mesh reader was given; left out of the simulation"));
}
