// Robots with no joints, or only fixed ones (a lone body, a gripper whose fingers are welded), simulate as one
// rigid body: sim, sim --passive and scenes run them to a verdict instead of crashing.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

const char* kInertial =
    "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
    "</inertial>";

// one link and no joint
std::string loneLink() { return std::string("<robot name=\"one\"><link name=\"a\">") + kInertial + "</link></robot>"; }

// two links welded by a fixed joint, the child with a box to collide with
std::string weldedPair() {
  return std::string("<robot name=\"welded\"><link name=\"a\">") + kInertial + "</link><link name=\"b\">" +
         kInertial + "<collision><geometry><box size=\"0.1 0.1 0.1\"/></geometry></collision></link>"
         "<joint name=\"weld\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"0 0 0.2\"/>"
         "</joint></robot>";
}

}  // namespace

TEST_CASE("a robot without movable joints simulates with sim and sim --passive, fixed or floating", "[tools][sim]") {
  TempDir dir;
  for (const std::string& urdf : {dir.write("one.urdf", loneLink()), dir.write("welded.urdf", weldedPair())}) {
    for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
             {}, {"--passive"}, {"--floating-base", "--base", "0,0,1"}, {"--passive", "--floating-base", "--base",
                                                                          "0,0,1"}}) {
      std::vector<std::string> args{"sim", "--robot", urdf};
      args.insert(args.end(), extra.begin(), extra.end());
      const auto r = runCli(args);
      INFO(urdf << " " << (extra.empty() ? "" : extra.front()) << ": " << r.err);
      CHECK(r.exit_code == 0);
      CHECK_THAT(r.out, Contains("PASS"));
    }
  }
}

TEST_CASE("a scene of a robot without movable joints runs its set, drive and passive cases", "[tools][scenes]") {
  TempDir dir;
  dir.write("welded.urdf", weldedPair());
  for (const char* fixed : {"true", "false"}) {
    const std::string scene = dir.write(
        std::string("rigid_") + fixed + ".yaml",
        std::string("name: rigid_") + fixed + "\nrobot: {urdf: welded.urdf, fixed_base: " + fixed +
            "}\ncases:\n  - {name: still, set: [], duration: 0.25, log_every: 12}\n"
            "  - {name: drive, drive: [], duration: 0.25}\n"
            "  - {name: loose, passive: {q: []}, duration: 0.25, log_every: 12}\n");
    const auto r = runCli({"run", scene, "--out", dir.path() + "/out"});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("PASS"));
  }
}
