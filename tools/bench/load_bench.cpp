// Loading a robot with 50 mesh files as check and render do (the URDF loader, then every mesh read once) against
// the floor of the same work: urdfdom parsing the URDF and assimp reading each mesh file. And loading chains of
// 1000 and 10000 revolute links (the cost per link should not grow with the chain) against urdfdom alone.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench_common.h"
#include "robot/urdf/urdf_loader.h"
#include "mesh/mesh_file.h"

namespace {

namespace fs = std::filesystem;
constexpr int kMeshes = 50;

// A UV sphere of 24 x 12 segments (528 triangles) as a Wavefront OBJ, its centre shifted by `k` cm so that the
// files differ.
std::string sphereObj(int k) {
  std::ostringstream s;
  const int nu = 24, nv = 12;
  for (int v = 0; v <= nv; ++v)
    for (int u = 0; u < nu; ++u) {
      const double th = M_PI * v / nv, ph = 2 * M_PI * u / nu;
      s << "v " << 0.05 * std::sin(th) * std::cos(ph) + 0.01 * k << " " << 0.05 * std::sin(th) * std::sin(ph) << " "
        << 0.05 * std::cos(th) << "\n";
    }
  const auto at = [&](int v, int u) { return v * nu + (u % nu) + 1; };
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      if (v > 0) s << "f " << at(v, u) << " " << at(v + 1, u) << " " << at(v, u + 1) << "\n";
      if (v + 1 < nv) s << "f " << at(v, u + 1) << " " << at(v + 1, u) << " " << at(v + 1, u + 1) << "\n";
    }
  return s.str();
}

// The package: PKG/package.xml, PKG/meshes/part_K.obj and PKG/urdf/robot.urdf, a chain of 50 links with one
// package:// mesh each; made once per process.
struct Fixture {
  fs::path root, urdf;
  std::vector<std::string> meshes;
  Fixture() {
    root = fs::temp_directory_path() / ("robosandbox_load_bench_" + std::to_string(::getpid()));
    const fs::path pkg = root / "bench_robot";
    fs::create_directories(pkg / "meshes");
    fs::create_directories(pkg / "urdf");
    std::ofstream(pkg / "package.xml") << "<package format=\"2\"><name>bench_robot</name></package>\n";
    std::ostringstream u;
    u << "<robot name=\"bench_robot\">\n";
    for (int k = 0; k < kMeshes; ++k) {
      const std::string name = "part_" + std::to_string(k) + ".obj";
      std::ofstream(pkg / "meshes" / name) << sphereObj(k);
      meshes.push_back((pkg / "meshes" / name).string());
      u << "  <link name=\"l" << k << "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" iyy=\"1e-4\" "
        << "izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><visual><geometry><mesh filename=\"package://"
        << "bench_robot/meshes/" << name << "\"/></geometry></visual></link>\n";
      if (k > 0)
        u << "  <joint name=\"j" << k << "\" type=\"revolute\"><parent link=\"l" << k - 1 << "\"/><child link=\"l" << k
          << "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
          << "velocity=\"1\"/></joint>\n";
    }
    u << "</robot>\n";
    urdf = pkg / "urdf" / "robot.urdf";
    std::ofstream(urdf) << u.str();
  }
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_LoadRobot50Meshes(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    const robot::Model m = robot::loadUrdfFile(f.urdf.string());
    std::size_t triangles = 0;
    for (const robot::Link& l : m.links())
      for (const robot::Shape& s : l.visuals)
        triangles += mesh::loadMeshFile(s.geometry.mesh_path, s.geometry.mesh_scale).triangleCount();
    benchmark::DoNotOptimize(triangles);
  }
}
BENCHMARK(BM_LoadRobot50Meshes)->Unit(benchmark::kMillisecond);

void BM_Urdfdom50MeshesAssimp(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    std::ifstream in(f.urdf, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
    benchmark::DoNotOptimize(model.get());
    std::size_t triangles = 0;
    for (const std::string& mesh : f.meshes) {
      Assimp::Importer importer;
      const aiScene* scene = importer.ReadFile(mesh, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
      for (unsigned i = 0; scene && i < scene->mNumMeshes; ++i) triangles += scene->mMeshes[i]->mNumFaces;
    }
    benchmark::DoNotOptimize(triangles);
  }
}
BENCHMARK(BM_Urdfdom50MeshesAssimp)->Unit(benchmark::kMillisecond);

// A chain of n boxes joined by revolute joints about y, each link with its inertia, as URDF text.
std::string chainUrdf(int n) {
  std::ostringstream u;
  u << "<robot name=\"chain\">\n";
  for (int k = 0; k <= n; ++k)
    u << "<link name=\"l" << k << "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" "
      << "iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial><visual><geometry><box size=\"0.01 0.01 0.01\"/>"
      << "</geometry></visual></link>\n";
  for (int k = 0; k < n; ++k)
    u << "<joint name=\"j" << k << "\" type=\"revolute\"><parent link=\"l" << k << "\"/><child link=\"l" << k + 1
      << "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" "
      << "velocity=\"1\"/></joint>\n";
  u << "</robot>\n";
  return u.str();
}

// the loader as check uses it (urdfdom and the project's scan, checks and model), on a chain of range(0) links
void BM_LoadChain(benchmark::State& state) {
  const std::string text = chainUrdf(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const robot::Model m = robot::loadUrdfString(text, "chain.urdf");
    benchmark::DoNotOptimize(m.dof());
  }
}
BENCHMARK(BM_LoadChain)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_UrdfdomChain(benchmark::State& state) {
  const std::string text = chainUrdf(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
    benchmark::DoNotOptimize(model.get());
  }
}
BENCHMARK(BM_UrdfdomChain)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
