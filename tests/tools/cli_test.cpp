// The robosandbox executable's contracts: subcommands, output formats and exit codes (0 ok, 1 a failed
// comparison, 2 bad input).
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

const std::string kAsset = ROBOSANDBOX_ASSETS_DIR "/toy_arm.urdf";

// A bad-input failure: exit code 2, nothing on stdout, exactly one line on stderr containing `what`.
void requireUsageError(const tools_test::CliResult& r, const std::string& what) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Contains(what));
}

const nlohmann::json* findLink(const nlohmann::json& j, const std::string& name) {
  for (const auto& l : j.at("links"))
    if (l.at("name") == name) return &l;
  return nullptr;
}

}  // namespace

TEST_CASE("urdf toy_arm prints the committed asset byte for byte and -o writes the same bytes",
          "[tools][cli]") {
  const auto r = runCli({"urdf", "toy_arm"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == tools_test::readFile(kAsset));
  TempDir dir;
  const auto w = runCli({"urdf", "toy_arm", "-o", dir.path() + "/arm.urdf"});
  REQUIRE(w.exit_code == 0);
  CHECK(tools_test::readFile(dir.path() + "/arm.urdf") == r.out);
}

TEST_CASE("urdf -o /dev/stdout writes into standard output and leaves /dev/stdout a link", "[tools][cli]") {
  const auto r = runCli({"urdf", "toy_arm", "-o", "/dev/stdout"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == tools_test::readFile(kAsset) + "wrote /dev/stdout\n");
  CHECK(std::filesystem::is_symlink("/dev/stdout"));
}

TEST_CASE("urdf rejects a robot name it does not know", "[tools][cli]") {
  requireUsageError(runCli({"urdf", "octopus"}), "octopus");
}

TEST_CASE("check summarises a valid URDF: links, joints, degrees of freedom in file order, total mass",
          "[tools][cli]") {
  const auto r = runCli({"check", kAsset});
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("degrees of freedom: 3"));
  CHECK_THAT(r.out, Contains("q1: joint1 (revolute"));
  CHECK_THAT(r.out, Contains("q2: joint2 (revolute"));
  CHECK_THAT(r.out, Contains("q3: joint3 (prismatic, [-1, 1])"));
  CHECK_THAT(r.out, Contains("total mass: 25.9 kg"));
}

TEST_CASE("check exits 2 with one line naming a missing file", "[tools][cli]") {
  requireUsageError(runCli({"check", "/nonexistent/robot.urdf"}), "/nonexistent/robot.urdf");
}

TEST_CASE("check exits 2 naming the joint of a URDF with a zero axis", "[tools][cli]") {
  TempDir dir;
  const std::string path = dir.write("bad.urdf", R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="hinge" type="revolute">
    <parent link="a"/><child link="b"/>
    <axis xyz="0 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)");
  const auto r = runCli({"check", path});
  requireUsageError(r, "hinge");
  CHECK_THAT(r.err, Contains("bad.urdf"));
}

TEST_CASE("check exits 2 on a FIFO instead of blocking on it", "[tools][cli]") {
  TempDir dir;
  const std::string fifo = dir.path() + "/robot.urdf";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  requireUsageError(runCli({"check", fifo}), fifo);
}

TEST_CASE("fk prints the homework's check values for q = [0, pi/4, 0.7]", "[tools][cli]") {
  const auto r = runCli({"fk", "--qpos", "0,pi/4,0.7"});
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("Link link3's pose is: Pose([1.41421, 3.01421, 1.4], [0.92388, 0, 0, -0.382683])."));
  CHECK_THAT(r.out,
             Contains("Link right_pad's pose is: Pose([1.80312, 3.40312, -0.2], [0.92388, 0, 0, -0.382683])."));
}

TEST_CASE("fk --json gives robot, joints, qpos and every link's position and w-first quaternion",
          "[tools][cli]") {
  const auto r = runCli({"fk", "--robot", kAsset, "--qpos", "0.1pi,0.2pi,-0.3", "--json"});
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j.at("robot") == "toy_arm");
  CHECK(j.at("joints") == nlohmann::json({"joint1", "joint2", "joint3"}));
  REQUIRE(j.at("qpos").size() == 3);
  CHECK(j.at("qpos")[0].get<double>() == 0.1 * M_PI);  // full double precision survives the round trip
  CHECK(j.at("links")[0].at("name") == "base");
  const nlohmann::json* ee = findLink(j, "end_effector");
  REQUIRE(ee);
  // T([0.1pi, 0.2pi, -0.3]) of the end effector: p = (2.112, 2.697, 1.15), R = Rz(-0.3 pi)
  const auto p = ee->at("position").get<std::vector<double>>();
  const auto w = ee->at("quaternion").get<std::vector<double>>();
  CHECK(p[0] == Approx(1.6 * std::sin(0.1 * M_PI) + 2.0 * std::sin(0.3 * M_PI)).margin(1e-12));
  CHECK(p[1] == Approx(1.6 * std::cos(0.1 * M_PI) + 2.0 * std::cos(0.3 * M_PI)).margin(1e-12));
  CHECK(p[2] == Approx(1.15).margin(1e-12));
  CHECK(w[0] == Approx(std::cos(0.15 * M_PI)).margin(1e-12));
  CHECK(w[3] == Approx(-std::sin(0.15 * M_PI)).margin(1e-12));
  CHECK(std::abs(w[1]) < 1e-12);
  CHECK(std::abs(w[2]) < 1e-12);
}

TEST_CASE("fk exits 2 for a wrong number of joint values", "[tools][cli]") {
  requireUsageError(runCli({"fk", "--qpos", "0,0"}), "expected 3 joint values, got 2");
}

TEST_CASE("fk exits 2 for a joint value outside its limits, naming the joint", "[tools][cli]") {
  requireUsageError(runCli({"fk", "--qpos", "0,0,1.5"}), "joint3");
}

TEST_CASE("fk exits 2 for NaN and for a value that is not a number", "[tools][cli]") {
  requireUsageError(runCli({"fk", "--qpos", "0,nan,0"}), "--qpos");
  requireUsageError(runCli({"fk", "--qpos", "0,abc,0"}), "abc");
}

TEST_CASE("sim drives the joints and reports a deviation from the analytic poses within tolerance",
          "[tools][cli][sim]") {
  const auto r = runCli({"sim", "--qpos", "0,pi/4,0.7", "--json"});
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j.at("passed") == true);
  CHECK(j.at("max_position_deviation_m").get<double>() <= 1e-6);
  CHECK(j.at("max_rotation_deviation_rad").get<double>() <= 1e-6);
  const nlohmann::json* l3 = findLink(j, "link3");
  REQUIRE(l3);
  CHECK(l3->at("position")[0].get<double>() == Approx(std::sqrt(2.0)).margin(1e-6));
}

TEST_CASE("sim exits 1 when the arm has not reached the configuration in the steps given", "[tools][cli][sim]") {
  const auto r = runCli({"sim", "--qpos", "pi,pi/2,0.9", "--steps", "2"});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Contains("FAIL"));
}

TEST_CASE("run with no arguments prints Fig. 2, writes the pose logs under out/ and passes", "[tools][cli][sim]") {
  TempDir dir;
  const auto r = runCli({"run"}, dir.path());
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, StartsWith("Test with qpos: [0, 0, 0].\nLink base's pose is: Pose([0, 0, 0], [1, 0, 0, 0]).\n"));
  CHECK_THAT(r.out, Contains("Test with qpos: [0, 0, 0.7].\n"));
  CHECK_THAT(r.out, Contains("Link end_effector's pose is: Pose([0, 3.6, 0.15], [1, 0, 0, 0]).\n"));
  CHECK_THAT(r.out, Contains("Link left_pad's pose is: Pose([0, 3.05, -0.2], [1, 0, 0, 0]).\n"));
  CHECK_THAT(r.out, !Contains("_frame"));  // the URDF's helper frames stay out of the figure
  CHECK_THAT(r.out, Contains("PASS"));
  const std::string csv = tools_test::readFile(dir.path() + "/out/toy_arm_fig2/poses.csv");
  CHECK_THAT(csv, StartsWith("scene,case,step,time,link,x,y,z,qw,qx,qy,qz,fk_x,"));
  CHECK_THAT(tools_test::readFile(dir.path() + "/out/toy_arm_fig2/summary.json"), Contains("\"passed\": true"));
  const std::string jsonl = tools_test::readFile(dir.path() + "/out/toy_arm_fig2/poses.jsonl");
  std::istringstream lines(jsonl);
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) CHECK_NOTHROW(nlohmann::json::parse(line));
  CHECK(n >= 5 * 7);
}

TEST_CASE("run exits 2 naming the path when the pose logs cannot be written, leaving no file", "[tools][cli]") {
  TempDir dir;
  dir.write("blocker", "a file where a folder should be");
  const auto r = runCli({"run", "--out", dir.path() + "/blocker/logs"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("blocker"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/blocker/logs"));
}

TEST_CASE("run stops a scene at the write that fails on a full disk, names the file and leaves nothing of it",
          "[tools][cli][sim]") {
  TempDir dir;
  // 40,000 steps logged every step would write some 300 MB; the files may hold 256 KB each
  const std::string big = dir.write("big.yaml",
                                    "name: big\nrobot: {urdf: toy_arm}\ncases:\n"
                                    "  - {name: a, drive: [1, 0.5, 0.2], steps: 20000, log_every: 1}\n"
                                    "  - {name: b, drive: [2, 0.5, 0.2], steps: 20000, log_every: 1}\n");
  const std::string small = dir.write("small.yaml",
                                      "name: small\nrobot: {urdf: toy_arm}\ncases:\n"
                                      "  - {name: a, drive: [1, 0.5, 0.2], steps: 48, log_every: 24}\n");
  const auto r =
      tools_test::runCliWithFileLimit({"run", big, small, "--out", dir.path() + "/out", "-j", "1"}, 256 << 10);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(dir.path() + "/out/big/poses") && Contains("write failed"));
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/out/big"));
  // the other scene is complete
  CHECK(std::filesystem::exists(dir.path() + "/out/small/summary.json"));
  CHECK(std::filesystem::exists(dir.path() + "/out/small/poses.csv"));
  // the summary row of the failed scene: it stopped within the first few hundred steps, not after 40,000
  std::istringstream table(r.out);
  long steps = -1;
  for (std::string line; std::getline(table, line);)
    if (line.rfind("big ", 0) == 0) {
      std::istringstream row(line);
      std::string name;
      int cases = 0;
      row >> name >> cases >> steps;
    }
  CHECK(steps >= 0);
  CHECK(steps < 2000);
}

TEST_CASE("commands that draw nothing run without the render module: drawing without it exits 2 naming it",
          "[tools][cli]") {
  // a copy of the executable alone in a folder: the module it loads from its own folder is not there
  TempDir dir;
  const std::string exe = dir.path() + "/robosandbox";
  std::filesystem::copy_file(ROBOSANDBOX_CLI, exe);
  const auto fk = tools_test::runProgram(exe, {"fk", "--qpos", "0,pi/4,0.7"});
  CHECK(fk.exit_code == 0);
  CHECK_THAT(fk.out, Contains("Link link3's pose is: Pose([1.41421, 3.01421, 1.4]"));
  const auto render = tools_test::runProgram(exe, {"render", "--qpos", "0,0,0", "--out", dir.path() + "/a.png"});
  CHECK(render.exit_code == 2);
  CHECK_THAT(render.err, Contains("cannot find the render module: neither " + dir.path() +
                                  "/librobosandbox_render_module.so nor "));
  CHECK(std::count(render.err.begin(), render.err.end(), '\n') == 1);
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/a.png"));
}

TEST_CASE("an unknown subcommand or option exits 2 with one line, and --help exits 0", "[tools][cli]") {
  const auto bad = runCli({"fly"});
  CHECK(bad.exit_code == 2);
  CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
  CHECK(runCli({"fk", "--qpos", "0,0,0", "--bogus"}).exit_code == 2);
  for (const char* sub : {"urdf", "check", "fk", "sim", "run"}) {
    const auto h = runCli({sub, "--help"});
    CHECK(h.exit_code == 0);
    CHECK_THAT(h.out, Contains("Usage"));
  }
}

TEST_CASE("run --shard selects a stable part of the scenes and refuses a shard outside 1..N", "[tools][cli]") {
  TempDir dir;
  const auto one = runCli({"run", "--shard", "1/2"}, dir.path());
  const auto two = runCli({"run", "--shard", "2/2"}, dir.path());
  CHECK(one.exit_code == 0);
  CHECK(two.exit_code == 0);
  // the built-in scene lands in exactly one of the two shards
  CHECK((one.out.find("Test with qpos:") == std::string::npos) != (two.out.find("Test with qpos:") == std::string::npos));
  requireUsageError(runCli({"run", "--shard", "3/2"}), "--shard");
}

TEST_CASE("a joint value nested a hundred thousand levels deep is refused, not a crash", "[tools][cli]") {
  requireUsageError(runCli({"fk", "--qpos", std::string(100000, '-') + "0,0,0"}), "nested more than 64 levels");
  requireUsageError(runCli({"fk", "--qpos", std::string(100000, '(') + "0,0,0"}), "nested more than 64 levels");
}

TEST_CASE("an empty output path is refused, naming the option, and nothing is written", "[tools][cli]") {
  TempDir dir;
  requireUsageError(runCli({"run", "--out", ""}, dir.path()), "--out: expected a folder name, got an empty one");
  requireUsageError(runCli({"urdf", "toy_arm", "-o", ""}, dir.path()), "--output: expected a file name");
  requireUsageError(runCli({"workspace", "--out", ""}, dir.path()), "--out: expected a folder name");
  requireUsageError(runCli({"run", "--shard", ""}, dir.path()), "--shard: expected K/N");
  requireUsageError(runCli({"render", "--qpos", "0,0,0", "--depth", ""}, dir.path()), "--depth: expected a file name");
  CHECK(std::filesystem::is_empty(dir.path()));
}

TEST_CASE("tolerances, step and job counts must be numbers in range, said in words", "[tools][cli]") {
  requireUsageError(runCli({"sim", "--qpos", "0,0,0", "--tolerance", "nan"}),
                    "--tolerance: expected a positive number, got 'nan'");
  requireUsageError(runCli({"sim", "--qpos", "0,0,0", "--tolerance", "0"}), "expected a positive number, got '0'");
  requireUsageError(runCli({"run", "--tolerance", "inf"}), "--tolerance: expected a positive number, got 'inf'");
  requireUsageError(runCli({"sim", "--qpos", "0,0,0", "--steps", "1.5"}),
                    "--steps: expected a whole number from 1 to 100000000, got '1.5'");
  requireUsageError(runCli({"run", "-j", "0"}), "--jobs: expected a whole number from 1 to 1024, got '0'");
}

TEST_CASE("an unknown command is named in the error with the commands there are", "[tools][cli]") {
  requireUsageError(runCli({"bogus"}), "unknown command 'bogus' (commands: urdf, check, fk,");
}

TEST_CASE("standard output that cannot be written is an error, not a silent success", "[tools][cli]") {
  const auto r = tools_test::runProgram("/bin/sh", {"-c", std::string("exec '") + ROBOSANDBOX_CLI +
                                                              "' fk --qpos 0,0,0 > /dev/full"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("cannot write the standard output: No space left on device"));
}

TEST_CASE("workspace plots that cannot be written whole leave no file behind", "[tools][cli]") {
  TempDir dir;
  const std::string out = dir.path() + "/ws";
  // every plot is larger than the limit: each write fails part way
  const auto r = tools_test::runCliWithFileLimit({"workspace", "--samples", "1000", "--probes", "100", "--out", out},
                                                 20000);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("workspace_top.png"));
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    CHECK_FALSE(e.is_regular_file());
}

TEST_CASE("a robot without movable joints needs no --qpos: one with joints names them when it is missing",
          "[tools][cli]") {
  TempDir dir;
  const std::string urdf = dir.write(
      "solo.urdf", "<robot name=\"solo\"><link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry>"
                   "</visual></link></robot>\n");
  const auto fk = runCli({"fk", "--robot", urdf});
  CHECK(fk.exit_code == 0);
  CHECK_THAT(fk.out, Contains("Link a's pose is: Pose([0, 0, 0], [1, 0, 0, 0])."));
  CHECK(runCli({"sim", "--robot", urdf}).exit_code == 0);
  requireUsageError(runCli({"fk"}), "--qpos is required: expected 3 joint values (joint1, joint2, joint3)");
  requireUsageError(runCli({"sim"}), "--qpos is required: expected 3 joint values");
}

TEST_CASE("run says when a scene has nothing to compare, and prints a tiny tolerance as it is", "[tools][cli]") {
  TempDir dir;
  const std::string scene = dir.write("passive.yaml", "name: passive_only\nrobot:\n  urdf: toy_arm\ncases:\n"
                                                      "  - name: fall\n    passive: {q: [0, 0, 0]}\n"
                                                      "    duration: 0.1\n");
  const auto r = runCli({"run", scene, "--out", dir.path() + "/out"});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("PASS: nothing to compare: no case of the scene checks link poses"));
  const auto t = runCli({"run", "--tolerance", "1e-20", "--out", dir.path() + "/out2"});
  CHECK(t.exit_code == 1);
  CHECK_THAT(t.out, Contains("within 1e-20 m and rad"));
}

TEST_CASE("check reads the URDF's mesh files, warns of a missing one and refuses an unreadable one, naming the link",
          "[tools][cli]") {
  TempDir dir;
  auto robot = [&](const std::string& mesh) {
    return dir.write("r.urdf", "<robot name=\"r\"><link name=\"a\"><visual><geometry><mesh filename=\"" + mesh +
                                   "\"/></geometry></visual></link></robot>\n");
  };
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  dir.write("bad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n");
  const auto ok = runCli({"check", robot("tri.obj")});
  CHECK(ok.exit_code == 0);
  CHECK_THAT(ok.out, Contains("mesh files: 1, all found and readable"));
  const auto missing = runCli({"check", robot("missing.stl")});
  CHECK(missing.exit_code == 0);
  CHECK_THAT(missing.out, Contains("warning: link 'a' visual 0: mesh 'missing.stl': no such file (looked in "));
  CHECK_THAT(missing.out, Contains("the robot is drawn without it, as RViz draws it"));
  requireUsageError(runCli({"check", "--strict", robot("missing.stl")}), "link 'a' visual 0: mesh 'missing.stl': no such file");
  requireUsageError(runCli({"check", "--strict", robot("../nowhere/outside.stl")}), "no such file (looked in ");
  requireUsageError(runCli({"check", robot("bad.stl")}), "not a readable mesh");
}

TEST_CASE("whole numbers with a leading zero are read as decimals", "[tools][cli]") {
  const auto r = runCli({"workspace", "--samples", "010", "--probes", "0", "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out).at("samples") == 10);
}
