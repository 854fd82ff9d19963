// `robosandbox gltf`: the robot's visuals as one binary glTF 2.0 file, a node per link at its pose under a root
// that turns the z-up world into glTF's y-up frame; a logged case as an animation of the links and free bodies;
// the files the Khronos validator accepts; bad arguments refused with nothing written.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "../tools/cli_runner.h"
#include "image/png.h"
#include "robot/builtin/builtin_robots.h"
#include "robot/kinematics/kinematics.h"
#include "robot/urdf/urdf_loader.h"
#include "scenes/batch_runner.h"
#include "scenes/pose_log_reader.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// a .glb read back: its JSON chunk and its BIN chunk
struct Glb {
  json doc;
  std::string bin;

  // node `name`'s index, or -1
  int node(const std::string& name) const {
    for (std::size_t i = 0; i < doc["nodes"].size(); ++i)
      if (doc["nodes"][i].value("name", "") == name) return static_cast<int>(i);
    return -1;
  }
  // the floats of accessor `a`, as the file stores them (tightly packed)
  std::vector<float> floats(int a) const {
    const json& acc = doc["accessors"][static_cast<std::size_t>(a)];
    REQUIRE(acc["componentType"] == 5126);
    const json& view = doc["bufferViews"][acc["bufferView"].get<std::size_t>()];
    const std::size_t n = acc["count"].get<std::size_t>() *
                          std::map<std::string, std::size_t>{{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}}.at(
                              acc["type"].get<std::string>());
    const std::size_t offset = view.value("byteOffset", std::size_t{0}) + acc.value("byteOffset", std::size_t{0});
    REQUIRE(offset + n * 4 <= bin.size());
    std::vector<float> out(n);
    std::memcpy(out.data(), bin.data() + offset, n * 4);
    return out;
  }
};

std::uint32_t u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

// parses the 12-byte header, the JSON chunk and the BIN chunk of a .glb file
Glb readGlb(const std::string& path) {
  const std::string s = tools_test::readFile(path);
  REQUIRE(s.size() >= 20);
  CHECK(s.substr(0, 4) == "glTF");
  CHECK(u32(s, 4) == 2);
  REQUIRE(u32(s, 8) == s.size());
  const std::uint32_t json_length = u32(s, 12);
  CHECK(u32(s, 16) == 0x4E4F534Au);  // "JSON"
  CHECK(json_length % 4 == 0);
  REQUIRE(20 + json_length <= s.size());
  Glb g;
  g.doc = json::parse(s.substr(20, json_length));
  const std::size_t bin_at = 20 + json_length;
  if (bin_at < s.size()) {
    REQUIRE(bin_at + 8 <= s.size());
    const std::uint32_t bin_length = u32(s, bin_at);
    CHECK(u32(s, bin_at + 4) == 0x004E4942u);  // "BIN\0"
    REQUIRE(bin_at + 8 + bin_length == s.size());
    g.bin = s.substr(bin_at + 8, bin_length);
    CHECK(g.doc["buffers"][0]["byteLength"] == bin_length);
  }
  CHECK(g.doc["asset"]["version"] == "2.0");
  return g;
}

// a node's translation and rotation (glTF order x, y, z, w) as a pose
robot::Pose poseOf(const json& node) {
  robot::Pose X;
  if (node.contains("translation")) {
    const json& t = node["translation"];
    X.p = Eigen::Vector3d(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  }
  if (node.contains("rotation")) {
    const json& r = node["rotation"];
    X.R = Eigen::Quaterniond(r[3].get<double>(), r[0].get<double>(), r[1].get<double>(), r[2].get<double>())
              .toRotationMatrix();
  }
  CHECK_FALSE(node.contains("matrix"));
  CHECK_FALSE(node.contains("scale"));
  return X;
}

double rotationDistance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

// the one root node, checked to turn the z-up world into glTF's y-up frame; returns its pose in glTF's frame
robot::Pose checkedRoot(const Glb& g) {
  REQUIRE(g.doc["scenes"][g.doc["scene"].get<std::size_t>()]["nodes"].size() == 1);
  const json& root = g.doc["nodes"][g.doc["scenes"][0]["nodes"][0].get<std::size_t>()];
  const robot::Pose X = poseOf(root);
  CHECK((X.R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm() < 1e-12);   // world up is glTF's up
  CHECK((X.R * Eigen::Vector3d::UnitY() + Eigen::Vector3d::UnitZ()).norm() < 1e-12);   // world y is glTF's -z
  CHECK(X.p.norm() == 0.0);
  return X;
}

// the path of `program` on PATH, or ""
std::string onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / program;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

const char* kScene =
    "name: export\nrobot: {urdf: toy_arm}\nworld: {ground: {height: 0}}\n"
    "bodies:\n  - {name: crate, shape: box, size: [0.5, 0.5, 0.5], mass: 2, position: [2.5, -1.5, 1.5],"
    " color: [0.2, 0.6, 0.3, 1]}\n"
    "cases:\n  - {name: reach, drive: [1.2, 0.5, 0.4], duration: 1.0, log_every: 24}\n"
    "  - {name: hold, set: [0, 0, 0], steps: 24}\n";

// a scene run into `dir`/out: its output folder
std::string runScene(const tools_test::TempDir& dir) {
  const std::string scene_path = dir.write("export.yaml", kScene);
  scenes::BatchOptions options;
  options.out_dir = dir.path() + "/out";
  const scenes::BatchReport r = scenes::runBatch({{scene_path, ""}}, options);
  REQUIRE(r.exitCode() == 0);
  return options.out_dir + "/export";
}

// a URDF with a textured OBJ (its .mtl names a PNG) and a box coloured by the URDF; returns its path
std::string texturedRobot(const tools_test::TempDir& dir) {
  fs::create_directories(dir.path() + "/robot/meshes");
  std::ofstream(dir.path() + "/robot/meshes/quad.obj")
      << "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
         "usemtl skin\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
  std::ofstream(dir.path() + "/robot/meshes/quad.mtl") << "newmtl skin\nKd 0.2 0.4 0.6\nmap_Kd checker.png\n";
  image::RgbImage checker;
  checker.width = checker.height = 4;
  checker.pixels.assign(4 * 4 * 3, 0);
  for (int i = 0; i < 16; ++i)
    if ((i + i / 4) % 2) std::memset(&checker.pixels[static_cast<std::size_t>(i) * 3], 255, 3);
  std::ofstream(dir.path() + "/robot/meshes/checker.png", std::ios::binary) << image::encodePng(checker);
  return dir.write("robot/textured.urdf",
                   "<robot name=\"textured\">\n"
                   "  <material name=\"red\"><color rgba=\"1 0 0 0.5\"/></material>\n"
                   "  <link name=\"base\"><visual><geometry><mesh filename=\"meshes/quad.obj\"/></geometry>"
                   "</visual></link>\n"
                   "  <link name=\"arm\"><visual><origin xyz=\"0 0 0.5\" rpy=\"0.1 0.2 0.3\"/>"
                   "<geometry><box size=\"0.1 0.2 0.3\"/></geometry><material name=\"red\"/></visual></link>\n"
                   "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
                   "<origin xyz=\"0 0 1\"/><axis xyz=\"0 1 0\"/>"
                   "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
                   "</robot>\n");
}


// a URDF whose visuals each have a different URDF <material> over a mesh's own: the two-material Collada square
// and the OBJ square without material under a half-transparent green, and that OBJ square and a box under a
// texture-only material; returns its path
std::string materialsRobot(const tools_test::TempDir& dir) {
  fs::create_directories(dir.path() + "/looks/meshes");
  std::ofstream(dir.path() + "/looks/meshes/two.dae") << kTwoMaterialDae;
  std::ofstream(dir.path() + "/looks/meshes/plain.obj") << kPlainQuadObj;
  std::ofstream(dir.path() + "/looks/meshes/skin.png", std::ios::binary) << redBluePng();
  const auto link = [](const std::string& name, const std::string& geometry, const std::string& material) {
    return "  <link name=\"" + name + "\"><visual><geometry>" + geometry + "</geometry>" + material +
           "</visual></link>\n";
  };
  const auto fixed = [](const std::string& child) {
    return "  <joint name=\"to_" + child + "\" type=\"fixed\"><parent link=\"dae\"/><child link=\"" + child +
           "\"/></joint>\n";
  };
  const std::string green = "<material name=\"green\"/>", skin = "<material name=\"skin\"/>";
  return dir.write("looks/looks.urdf",
                   "<robot name=\"looks\">\n"
                   "  <material name=\"green\"><color rgba=\"0.1 0.8 0.1 0.5\"/></material>\n"
                   "  <material name=\"skin\"><texture filename=\"meshes/skin.png\"/></material>\n" +
                       link("dae", "<mesh filename=\"meshes/two.dae\"/>", green) +
                       link("plain", "<mesh filename=\"meshes/plain.obj\"/>", green) +
                       link("skinned", "<mesh filename=\"meshes/plain.obj\"/>", skin) +
                       link("box", "<box size=\"1 1 1\"/>", skin) + fixed("plain") + fixed("skinned") +
                       fixed("box") + "</robot>\n");
}

// the primitives of the first visual of link `name`
const json& visualPrimitives(const Glb& g, const std::string& name) {
  const json& link = g.doc["nodes"][static_cast<std::size_t>(g.node(name))];
  const json& visual = g.doc["nodes"][link["children"][0].get<std::size_t>()];
  return g.doc["meshes"][visual["mesh"].get<std::size_t>()]["primitives"];
}

}  // namespace

TEST_CASE("a robot's glTF has a node per link, named after it, at its forward kinematics pose below a y-up root",
          "[render][gltf]") {
  tools_test::TempDir dir;
  const std::string out = dir.path() + "/arm.glb";
  const tools_test::CliResult r = tools_test::runCli({"gltf", "--qpos", "0.3,0.5,0.1", "-o", out});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.rfind("wrote " + out, 0) == 0);
  const Glb g = readGlb(out);
  checkedRoot(g);
  const robot::Model& model = robot::builtinRobotModel(*robot::findBuiltinRobot("toy_arm"));
  Eigen::VectorXd q(3);
  q << 0.3, 0.5, 0.1;
  const std::vector<robot::Pose> X_WL = robot::computeLinkPoses(model, q);
  const json& root = g.doc["nodes"][g.doc["scenes"][0]["nodes"][0].get<std::size_t>()];
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    const robot::Link& link = model.links()[l];
    INFO("link " << link.name);
    const int n = g.node(link.name);
    REQUIRE(n >= 0);
    CHECK(std::count(root["children"].begin(), root["children"].end(), n) == 1);  // directly below the root
    const json& node = g.doc["nodes"][static_cast<std::size_t>(n)];
    const robot::Pose X = poseOf(node);
    CHECK((X.p - X_WL[l].p).norm() < 1e-6);
    CHECK(rotationDistance(X.R, X_WL[l].R) < 1e-6);
    // its visuals: one child each at X_LG, with a mesh whose positions carry their bounds
    REQUIRE(node.value("children", json::array()).size() == link.visuals.size());
    for (std::size_t v = 0; v < link.visuals.size(); ++v) {
      const json& child = g.doc["nodes"][node["children"][v].get<std::size_t>()];
      const robot::Pose X_LG = poseOf(child);
      CHECK((X_LG.p - link.visuals[v].X_LG.p).norm() < 1e-12);
      CHECK(rotationDistance(X_LG.R, link.visuals[v].X_LG.R) < 1e-9);
      for (const json& prim : g.doc["meshes"][child["mesh"].get<std::size_t>()]["primitives"]) {
        const json& position = g.doc["accessors"][prim["attributes"]["POSITION"].get<std::size_t>()];
        REQUIRE(position.contains("min"));
        REQUIRE(position.contains("max"));
        const std::vector<float> p = g.floats(prim["attributes"]["POSITION"].get<int>());
        for (std::size_t i = 0; i < p.size(); ++i) {
          CHECK(p[i] >= position["min"][i % 3].get<float>());
          CHECK(p[i] <= position["max"][i % 3].get<float>());
        }
        // the URDF's colour, else the default grey
        const json& colour = g.doc["materials"][prim["material"].get<std::size_t>()]["pbrMetallicRoughness"];
        const Eigen::Vector4d rgba = link.visuals[v].rgba.value_or(Eigen::Vector4d(0.7, 0.7, 0.7, 1.0));
        for (int c = 0; c < 4; ++c)
          CHECK(colour["baseColorFactor"][c].get<double>() == Approx(rgba[c]).margin(1e-12));
      }
    }
  }
  CHECK_FALSE(g.doc.contains("animations"));
}

TEST_CASE("without --qpos a robot's glTF is at q = 0: a mesh's texture and a URDF colour are its materials",
          "[render][gltf]") {
  tools_test::TempDir dir;
  const std::string urdf = texturedRobot(dir), out = dir.path() + "/textured.glb";
  const tools_test::CliResult r = tools_test::runCli({"gltf", "--robot", urdf, "-o", out});
  REQUIRE(r.exit_code == 0);
  const Glb g = readGlb(out);
  const json& nodes = g.doc["nodes"];
  const json& arm = nodes[static_cast<std::size_t>(g.node("arm"))];
  CHECK(poseOf(arm).p.isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));  // q = 0: the joint's origin
  CHECK(poseOf(arm).R.isIdentity(1e-12));
  const json& box = nodes[arm["children"][0].get<std::size_t>()];
  CHECK(poseOf(box).p.isApprox(Eigen::Vector3d(0, 0, 0.5), 1e-12));
  const json& box_prim = g.doc["meshes"][box["mesh"].get<std::size_t>()]["primitives"][0];
  const json& red = g.doc["materials"][box_prim["material"].get<std::size_t>()];
  CHECK(red["pbrMetallicRoughness"]["baseColorFactor"] == json::array({1.0, 0.0, 0.0, 0.5}));
  CHECK(red["alphaMode"] == "BLEND");
  // the quad: textured, its texture a PNG in the BIN chunk, its uvs flipped to glTF's top-left origin
  const json& base = nodes[static_cast<std::size_t>(g.node("base"))];
  const json& quad = nodes[base["children"][0].get<std::size_t>()];
  const json& quad_prim = g.doc["meshes"][quad["mesh"].get<std::size_t>()]["primitives"][0];
  const json& skin = g.doc["materials"][quad_prim["material"].get<std::size_t>()]["pbrMetallicRoughness"];
  REQUIRE(skin.contains("baseColorTexture"));
  const json& texture = g.doc["textures"][skin["baseColorTexture"]["index"].get<std::size_t>()];
  const json& img = g.doc["images"][texture["source"].get<std::size_t>()];
  CHECK(img["mimeType"] == "image/png");
  const json& view = g.doc["bufferViews"][img["bufferView"].get<std::size_t>()];
  const std::string png = g.bin.substr(view["byteOffset"].get<std::size_t>(), view["byteLength"].get<std::size_t>());
  const image::DecodedPng decoded = image::decodePng(png);
  CHECK(decoded.width == 4);
  const std::vector<float> uv = g.floats(quad_prim["attributes"]["TEXCOORD_0"].get<int>());
  const std::vector<float> p = g.floats(quad_prim["attributes"]["POSITION"].get<int>());
  REQUIRE(uv.size() / 2 == p.size() / 3);
  for (std::size_t i = 0; i < uv.size() / 2; ++i) {
    CHECK(uv[2 * i] == Approx(p[3 * i]));             // u = x on the quad
    CHECK(uv[2 * i + 1] == Approx(1.0f - p[3 * i + 1]));  // v = 1 - y
  }
}

TEST_CASE("a glTF keeps a mesh's own material colours under a URDF colour, which colours the parts without one, "
          "and carries a URDF texture", "[render][gltf]") {
  tools_test::TempDir dir;
  const std::string urdf = materialsRobot(dir), out = dir.path() + "/looks.glb";
  const tools_test::CliResult r = tools_test::runCli({"gltf", "--robot", urdf, "-o", out});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Glb g = readGlb(out);
  const auto material = [&](const json& prim) { return g.doc["materials"][prim["material"].get<std::size_t>()]; };
  // the Collada square: its own red and blue, opaque, not the URDF's green
  const json& dae = visualPrimitives(g, "dae");
  REQUIRE(dae.size() == 2);
  std::vector<json> colours;
  for (const json& prim : dae) {
    colours.push_back(material(prim)["pbrMetallicRoughness"]["baseColorFactor"]);
    CHECK_FALSE(material(prim).contains("alphaMode"));
  }
  std::sort(colours.begin(), colours.end());
  REQUIRE(colours[0].size() == 4);
  for (int c = 0; c < 4; ++c) {
    CHECK(colours[0][c].get<double>() == Approx(std::array<double, 4>{0.1, 0.1, 0.9, 1.0}[c]).margin(1e-6));
    CHECK(colours[1][c].get<double>() == Approx(std::array<double, 4>{0.9, 0.1, 0.1, 1.0}[c]).margin(1e-6));
  }
  // the OBJ square without material: the URDF's colour, alpha and all, untextured
  const json& plain = visualPrimitives(g, "plain");
  REQUIRE(plain.size() == 1);
  const json green = material(plain[0]);
  const json expected_green = json::array({0.1, 0.8, 0.1, 0.5});
  for (int c = 0; c < 4; ++c)
    CHECK(green["pbrMetallicRoughness"]["baseColorFactor"][c].get<double>() == Approx(expected_green[c].get<double>()));
  CHECK(green["alphaMode"] == "BLEND");
  CHECK_FALSE(green["pbrMetallicRoughness"].contains("baseColorTexture"));
  CHECK_FALSE(plain[0]["attributes"].contains("TEXCOORD_0"));
  // the texture-only URDF material on the OBJ square and on the box: one embedded image, laid on both
  int texture = -1;
  for (const char* name : {"skinned", "box"}) {
    INFO(name);
    const json& prims = visualPrimitives(g, name);
    REQUIRE(prims.size() == 1);
    const json pbr = material(prims[0])["pbrMetallicRoughness"];
    REQUIRE(pbr.contains("baseColorTexture"));
    CHECK(pbr["baseColorFactor"] == json::array({1.0, 1.0, 1.0, 1.0}));
    if (texture < 0) texture = pbr["baseColorTexture"]["index"].get<int>();
    CHECK(pbr["baseColorTexture"]["index"] == texture);
    CHECK(prims[0]["attributes"].contains("TEXCOORD_0"));
  }
  REQUIRE(g.doc["images"].size() == 1);
  const json& view = g.doc["bufferViews"][g.doc["images"][0]["bufferView"].get<std::size_t>()];
  const image::DecodedPng skin = image::decodePng(
      g.bin.substr(view["byteOffset"].get<std::size_t>(), view["byteLength"].get<std::size_t>()));
  CHECK(skin.width == 2);
  CHECK(skin.at(0, 0, 0) == 230);  // red on the left
  CHECK(skin.at(1, 0, 2) == 230);  // blue on the right
}

TEST_CASE("a logged case's glTF animates every link and free body at the logged times with the logged poses",
          "[render][gltf]") {
  tools_test::TempDir dir;
  const std::string folder = runScene(dir), out = dir.path() + "/reach.glb";
  const tools_test::CliResult r = tools_test::runCli({"gltf", folder, "--case", "reach", "-o", out});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const Glb g = readGlb(out);
  checkedRoot(g);
  const scenes::CaseTrack track = scenes::readCaseTrack(folder + "/poses.csv", "reach");
  REQUIRE(track.times.size() > 2);
  REQUIRE(g.doc["animations"].size() == 1);
  const json& animation = g.doc["animations"][0];
  CHECK(animation["name"] == "reach");
  const int crate = g.node("body/crate");
  REQUIRE(crate >= 0);
  const json& box = g.doc["meshes"][g.doc["nodes"][static_cast<std::size_t>(crate)]["mesh"].get<std::size_t>()];
  const json& green = g.doc["materials"][box["primitives"][0]["material"].get<std::size_t>()];
  CHECK(green["pbrMetallicRoughness"]["baseColorFactor"] == json::array({0.2, 0.6, 0.3, 1.0}));
  // every name the case logs (the links and body/crate) is a node with a translation and a rotation channel
  CHECK(animation["channels"].size() == 2 * track.names.size());
  for (std::size_t k = 0; k < track.names.size(); ++k) {
    const std::string& name = track.names[k];
    INFO(name);
    const int n = g.node(name);
    REQUIRE(n >= 0);
    // the still pose: the first logged one
    const robot::Pose X0 = poseOf(g.doc["nodes"][static_cast<std::size_t>(n)]);
    CHECK((X0.p - track.poses[0][k].p).norm() < 1e-12);
    int channels = 0;
    for (const json& c : animation["channels"]) {
      if (c["target"]["node"] != n) continue;
      ++channels;
      const json& sampler = animation["samplers"][c["sampler"].get<std::size_t>()];
      CHECK(sampler["interpolation"] == "LINEAR");
      const json& input = g.doc["accessors"][sampler["input"].get<std::size_t>()];
      CHECK(input.contains("min"));
      CHECK(input.contains("max"));
      const std::vector<float> t = g.floats(sampler["input"].get<int>());
      REQUIRE(t.size() == track.times.size());
      for (std::size_t s = 0; s < t.size(); ++s) CHECK(std::abs(t[s] - track.times[s]) < 1e-6);
      const std::vector<float> v = g.floats(sampler["output"].get<int>());
      if (c["target"]["path"] == "translation") {
        REQUIRE(v.size() == 3 * t.size());
        for (std::size_t s = 0; s < t.size(); ++s)
          CHECK((Eigen::Vector3d(v[3 * s], v[3 * s + 1], v[3 * s + 2]) - track.poses[s][k].p).norm() < 1e-6);
      } else {
        CHECK(c["target"]["path"] == "rotation");
        REQUIRE(v.size() == 4 * t.size());
        for (std::size_t s = 0; s < t.size(); ++s) {
          const Eigen::Quaterniond q(v[4 * s + 3], v[4 * s], v[4 * s + 1], v[4 * s + 2]);  // x, y, z, w
          const Eigen::Quaterniond logged = track.poses[s][k].quaternion();
          CHECK(1.0 - std::abs(q.dot(logged)) < 1e-6);            // the same rotation, up to the sign of q
          const double sign = q.dot(logged) < 0.0 ? -1.0 : 1.0;
          CHECK((q.coeffs() - sign * logged.coeffs()).norm() < 1e-6);
          if (s > 0) CHECK(q.dot(Eigen::Quaterniond(v[4 * s - 1], v[4 * s - 4], v[4 * s - 3], v[4 * s - 2])) >= 0.0);
        }
      }
    }
    CHECK(channels == 2);
  }
  // a case chosen by default only when the log holds one
  const tools_test::CliResult several = tools_test::runCli({"gltf", folder, "-o", dir.path() + "/x.glb"});
  CHECK(several.exit_code == 2);
  CHECK(several.err.find("--case is required") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path() + "/x.glb"));
}

TEST_CASE("the glTF files pass the Khronos glTF validator without errors", "[render][gltf]") {
  const std::string node = onPath("node");
  const std::string modules = ROBOSANDBOX_SOURCE_DIR "/tools/npm/node_modules";
  if (node.empty() || !fs::exists(modules + "/gltf-validator/package.json")) {
    WARN("skipped: node or the npm package gltf-validator is missing (bash tools/install_deps.sh --tests)");
    return;
  }
  tools_test::TempDir dir;
  const std::string folder = runScene(dir), urdf = texturedRobot(dir), looks = materialsRobot(dir);
  const std::vector<std::string> files = {dir.path() + "/arm.glb", dir.path() + "/textured.glb",
                                          dir.path() + "/reach.glb", dir.path() + "/looks.glb"};
  REQUIRE(tools_test::runCli({"gltf", "--qpos", "pi/4,-pi/6,0.5", "-o", files[0]}).exit_code == 0);
  REQUIRE(tools_test::runCli({"gltf", "--robot", urdf, "--qpos", "0.5", "-o", files[1]}).exit_code == 0);
  REQUIRE(tools_test::runCli({"gltf", folder, "--case", "reach", "-o", files[2]}).exit_code == 0);
  REQUIRE(tools_test::runCli({"gltf", "--robot", looks, "-o", files[3]}).exit_code == 0);
  std::vector<std::string> args = {ROBOSANDBOX_SOURCE_DIR "/tests/render/validate_gltf.js", modules};
  args.insert(args.end(), files.begin(), files.end());
  const tools_test::CliResult v = tools_test::runProgram(node, args);
  INFO(v.out << v.err);
  CHECK(v.exit_code == 0);
  CHECK(v.out.find(" 0 errors") != std::string::npos);
}

TEST_CASE("bad gltf arguments name the argument, exit with 2 and write nothing", "[render][gltf]") {
  tools_test::TempDir dir;
  const std::string out = dir.path() + "/bad.glb";
  const auto refused = [&](const std::vector<std::string>& args, const std::string& says) {
    INFO(says);
    const tools_test::CliResult r = tools_test::runCli(args);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(says) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  };
  refused({"gltf", "--qpos", "1,2", "-o", out}, "--qpos");
  refused({"gltf", "--qpos", "0,0,99", "-o", out}, "joint3");
  refused({"gltf", "--robot", dir.path() + "/missing.urdf", "-o", out}, "missing.urdf");
  refused({"gltf", "--case", "reach", "-o", out}, "--case");
  refused({"gltf", dir.path(), "-o", out}, "no summary.json");
  refused({"gltf", "--qpos", "0,0,0"}, "-o");
  fs::create_directories(dir.path() + "/a_folder.glb");
  const tools_test::CliResult r = tools_test::runCli({"gltf", "-o", dir.path() + "/a_folder.glb"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("a_folder.glb") != std::string::npos);
  const std::string folder = runScene(dir);
  refused({"gltf", folder, "--case", "reach", "--robot", "toy_arm", "-o", out}, "--robot");
  refused({"gltf", folder, "--case", "reach", "--qpos", "0,0,0", "-o", out}, "--qpos");
  refused({"gltf", folder, "--case", "nope", "-o", out}, "nope");
}
