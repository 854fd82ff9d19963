// The kinematics subcommands' contracts: so3, fk --symbolic, jacobian, velocity and workspace answer the
// homework's questions with the numbers a student can check; bad input exits 2 with one line naming it.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

using Catch::Matchers::Contains;
using tools_test::runCli;

namespace {

const std::string kAssets = ROBOSANDBOX_ASSETS_DIR;

void requireBadInput(const tools_test::CliResult& r, const std::string& what) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Contains(what));
}

nlohmann::json runJson(const std::vector<std::string>& args) {
  const auto r = runCli(args);
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

std::vector<double> vec(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

const double kS = 1 / std::sqrt(2.0);

}  // namespace

TEST_CASE("so3 --quat gives the norm 0.866 of (p + q)/2, its unit form, and a 70.5 degree turn about (1, 1, 0)",
          "[tools][so3]") {
  const auto r = runCli({"so3", "--quat", "1/sqrt2,1/(2sqrt2),1/(2sqrt2),0"});
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("|q| = 0.866025"));
  CHECK_THAT(r.out, Contains("unit quaternion r = q / |q| = [0.816497, 0.408248, 0.408248, 0]"));
  CHECK_THAT(r.out, Contains("axis: [0.707107, 0.707107, 0]"));
  CHECK_THAT(r.out, Contains("angle: 1.23096 rad = 70.5 deg"));
  const auto j = runJson({"so3", "--quat", "1/sqrt2,1/(2sqrt2),1/(2sqrt2),0", "--json"});
  CHECK(j.at("norm").get<double>() == Approx(std::sqrt(3.0) / 2).epsilon(1e-15));
  const auto M = j.at("matrix");
  CHECK(M[0][0].get<double>() == Approx(2.0 / 3).epsilon(1e-15));
  CHECK(M[1][2].get<double>() == Approx(-2.0 / 3).epsilon(1e-15));
}

TEST_CASE("so3 --quat of p and of -p: exponential coordinates 2 pi apart on the x axis, the same rotation",
          "[tools][so3]") {
  const auto j = runJson({"so3", "--quat", "1/sqrt2,1/sqrt2,0,0", "--json"});
  const auto w = vec(j.at("exp_coords")), wm = vec(j.at("exp_coords_of_negated"));
  CHECK(w[0] == Approx(M_PI / 2).epsilon(1e-15));
  CHECK(wm[0] == Approx(-3 * M_PI / 2).epsilon(1e-15));
  CHECK(w[1] == 0.0);
  CHECK(w[2] == 0.0);
  const auto m = runJson({"so3", "--quat=-1/sqrt2,-1/sqrt2,0,0", "--json"});
  CHECK(vec(m.at("exp_coords"))[0] == Approx(-3 * M_PI / 2).epsilon(1e-15));
  CHECK(vec(m.at("exp_coords_canonical"))[0] == Approx(M_PI / 2).epsilon(1e-15));
}

TEST_CASE("so3 --exp builds [w] and exp([w]): --compose shows exp of a sum is not the product of exps",
          "[tools][so3]") {
  const auto e = runJson({"so3", "--exp", "0,pi/2,0", "--json"});
  CHECK(e.at("skew")[0][2].get<double>() == Approx(M_PI / 2));
  CHECK(e.at("matrix")[0][2].get<double>() == Approx(1.0));
  CHECK(vec(e.at("quaternion"))[2] == Approx(kS));
  const auto c = runJson({"so3", "--compose", "pi/2,0,0", "0,pi/2,0", "--json"});
  CHECK_FALSE(c.at("equal").get<bool>());
  CHECK_FALSE(c.at("commute").get<bool>());
  CHECK(c.at("difference_norm").get<double>() > 1.0);
  // exp([wa]) exp([wb]) = Rx(90) Ry(90)
  CHECK(c.at("product_of_exps")[1][0].get<double>() == Approx(1.0));
  const auto parallel = runJson({"so3", "--compose", "0.3,0,0", "0.5,0,0", "--json"});
  CHECK(parallel.at("equal").get<bool>());
  CHECK(parallel.at("commute").get<bool>());
}

TEST_CASE("so3 --mid of the homework's p and q: midpoint norm 0.866, normalised to 70.5 degrees about (1, 1, 0)",
          "[tools][so3]") {
  const auto r = runCli({"so3", "--mid", "1/sqrt2,1/sqrt2,0,0", "1/sqrt2,0,1/sqrt2,0"});
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("|(p + q) / 2| = 0.866025"));
  CHECK_THAT(r.out, Contains("normalised midpoint r = [0.816497, 0.408248, 0.408248, 0]"));
  CHECK_THAT(r.out, Contains("70.5 deg"));
  const auto j = runJson({"so3", "--mid", "1/sqrt2,1/sqrt2,0,0", "1/sqrt2,0,1/sqrt2,0", "--json"});
  CHECK(vec(j.at("midpoint"))[0] == Approx(2 / std::sqrt(6.0)).epsilon(1e-15));
  CHECK(j.at("distances").at("l2_to_negated_q").get<double>() == Approx(std::sqrt(3.0)));
  CHECK(j.at("distances").at("antipodal_min_l2").get<double>() == Approx(1.0));
}

TEST_CASE("so3 --mid of quaternions more than 90 degrees apart also gives the short way's midpoint through -q",
          "[tools][so3]") {
  const auto r = runCli({"so3", "--mid", "1,0,0,0", "-0.8,0.6,0,0"});
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("143.1 deg from p"));
  CHECK_THAT(r.out, Contains("the midpoint of the short way is [0.948683, -0.316228, 0, 0]"));
  CHECK_THAT(r.out, Contains("36.9 deg from p"));
  const auto j = runJson({"so3", "--mid", "1,0,0,0", "-0.8,0.6,0,0", "--json"});
  CHECK(vec(j.at("midpoint_with_negated_q"))[0] == Approx(3 / std::sqrt(10.0)));
  // the homework's p and q are nearer than 90 degrees: no such line
  CHECK_FALSE(runJson({"so3", "--mid", "1/sqrt2,1/sqrt2,0,0", "1/sqrt2,0,1/sqrt2,0", "--json"})
                  .contains("midpoint_with_negated_q"));
  requireBadInput(runCli({"so3", "--mid", "1,0,0,0", "-1,0,0,0"}), "Q = -P (the same rotation)");
}

TEST_CASE("so3 --quat of the identity: -r turns by 2 pi, its exponential coordinates 2 pi from r's", "[tools][so3]") {
  const auto j = runJson({"so3", "--quat", "1,0,0,0", "--json"});
  const std::vector<double> w = vec(j.at("exp_coords_of_negated"));
  CHECK(std::hypot(w[0], w[1], w[2]) == Approx(2 * M_PI));
}

TEST_CASE("so3 exits 2 with one line for no mode, a wrong count, a zero quaternion and two modes", "[tools][so3]") {
  requireBadInput(runCli({"so3"}), "--quat");
  requireBadInput(runCli({"so3", "--quat", "1,2,3"}), "--quat: expected 4 values");
  requireBadInput(runCli({"so3", "--quat", "0,0,0,0"}), "zero quaternion");
  requireBadInput(runCli({"so3", "--exp", "1,x,0"}), "--exp");
  requireBadInput(runCli({"so3", "--quat", "1,0,0,0", "--exp", "0,0,1"}), "excludes");
}

TEST_CASE("fk --symbolic prints the toy arm's T(q) as a student writes it, and its value at the hint's q",
          "[tools][fk][symbolic]") {
  const auto r = runCli({"fk", "--symbolic", "--qpos", "0.1pi,0.2pi,-0.3"});
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("[ cos(q1 + q2)   sin(q1 + q2)  0  1.6 sin(q1) + 2 sin(q1 + q2) ]\n"
                             "[ -sin(q1 + q2)  cos(q1 + q2)  0  1.6 cos(q1) + 2 cos(q1 + q2) ]\n"
                             "[ 0              0             1  0.85 - q3                    ]\n"
                             "[ 0              0             0  1                            ]\n"));
  CHECK_THAT(r.out, Contains("q3 = joint3 (prismatic, m)"));
  CHECK_THAT(r.out, Contains("[ 0.587785,  0.809017,         0,   2.11246]"));
  CHECK_THAT(r.out, Contains("largest difference from forward kinematics: 0"));
  const auto latex = runCli({"fk", "--symbolic", "--latex"});
  REQUIRE(latex.exit_code == 0);
  CHECK_THAT(latex.out, Contains("\\begin{bmatrix}"));
  CHECK_THAT(latex.out, Contains("1.6 \\sin q_{1} + 2 \\sin(q_{1} + q_{2})"));
  const auto j = runJson({"fk", "--symbolic", "--link", "left_pad", "--json"});
  CHECK(j.at("link") == "left_pad");
  CHECK(j.at("matrix")[0][3] == "1.6 sin(q1) + 1.45 sin(q1 + q2)");
  CHECK(j.at("matrix")[2][3] == "0.5 - q3");
}

TEST_CASE("fk --symbolic works on a URDF tree, for the chain to the named link", "[tools][fk][symbolic]") {
  const auto j = runJson({"fk", "--symbolic", "--robot", kAssets + "/toy_car.urdf", "--link", "rear_left_wheel",
                          "--qpos", "0.2,0,0,1.1,0", "--json"});
  REQUIRE(j.at("variables").size() == 1);
  CHECK(j.at("variables")[0].at("joint") == "rear_left_wheel_joint");
  CHECK(j.at("variables")[0].at("name") == "q4");
  CHECK(j.at("deviation_from_fk").get<double>() < 1e-12);
  CHECK(j.at("matrix")[0][3] == "-0.8");
}

TEST_CASE("fk still requires --qpos without --symbolic, and --link and --latex need --symbolic",
          "[tools][fk][symbolic]") {
  requireBadInput(runCli({"fk"}), "--qpos is required");
  requireBadInput(runCli({"fk", "--qpos", "0,0,0", "--link", "link1"}), "--symbolic");
  requireBadInput(runCli({"fk", "--symbolic", "--link", "hand"}), "--link: no link 'hand' in toy_arm");
}

TEST_CASE("jacobian gives the toy arm's space and body twist jacobians, rows v then w", "[tools][jacobian]") {
  const auto s = runJson({"jacobian", "--link", "end_effector", "--qpos", "0,pi/4,0.7", "--json"});
  CHECK(s.at("frame") == "space");
  CHECK(s.at("rows") == nlohmann::json({"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"}));
  const auto J = s.at("jacobian");
  // joint2's axis: -z through (0, 1.6): v = p x a = (-1.6, 0, 0), w = (0, 0, -1); joint3 slides along -z
  CHECK(J[0][1].get<double>() == Approx(-1.6).epsilon(1e-15));
  CHECK(J[5][1].get<double>() == -1.0);
  CHECK(J[2][2].get<double>() == -1.0);
  const auto b = runJson({"jacobian", "--link", "end_effector", "--qpos", "0,pi/4,0.7", "--frame", "body", "--json"});
  // the end effector's origin moves 2 m/s per rad of joint2, along its own x axis
  CHECK(b.at("jacobian")[0][1].get<double>() == Approx(2.0).epsilon(1e-15));
  const auto text = runCli({"jacobian", "--link", "end_effector", "--qpos", "0,pi/4,0.7"});
  CHECK_THAT(text.out, Contains("Space Jacobian J_s of link end_effector"));
  CHECK_THAT(text.out, Contains("  w_z       -1      -1       0"));
}

TEST_CASE("jacobian exits 2 naming an unknown link, a bad frame and a wrong number of joint values",
          "[tools][jacobian]") {
  requireBadInput(runCli({"jacobian", "--link", "hand", "--qpos", "0,0,0"}), "--link: no link 'hand'");
  requireBadInput(runCli({"jacobian", "--link", "link1", "--qpos", "0,0,0", "--frame", "world"}), "--frame");
  requireBadInput(runCli({"jacobian", "--link", "link1", "--qpos", "0,0"}), "expected 3 joint values, got 2");
}

TEST_CASE("velocity answers the homework: left_pad's centre at (-pi/6, pi/6, 1/2) moving at (1, 2, 1)",
          "[tools][velocity]") {
  const auto j = runJson({"velocity", "--link", "left_pad", "--qpos=-pi/6,pi/6,1/2", "--qvel", "1,2,1", "--json"});
  const auto v_s = vec(j.at("v_s")), v_e = vec(j.at("v_e")), p = vec(j.at("point_world"));
  CHECK(v_s[0] == Approx(4.35 + 0.8 * std::sqrt(3.0)).epsilon(1e-14));
  CHECK(v_s[1] == Approx(0.8).epsilon(1e-14));
  CHECK(v_s[2] == Approx(-1.0).epsilon(1e-14));
  // the arm's heading is q1 + q2 = 0 there: the link frame is aligned with the world
  for (int i = 0; i < 3; ++i) CHECK(v_e[i] == Approx(v_s[i]).margin(1e-14));
  CHECK(p[0] == Approx(-0.8).epsilon(1e-14));
  CHECK(p[1] == Approx(1.45 + 0.8 * std::sqrt(3.0)).epsilon(1e-14));
  // joint1's range is [0, 2 pi]: -pi/6 is noted, not refused, and gives what 11 pi/6 gives
  REQUIRE(j.at("outside_limits").size() == 1);
  const auto same = runJson({"velocity", "--link", "end_effector", "--point", "0,-0.55,-0.35", "--qpos",
                             "11pi/6,pi/6,1/2", "--qvel", "1,2,1", "--json"});
  for (int i = 0; i < 3; ++i) CHECK(vec(same.at("v_s"))[i] == Approx(v_s[i]).margin(1e-13));
  CHECK(same.at("outside_limits").empty());
  const auto text = runCli({"velocity", "--link", "left_pad", "--qpos=-pi/6,pi/6,1/2", "--qvel", "1,2,1"});
  CHECK_THAT(text.out, Contains("v_s = d(p_W)/dt = [5.73564, 0.8, -1] m/s"));
  CHECK_THAT(text.out, Contains("v_e = R_WL^-1 v_s = [5.73564, 0.8, -1] m/s"));
}

TEST_CASE("velocity exits 2 for a wrong number of joint velocities or point coordinates", "[tools][velocity]") {
  requireBadInput(runCli({"velocity", "--link", "left_pad", "--qpos", "0,0,0", "--qvel", "1,2"}),
                  "--qvel: expected 3 joint velocities, got 2");
  requireBadInput(runCli({"velocity", "--link", "left_pad", "--point", "1,2", "--qpos", "0,0,0", "--qvel", "1,2,3"}),
                  "--point: expected 3 values");
}

TEST_CASE("workspace reports the toy arm's tube, its exact volume 12.8 pi and a sampled estimate beside it",
          "[tools][workspace]") {
  tools_test::TempDir dir;
  const auto j = runJson({"workspace", "--samples", "40000", "--probes", "8000", "--out", dir.path(), "--json"});
  const auto& c = j.at("closed_form");
  CHECK(c.at("radius_min").get<double>() == Approx(std::sqrt(6.56)).epsilon(1e-14));
  CHECK(c.at("radius_max").get<double>() == Approx(3.6).epsilon(1e-14));
  CHECK(c.at("height_min").get<double>() == Approx(-0.15).epsilon(1e-14));
  CHECK(c.at("height_max").get<double>() == Approx(1.85).epsilon(1e-14));
  CHECK(c.at("volume").get<double>() == Approx(12.8 * M_PI).epsilon(1e-14));
  const double v = j.at("volume").at("estimate"), sd = j.at("volume").at("std");
  CHECK(std::abs(v - 12.8 * M_PI) < 4 * sd);
  CHECK(j.at("radius").at("max").get<double>() <= 3.6 + 1e-12);
  REQUIRE(j.at("plots").size() >= 2);
  for (const auto& p : j.at("plots")) {
    const std::string png = tools_test::readFile(p.get<std::string>());
    CHECK(png.substr(0, 8) == "\x89PNG\r\n\x1a\n");
  }
}

TEST_CASE("workspace takes the configuration box from --limits and prints the closed form in text",
          "[tools][workspace]") {
  const auto r = runCli({"workspace", "--limits", "0:2pi,-pi/2:pi/2,-1:1", "--samples", "5000", "--probes", "500"});
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("W = { p : 2.56125 <= r(p) <= 3.6, -0.15 <= h(p) <= 1.85 } (m)"));
  CHECK_THAT(r.out, Contains("exact volume pi (r_max^2 - r_min^2) (h_max - h_min) = 40.2124 m^3"));
  // half a turn of joint1: no closed form
  const auto half =
      runJson({"workspace", "--limits", "0:pi,-pi/2:pi/2,-1:1", "--samples", "2000", "--probes", "0", "--json"});
  CHECK(half.at("closed_form").is_null());
  requireBadInput(runCli({"workspace", "--limits", "0:1,0:1"}), "--limits: expected 3 ranges");
  requireBadInput(runCli({"workspace", "--limits", "0:1,1:0,0:1"}), "--limits range 2");
  requireBadInput(runCli({"workspace", "--link", "hand"}), "--link: no link 'hand'");
}

TEST_CASE("velocity and so3 refuse inputs whose results would not be finite numbers", "[tools][so3]") {
  requireBadInput(runCli({"velocity", "--link", "left_pad", "--qpos", "0,0,0", "--qvel", "1e308,1e308,1e308",
                          "--point", "1e308,1e308,0"}),
                  "velocity: the result overflows");
  requireBadInput(runCli({"so3", "--exp", "1e300,0,0"}), "--exp: expected an angle |w| below 1e15 rad");
  requireBadInput(runCli({"so3", "--compose", "0,1,0", "1e300,0,0"}), "--compose B: expected an angle below 1e15");
}

TEST_CASE("fk --base places the root link in the world and moves every link with it", "[tools][fk]") {
  const auto at0 = runCli({"fk", "--qpos", "0.3,0.2,0.1", "--json"});
  const auto moved = runCli({"fk", "--qpos", "0.3,0.2,0.1", "--json", "--base", "1,2,3,0,0,pi/2"});
  REQUIRE(at0.exit_code == 0);
  REQUIRE(moved.exit_code == 0);
  const auto a = nlohmann::json::parse(at0.out)["links"], b = nlohmann::json::parse(moved.out)["links"];
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    // a quarter turn about z, then (1, 2, 3): (x, y, z) -> (1 - y, 2 + x, 3 + z)
    const double x = a[i]["position"][0], y = a[i]["position"][1], z = a[i]["position"][2];
    CHECK(double(b[i]["position"][0]) == Approx(1 - y).margin(1e-12));
    CHECK(double(b[i]["position"][1]) == Approx(2 + x).margin(1e-12));
    CHECK(double(b[i]["position"][2]) == Approx(3 + z).margin(1e-12));
  }
}

TEST_CASE("fk --base auto lifts the root so that the lowest visual point at q touches z = 0", "[tools][fk]") {
  // the 7-DoF arm folded down: part of it would be under the ground with the root at the origin
  const auto j = runJson({"fk", "--robot", kAssets + "/seven_dof_arm.urdf", "--qpos", "0,1.5,0,-0.5,0,0.5,0",
                          "--base", "auto", "--json"});
  const auto k = runJson({"fk", "--robot", kAssets + "/seven_dof_arm.urdf", "--qpos", "0,1.5,0,-0.5,0,0.5,0",
                          "--json"});
  const double lift = j["links"][0]["position"][2].get<double>() - k["links"][0]["position"][2].get<double>();
  CHECK(lift >= 0.0);
  const auto toy = runJson({"fk", "--qpos", "0,0,0", "--base", "auto", "--json"});
  CHECK(toy["links"][0]["position"][2].get<double>() == Approx(0.0).margin(1e-12));  // its base box stands on z = 0
}

TEST_CASE("fk, jacobian and check take a floating joint's seven values and name its six velocities",
          "[tools][floating]") {
  tools_test::TempDir dir;
  const std::string file = dir.write(
      "held.urdf",
      "<robot name=\"held\"><link name=\"hand\"><visual><geometry><box size=\"0.1 0.1 0.1\"/></geometry></visual>"
      "</link><link name=\"ball\"/>\n"
      "<joint name=\"loose\" type=\"floating\"><parent link=\"hand\"/><child link=\"ball\"/>"
      "<origin xyz=\"0 0 1\"/></joint></robot>\n");
  const auto check = runCli({"check", file});
  INFO(check.err);
  REQUIRE(check.exit_code == 0);
  CHECK_THAT(check.out, Contains("degrees of freedom: 6 (7 values of q)\n"
                                 "  q1-q7: loose (floating: x, y, z, qw, qx, qy, qz)\n"));
  // 0.5 m along the joint frame's y, turned a quarter about z
  const nlohmann::json fk = runJson({"fk", "--robot", file, "--qpos", "0,0.5,0,1/sqrt2,0,0,1/sqrt2", "--json"});
  CHECK(fk.at("joints") == nlohmann::json({"loose/x", "loose/y", "loose/z", "loose/qw", "loose/qx", "loose/qy",
                                           "loose/qz"}));
  const std::vector<double> p = vec(fk.at("links").at(1).at("position"));
  CHECK(std::abs(p[0]) <= 1e-15);
  CHECK(std::abs(p[1] - 0.5) <= 1e-15);
  CHECK(std::abs(p[2] - 1.0) <= 1e-15);
  const nlohmann::json J = runJson({"jacobian", "--robot", file, "--qpos", "0,0,0,1,0,0,0", "--link", "ball", "--json"});
  CHECK(J.at("joints") == nlohmann::json({"loose/vx", "loose/vy", "loose/vz", "loose/wx", "loose/wy", "loose/wz"}));
  requireBadInput(runCli({"fk", "--robot", file, "--qpos", "0,0,0,0.5,0,0,0"}),
                  "joint 'loose': quaternion (qw, qx, qy, qz) has norm 0.5, expected 1 (within 1e-6)");
  requireBadInput(runCli({"fk", "--robot", file, "--qpos", "0,0,0,1,0,0"}), "expected 7 joint values, got 6");
  requireBadInput(runCli({"sim", "--robot", file, "--qpos", "0,0,0,1,0,0,0"}),
                  "sim does not support joint 'loose', which is floating inside the tree");
}
