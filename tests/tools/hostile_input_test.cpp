// Inputs that are finite but push the arithmetic past it, or ask for unbounded work: refused in one line with exit
// 2, never printed as inf, nan or null, never a loop without end.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

// two joint origins of 1e308 m: each finite, their sum not
const char* kOverflowing =
    "<robot name=\"o\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
    "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"1e308 0 0\"/>"
    "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
    "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"1e308 0 0\"/></joint>"
    "</robot>";

}  // namespace

TEST_CASE("a quaternion of huge but finite parts is a rotation, and only the zero one is refused", "[tools][so3]") {
  const auto r = runCli({"so3", "--quat", "1e308,1e308,0,0"});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("0.707107"));
  const auto zero = runCli({"so3", "--quat", "0,0,0,0"});
  CHECK(zero.exit_code == 2);
  CHECK_THAT(zero.err, Contains("the zero quaternion is no rotation"));
}

TEST_CASE("poses that overflow are refused naming the link, never printed as inf or written as null",
          "[tools][fk]") {
  TempDir dir;
  const std::string urdf = dir.write("over.urdf", kOverflowing);
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"fk", "--robot", urdf, "--qpos", "0.5"},
           {"fk", "--robot", urdf, "--qpos", "0.5", "--json"},
           {"gltf", "--robot", urdf, "--qpos", "0.5", "-o", dir.path() + "/o.glb"}}) {
    const auto r = runCli(args);
    INFO(args.front() << " " << args.back() << ": " << r.out << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("link 'c': its pose is not finite"));
    CHECK(r.out.find("inf") == std::string::npos);
    CHECK(r.out.find("null") == std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/o.glb"));
}

TEST_CASE("a workspace point so far out that its volume overflows is refused", "[tools][workspace]") {
  const auto r = runCli({"workspace", "--point", "1e308,0,0", "--samples", "100", "--probes", "100"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("is not finite"));
}

TEST_CASE("replay refuses a log whose times would take more frames than it draws", "[tools][replay]") {
  TempDir dir;
  const std::string scene = dir.write(
      "long.yaml", "name: long\nrobot: {urdf: toy_arm}\ncases:\n  - {name: reach, set: [0.5, 0, 0], duration: 0.2, "
                   "log_every: 24}\n");
  REQUIRE(runCli({"run", scene, "--out", dir.path() + "/out"}).exit_code == 0);
  const std::string log_path = dir.path() + "/out/long/poses.csv";
  std::istringstream text(tools_test::readFile(log_path));
  // the last logged step's time (field 4 of its rows) becomes 1e300 s
  std::string line, last_step, out;
  std::vector<std::string> rows;
  while (std::getline(text, line)) rows.push_back(line);
  for (std::size_t i = 1; i < rows.size(); ++i) last_step = rows[i].substr(0, rows[i].find(',', rows[i].find(',',
                                                                       rows[i].find(',') + 1) + 1));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string row = rows[i];
    if (i > 0 && row.compare(0, last_step.size(), last_step) == 0 && row[last_step.size()] == ',') {
      const std::size_t time_at = last_step.size() + 1, time_end = row.find(',', time_at);
      row.replace(time_at, time_end - time_at, "1e300");
    }
    out += row + "\n";
  }
  std::ofstream(log_path, std::ios::trunc) << out;
  const auto r = runCli({"replay", dir.path() + "/out/long", "--video", dir.path() + "/long.mp4"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("a replay draws at most 216000"));
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/long.mp4"));
}
