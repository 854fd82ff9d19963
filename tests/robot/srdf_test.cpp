// MoveIt SRDF files: the disabled collision pairs read with their reasons, unknown links warned about, bad files
// refused with their line, and the file found beside a package's URDF.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "robot/builtin/toy_arm.h"
#include "robot/urdf/srdf_reader.h"

using Catch::Matchers::Contains;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "robosandbox_srdf_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("an SRDF's disable_collisions are read with their reasons", "[robot][srdf]") {
  const robot::Model arm = robot::toyArmModel();
  const std::string path = writeTemp("arm.srdf", R"(<?xml version="1.0"?>
<robot name="toy_arm">
  <group name="arm"><joint name="joint1"/></group>
  <disable_collisions link1="base" link2="link1" reason="Adjacent"/>
  <disable_collisions link1="link1" link2="link3" reason="Never"/>
  <disable_collisions link1="link1" link2="gripper" reason="Never"/>
</robot>
)");
  std::vector<std::string> warnings;
  const std::vector<robot::DisabledCollision> pairs = robot::readSrdfDisabledCollisions(path, arm, &warnings);
  REQUIRE(pairs.size() == 2);
  CHECK(pairs[0].link1 == "base");
  CHECK(pairs[0].link2 == "link1");
  CHECK(pairs[0].reason == "Adjacent");
  CHECK(pairs[1].reason == "Never");
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Contains("arm.srdf:6: warning: <disable_collisions> names link 'gripper'"));
  // written back and read again: the same pairs
  const std::string again = writeTemp("again.srdf", robot::writeSrdf("toy_arm", pairs));
  const std::vector<robot::DisabledCollision> back = robot::readSrdfDisabledCollisions(again, arm);
  REQUIRE(back.size() == 2);
  CHECK(back[1].link2 == "link3");
}

TEST_CASE("a bad SRDF is refused with its file and line", "[robot][srdf]") {
  const robot::Model arm = robot::toyArmModel();
  CHECK_THROWS_WITH(robot::readSrdfDisabledCollisions(writeTemp("a.srdf", "<robot>\n<disable_collisions link1=\"base\"/>\n</robot>\n"), arm),
                    Contains("a.srdf:2:") && Contains("needs link1 and link2"));
  CHECK_THROWS_WITH(robot::readSrdfDisabledCollisions(writeTemp("b.srdf", "<srdf/>\n"), arm),
                    Contains("root element is <robot>"));
  CHECK_THROWS_WITH(robot::readSrdfDisabledCollisions(writeTemp("c.srdf", "<robot><a></robot>\n"), arm),
                    Contains("c.srdf:"));
  CHECK_THROWS(robot::readSrdfDisabledCollisions("/nonexistent/x.srdf", arm));
}

TEST_CASE("the SRDF of a robot package is found beside its URDF or in ../srdf", "[robot][srdf]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "robosandbox_srdf_pkg";
  std::filesystem::remove_all(dir);  // what an earlier run left
  std::filesystem::create_directories(dir / "urdf");
  std::filesystem::create_directories(dir / "srdf");
  std::ofstream(dir / "urdf" / "bot.urdf") << "<robot name=\"bot\"/>";
  CHECK(robot::findSrdfBeside((dir / "urdf" / "bot.urdf").string()).empty());
  std::ofstream(dir / "srdf" / "bot.srdf") << "<robot name=\"bot\"/>";
  CHECK(robot::findSrdfBeside((dir / "urdf" / "bot.urdf").string()) == (dir / "srdf" / "bot.srdf").string());
  std::ofstream(dir / "urdf" / "bot.srdf") << "<robot name=\"bot\"/>";
  CHECK(robot::findSrdfBeside((dir / "urdf" / "bot.urdf").string()) == (dir / "urdf" / "bot.srdf").string());
}
