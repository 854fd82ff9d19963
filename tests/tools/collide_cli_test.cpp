// robosandbox collide: a configuration against a scene's static bodies and itself, with the pairs left out, as text
// and JSON, and an SRDF written back.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

const char* kFolder = R"(<robot name="folder">
  <link name="l1"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.2 0.2"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.2 0.2"/></geometry></collision></link>
  <link name="l3"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.2 0.2"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
</robot>
)";

}  // namespace

TEST_CASE("collide names the colliding pairs of a folded arm and a scene's wall, and exits 1", "[tools][collide]") {
  TempDir dir;
  const std::string urdf = dir.write("folder.urdf", kFolder);
  const std::string scene = dir.write("wall.yaml", "robot: {urdf: folder.urdf}\nbodies:\n"
                                                   "  - {name: wall, shape: box, size: [2, 0.2, 2], position: [2.5, 1, 0], static: true}\n"
                                                   "cases:\n  - {name: c, drive: [0, 0]}\n");
  const auto free = runCli({"collide", "--robot", urdf, "--qpos", "0,0", "--scene", scene});
  INFO(free.err);
  CHECK(free.exit_code == 0);
  CHECK_THAT(free.out, Contains("in scene wall (1 bodies): no collision"));
  // folded twice, the last box lies back over the first
  const auto folded = runCli({"collide", "--robot", urdf, "--qpos", "3.1,3.1", "--scene", scene, "--samples", "0"});
  CHECK(folded.exit_code == 1);
  CHECK_THAT(folded.out, Contains("1 colliding pairs"));
  CHECK_THAT(folded.out, Contains("  l1 - l3: depth "));
  CHECK_THAT(folded.out, Contains("2 link pairs left out (2 Adjacent)"));
  // the last box turned to +y reaches y = 0.95 + 0.1, into the wall's face at y = 0.9
  const auto wall = runCli({"collide", "--robot", urdf, "--qpos", "0,1.5", "--scene", scene, "--json", "--samples", "0"});
  CHECK(wall.exit_code == 1);
  const nlohmann::json j = nlohmann::json::parse(wall.out);
  CHECK(j["collides"] == true);
  REQUIRE(j["pairs"].size() == 1);
  CHECK(j["pairs"][0]["a"] == "l3");
  CHECK(j["pairs"][0]["b"] == "body/wall");
  CHECK(j["pairs"][0]["distance"].get<double>() < 0);
  CHECK(j["disabled_pairs"].size() == 2);
}

TEST_CASE("collide --write-srdf writes the pairs it left out, which --srdf reads back", "[tools][collide]") {
  TempDir dir;
  const std::string urdf = dir.write("folder.urdf", kFolder);
  const std::string srdf = dir.path() + "/out.srdf";
  const auto r = runCli({"collide", "--robot", urdf, "--qpos", "0,0", "--write-srdf", srdf, "--samples", "0"});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  std::ifstream in(srdf);
  std::stringstream text;
  text << in.rdbuf();
  CHECK_THAT(text.str(), Contains("<disable_collisions link1=\"l1\" link2=\"l2\" reason=\"Adjacent\"/>"));
  const std::string user = dir.write("user.srdf", "<robot name=\"folder\"><disable_collisions link1=\"l1\" link2=\"l3\" reason=\"User\"/></robot>\n");
  const auto off = runCli({"collide", "--robot", urdf, "--qpos", "3.1,3.1", "--srdf", user, "--samples", "0"});
  CHECK(off.exit_code == 0);
  CHECK_THAT(off.out, Contains("3 link pairs left out (2 Adjacent, 1 User); SRDF " + user));
  const auto bad = runCli({"collide", "--robot", urdf, "--qpos", "0,0", "--margin", "0.5"});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("--margin: expected 0 to 0.01 m"));
}
