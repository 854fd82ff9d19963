// Mesh visuals: file names resolved against the robot's folder as ROS resolves them, and real mesh files only.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "../tools/cli_runner.h"
#include "sim/render/mesh_file.h"
#include "sim/render/render_error.h"
#include "sim/render/renderer.h"

namespace fs = std::filesystem;
namespace render = sim::render;
using Catch::Matchers::Contains;

namespace {

// An ASCII STL of the unit cube [-0.5, 0.5]^3 (12 facets).
std::string cubeStl() {
  const float c[8][3] = {{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {-.5f, .5f, -.5f},
                         {-.5f, -.5f, .5f},  {.5f, -.5f, .5f},  {.5f, .5f, .5f},  {-.5f, .5f, .5f}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  std::string s = "solid cube\n";
  for (const auto& t : f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k)
      s += "   vertex " + std::to_string(c[t[k]][0]) + " " + std::to_string(c[t[k]][1]) + " " +
           std::to_string(c[t[k]][2]) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

// A Wavefront OBJ of a tetrahedron with a mtllib line that must not be followed.
std::string tetraObj() {
  return "mtllib ../../../etc/nothing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
         "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
}

robot::Model meshModel(const std::string& filename, const Eigen::Vector3d& scale) {
  robot::ModelDef def;
  def.name = "meshy";
  robot::LinkDef link;
  link.name = "body";
  robot::Shape s;
  s.geometry.type = robot::GeometryType::Mesh;
  s.geometry.mesh_filename = filename;
  s.geometry.mesh_scale = scale;
  s.X_LG = robot::Pose::translation({0, 0, 0.5});
  link.visuals.push_back(s);
  def.links.push_back(link);
  return robot::Model::create(def);
}

// A robot folder laid out as a ROS package: PKG/urdf (the URDF's folder) and PKG/meshes.
struct RobotFolder {
  tools_test::TempDir tmp;
  std::string pkg, urdf_dir;
  RobotFolder() {
    pkg = tmp.path() + "/my_robot";
    urdf_dir = pkg + "/urdf";
    fs::create_directories(urdf_dir + "/meshes");
    fs::create_directories(pkg + "/meshes");
    std::ofstream(pkg + "/meshes/cube.stl") << cubeStl();
    std::ofstream(urdf_dir + "/meshes/tetra.obj") << tetraObj();
    std::ofstream(urdf_dir + "/meshes/garbage.stl") << "this is not a mesh at all\n";
    std::ofstream(urdf_dir + "/meshes/notes.txt") << "v 0 0 0\n";
    std::ofstream(tmp.path() + "/outside.stl") << cubeStl();
  }
};

}  // namespace

TEST_CASE("mesh file names resolve against the robot's folder: package://, relative, file:// and absolute",
          "[render]") {
  RobotFolder r;
  const std::string cube = fs::canonical(r.pkg + "/meshes/cube.stl").string();
  const std::string tetra = fs::canonical(r.urdf_dir + "/meshes/tetra.obj").string();
  CHECK(render::resolveMeshPath("package://my_robot/meshes/cube.stl", r.urdf_dir) == cube);
  CHECK(render::resolveMeshPath("meshes/tetra.obj", r.urdf_dir) == tetra);
  CHECK(render::resolveMeshPath("./meshes/../meshes/tetra.obj", r.urdf_dir) == tetra);
  CHECK(render::resolveMeshPath("file://" + tetra, r.urdf_dir) == tetra);
  CHECK(render::resolveMeshPath(tetra, r.urdf_dir) == tetra);
  // a package the folder is not part of: looked for inside the URDF's folder
  CHECK(render::resolveMeshPath("package://other/meshes/tetra.obj", r.urdf_dir) == tetra);
}

TEST_CASE("mesh paths outside the robot's folder are read as ROS reads them, and a missing one names where it was "
          "looked for", "[render]") {
  RobotFolder r;
  const std::string outside = fs::canonical(r.tmp.path() + "/outside.stl").string();
  CHECK(render::resolveMeshPath("../../outside.stl", r.urdf_dir) == outside);
  CHECK(render::resolveMeshPath(r.tmp.path() + "/outside.stl", r.urdf_dir) == outside);
  CHECK(render::resolveMeshPath("package://my_robot/../outside.stl", r.urdf_dir) == outside);
  fs::create_symlink(r.tmp.path() + "/outside.stl", r.urdf_dir + "/meshes/link.stl");
  CHECK(render::resolveMeshPath("meshes/link.stl", r.urdf_dir) == outside);
  const std::string missing = fs::weakly_canonical(r.urdf_dir + "/meshes/missing.stl").string();
  CHECK_THROWS_WITH(render::resolveMeshPath("meshes/missing.stl", r.urdf_dir),
                    "mesh \"meshes/missing.stl\": no such file (looked in " + missing + ")");
  CHECK_THROWS_WITH(render::resolveMeshPath("meshes/tetra.obj", ""), Contains("no folder to resolve it against"));
}

TEST_CASE("a file that is not a mesh is an error naming it, not a silent empty shape", "[render]") {
  RobotFolder r;
  CHECK_THROWS_WITH(render::loadMeshFile(r.urdf_dir + "/meshes/garbage.stl"), Contains("garbage.stl"));
  CHECK_THROWS_WITH(render::loadMeshFile(r.urdf_dir + "/meshes/notes.txt"), Contains("expected an .stl, .obj"));
  render::RenderOptions options;
  options.robot_folder = r.urdf_dir;
  CHECK_THROWS_WITH(render::Renderer(meshModel("meshes/garbage.stl", Eigen::Vector3d::Ones()), options),
                    Contains("garbage.stl"));
}

TEST_CASE("STL and OBJ meshes load scaled per axis and are drawn with their link's label", "[render]") {
  RobotFolder r;
  const render::TriangleMesh cube =
      render::loadMeshFile(render::resolveMeshPath("package://my_robot/meshes/cube.stl", r.urdf_dir), {2, 1, 0.5});
  CHECK(cube.triangleCount() == 12);
  for (const Eigen::Vector3f& p : cube.positions) CHECK(p.cwiseAbs().isApprox(Eigen::Vector3f(1.0f, 0.5f, 0.25f)));
  const render::TriangleMesh tetra = render::loadMeshFile(r.urdf_dir + "/meshes/tetra.obj");
  CHECK(tetra.triangleCount() == 4);

  render::RenderOptions options;
  options.robot_folder = r.urdf_dir;
  for (const char* name : {"package://my_robot/meshes/cube.stl", "meshes/tetra.obj"}) {
    const robot::Model model = meshModel(name, {0.8, 0.8, 0.8});
    render::Renderer renderer(model, options);
    render::CameraDef def;
    def.position = {3, 0.3, 0.7};  // the tetrahedron's corner at the origin, the cube's centre at z = 0.5
    def.look_at = {0.1, 0.1, 0.55};
    const render::Frame f = renderer.render({robot::Pose::identity()}, render::Camera::create(def), {true, false, true});
    INFO(name);
    CHECK(f.labels.at(320, 240) == 1);
    CHECK(f.labels.at(5, 5) == 0);
    const std::uint8_t* c = f.colour.at(320, 240);
    CHECK(c[0] + c[1] + c[2] > 60);  // lit, not black
  }
}
