// robosandbox check on one file with warnings, --strict, --package-path, and on folders of URDFs with a summary.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

const char* kWarned =
    "<robot name=\"warned\">\n"
    "  <link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry><material name=\"nope\"/></visual></link>\n"
    "</robot>\n";
const char* kPlain = "<robot name=\"plain\"><link name=\"a\"/></robot>\n";
const char* kBroken =
    "<robot name=\"broken\"><link name=\"a\"/>\n"
    "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"z\"/></joint></robot>\n";

}  // namespace

TEST_CASE("check lists a file's warnings and exits 0, and --strict refuses the file at the warning's line",
          "[tools][check]") {
  TempDir dir;
  const std::string file = dir.write("w.urdf", kWarned);
  const auto r = runCli({"check", file});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains(file + ": valid with warnings\n"));
  CHECK_THAT(r.out, Contains("warnings: 1\n  " + file +
                             ":2: warning: link 'a' visual 0: material 'nope' is not defined; drawn in the default "
                             "colour\n"));
  const auto strict = runCli({"check", "--strict", file});
  CHECK(strict.exit_code == 2);
  CHECK(strict.out.empty());
  CHECK(strict.err == "robosandbox: error: " + file + ":2: link 'a' visual 0: material 'nope' is not defined\n");
}

TEST_CASE("commands other than check print each loader warning once on stderr and go on", "[tools][check]") {
  TempDir dir;
  const std::string file = dir.write("w.urdf", kWarned);
  const auto r = runCli({"fk", "--robot", file, "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err == file + ":2: warning: link 'a' visual 0: material 'nope' is not defined; drawn in the default colour\n");
  CHECK(nlohmann::json::parse(r.out).at("links").size() == 1);
  CHECK(runCli({"fk", "--robot", file, "--strict"}).exit_code == 2);
}

TEST_CASE("check walks folders for URDFs, prints one line per file and a summary, and exits 2 if any is invalid",
          "[tools][check]") {
  TempDir dir;
  std::filesystem::create_directories(dir.path() + "/robots/sub");
  dir.write("robots/a_plain.urdf", kPlain);
  dir.write("robots/sub/b_warned.urdf", kWarned);
  dir.write("robots/notes.txt", "not a robot");
  const auto good = runCli({"check", dir.path() + "/robots"});
  INFO(good.err);
  REQUIRE(good.exit_code == 0);
  CHECK_THAT(good.out, Contains("ok        " + dir.path() + "/robots/a_plain.urdf (plain, 1 links, 0 dof)\n"));
  CHECK_THAT(good.out, Contains("warnings  " + dir.path() + "/robots/sub/b_warned.urdf (warned, 1 links, 0 dof, 1 "
                                "warnings)\n"));
  CHECK_THAT(good.out, Contains("files  ok  warnings  errors\n    2   1         1       0\n"));

  dir.write("robots/c_broken.urdf", kBroken);
  const auto bad = runCli({"check", dir.path() + "/robots", "--json"});
  CHECK(bad.exit_code == 2);
  const nlohmann::json j = nlohmann::json::parse(bad.out);
  CHECK(j.at("ok") == 1);
  CHECK(j.at("warnings") == 1);
  CHECK(j.at("errors") == 1);
  REQUIRE(j.at("files").size() == 3);
  CHECK(j["files"][1]["status"] == "error");
  CHECK(j["files"][1]["error"] == dir.path() + "/robots/c_broken.urdf:2: joint 'j': child link 'z' does not exist");
  CHECK(j["files"][2]["warnings"][0]["line"] == 2);
  CHECK(j["files"][2]["robot"] == "warned");

  const auto empty = runCli({"check", dir.path() + "/robots/sub/../../"});
  CHECK(empty.exit_code == 2);
  std::filesystem::create_directories(dir.path() + "/nothing");
  const auto none = runCli({"check", dir.path() + "/nothing"});
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("no .urdf file in the folder " + dir.path() + "/nothing"));
}

TEST_CASE("check finds package:// meshes through --package-path, by the name the package.xml gives",
          "[tools][check]") {
  TempDir dir;
  std::filesystem::create_directories(dir.path() + "/ws/src/deep/checkout/meshes");
  std::filesystem::create_directories(dir.path() + "/elsewhere");
  dir.write("ws/src/deep/checkout/package.xml", "<package format=\"2\"><name>my_robot</name></package>\n");
  dir.write("ws/src/deep/checkout/meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string file =
      dir.write("elsewhere/r.urdf",
                "<robot name=\"r\"><link name=\"a\"><visual><geometry><mesh filename=\"package://my_robot/meshes/"
                "tri.obj\"/></geometry></visual></link></robot>\n");
  const auto missing = runCli({"check", file});
  CHECK(missing.exit_code == 0);  // a warning: the robot is drawn without the mesh
  CHECK_THAT(missing.out, Contains("package 'my_robot' found nowhere"));
  CHECK_THAT(missing.out, Contains("mesh files: 1, 0 found and readable, 1 found nowhere"));
  const auto found = runCli({"check", "--package-path", dir.path() + "/ws", file});
  INFO(found.err);
  CHECK(found.exit_code == 0);
  CHECK_THAT(found.out, Contains("mesh files: 1, all found and readable"));
}
