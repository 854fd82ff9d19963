// Resource names resolved as ROS resolves them: package folders through the search path, the environment and the
// URDF's ancestors; relative, absolute and file:// names; and a missing file naming every place looked in.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "robot/urdf/resource_path.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// A workspace: ws/src/checkout (package.xml naming my_robot, the folder named otherwise) with meshes/part.stl,
// and a URDF far from it in elsewhere/urdf.
struct Workspace {
  fs::path root, src, pkg, urdf_dir;
  Workspace() {
    std::string tmpl = (fs::temp_directory_path() / "resource_path_test.XXXXXX").string();
    REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
    root = fs::canonical(tmpl);
    src = root / "ws" / "src";
    pkg = src / "checkout";
    urdf_dir = root / "elsewhere" / "urdf";
    fs::create_directories(pkg / "meshes");
    fs::create_directories(urdf_dir);
    std::ofstream(pkg / "package.xml") << "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name> my_robot </name>\n"
                                          "  <version>1.0.0</version>\n</package>\n";
    std::ofstream(pkg / "meshes" / "part.stl") << "solid x\nendsolid x\n";
    std::ofstream(root / "elsewhere" / "beside.stl") << "solid x\nendsolid x\n";
  }
  ~Workspace() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  std::string part() const { return (pkg / "meshes" / "part.stl").string(); }
};

// Sets an environment variable for one scope, restoring its earlier value.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(const char* n, const std::string& value) : name(n) {
    if (const char* v = std::getenv(n)) old = v;
    ::setenv(n, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old)
      ::setenv(name.c_str(), old->c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

robot::PackageSearch noEnvironment(std::vector<std::string> paths = {}) {
  robot::PackageSearch s;
  s.package_paths = std::move(paths);
  s.use_environment = false;
  return s;
}

}  // namespace

TEST_CASE("resource names find a package through a package path by the name its package.xml gives",
          "[robot][resources]") {
  Workspace w;
  const auto r = robot::resolveResource("package://my_robot/meshes/part.stl", w.urdf_dir.string(),
                                        noEnvironment({(w.root / "ws").string()}));
  CHECK(r.path == w.part());
  // the package folder itself as the path, and a folder named like the package
  CHECK(robot::resolveResource("package://my_robot/meshes/part.stl", "", noEnvironment({w.pkg.string()})).path ==
        w.part());
  CHECK(robot::resolveResource("package://checkout/meshes/part.stl", "", noEnvironment({w.src.string()})).path ==
        w.part());
}

TEST_CASE("resource names find a package through ROS_PACKAGE_PATH and AMENT_PREFIX_PATH", "[robot][resources]") {
  Workspace w;
  {
    const ScopedEnv ros("ROS_PACKAGE_PATH", "/nonexistent:" + w.src.string());
    CHECK(robot::resolveResource("package://my_robot/meshes/part.stl", w.urdf_dir.string()).path == w.part());
    robot::PackageSearch off;
    off.use_environment = false;
    CHECK(robot::resolveResource("package://my_robot/meshes/part.stl", w.urdf_dir.string(), off).path.empty());
  }
  fs::create_directories(w.root / "install" / "share");
  fs::create_directory_symlink(w.pkg, w.root / "install" / "share" / "my_robot");
  const ScopedEnv ament("AMENT_PREFIX_PATH", (w.root / "install").string());
  const auto r = robot::resolveResource("package://my_robot/meshes/part.stl", w.urdf_dir.string());
  CHECK(r.path == w.part());
}

TEST_CASE("resource names find a package among the URDF's ancestors and the folders below them",
          "[robot][resources]") {
  Workspace w;
  // the URDF inside the package, whose folder is not named like it: its package.xml says so
  fs::create_directories(w.pkg / "urdf");
  CHECK(robot::resolveResource("package://my_robot/meshes/part.stl", (w.pkg / "urdf").string(), noEnvironment())
            .path == w.part());
  // a sibling package two levels below an ancestor
  fs::create_directories(w.src / "robot_description" / "urdf");
  CHECK(robot::resolveResource("package://my_robot/meshes/part.stl", (w.src / "robot_description" / "urdf").string(),
                               noEnvironment())
            .path == w.part());
}

TEST_CASE("resource names read package:///, relative names with .., absolute names and file://",
          "[robot][resources]") {
  Workspace w;
  const std::string beside = (w.root / "elsewhere" / "beside.stl").string();
  CHECK(robot::resolveResource("package:///beside.stl", w.urdf_dir.string(), noEnvironment()).path == beside);
  CHECK(robot::resolveResource("../beside.stl", w.urdf_dir.string(), noEnvironment()).path == beside);
  CHECK(robot::resolveResource(beside, "", noEnvironment()).path == beside);
  CHECK(robot::resolveResource("file://" + beside, w.urdf_dir.string(), noEnvironment()).path == beside);
  // a package found nowhere: its path beside the URDF, as PyBullet reads it
  CHECK(robot::resolveResource("package://unknown_pkg/beside.stl", w.urdf_dir.string(), noEnvironment()).path ==
        beside);
}

TEST_CASE("a resource found nowhere names every place looked in", "[robot][resources]") {
  Workspace w;
  const robot::ResolvedResource r = robot::resolveResource(
      "package://nothing_here/meshes/x.stl", w.urdf_dir.string(), noEnvironment({(w.root / "ws").string()}));
  CHECK(r.path.empty());
  const std::string why = robot::describeMissing(r);
  CHECK_THAT(why, Contains("package 'nothing_here' found nowhere, nor the file beside the URDF (looked in "));
  CHECK_THAT(why, Contains("package path " + (w.root / "ws").string()));
  CHECK_THAT(why, Contains(w.urdf_dir.string() + " and its ancestors"));
  CHECK_THAT(why, Contains((w.urdf_dir / "meshes" / "x.stl").string()));
  const auto in_pkg =
      robot::resolveResource("package://my_robot/meshes/missing.stl", "", noEnvironment({w.pkg.string()}));
  CHECK_THAT(robot::describeMissing(in_pkg), Contains("no such file in package 'my_robot' at " + w.pkg.string()));
  CHECK(robot::describeMissing(robot::resolveResource("package://", "", noEnvironment())) ==
        "expected package://PACKAGE/PATH");
  CHECK(robot::describeMissing(robot::resolveResource("meshes/x.stl", "", noEnvironment())) ==
        "a relative file name, and no folder to resolve it against");
}

TEST_CASE("a mesh name that finds a folder or a FIFO says so instead of no such file", "[robot][resource]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("robosandbox_resource_odd_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "mesh.stl");
  REQUIRE(::mkfifo((dir / "pipe.stl").c_str(), 0600) == 0);
  const robot::ResolvedResource folder = robot::resolveResource("mesh.stl", dir.string());
  CHECK(folder.path.empty());
  CHECK(folder.problem == (dir / "mesh.stl").string() + " is a folder, not a file");
  const robot::ResolvedResource fifo = robot::resolveResource("pipe.stl", dir.string());
  CHECK(fifo.problem == (dir / "pipe.stl").string() + " is not a regular file (a FIFO, socket or device)");
  CHECK(robot::resolveResource("none.stl", dir.string()).problem == "no such file");
  std::filesystem::remove_all(dir);
}
