// Visuals drawn as RViz draws them: a mesh's own materials and textures win over the URDF <material>, whose
// colour and texture stand in for the parts without any; primitives take the URDF's texture or colour.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>

#include "../tools/cli_runner.h"
#include "image/png.h"
#include "render/visual_look.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

const char* kGreen = "<material name=\"green\"><color rgba=\"0.1 0.8 0.1 1\"/></material>";

// a robot folder with the two-material square (two.dae), the square without material (plain.obj), the same
// square as an STL (square.stl, no texture coordinates) and the red and blue image (skin.png) in meshes/
struct LookFolder {
  tools_test::TempDir tmp;
  std::string dir = tmp.path() + "/robot";
  LookFolder() {
    fs::create_directories(dir + "/meshes");
    std::ofstream(dir + "/meshes/two.dae") << kTwoMaterialDae;
    std::ofstream(dir + "/meshes/plain.obj") << kPlainQuadObj;
    std::ofstream(dir + "/meshes/square.stl") << "solid c\n facet normal 0 0 1\n  outer loop\n   vertex -1 -1 0\n"
                                                "   vertex 1 -1 0\n   vertex 1 1 0\n  endloop\n endfacet\n"
                                                " facet normal 0 0 1\n  outer loop\n   vertex -1 -1 0\n"
                                                "   vertex 1 1 0\n   vertex -1 1 0\n  endloop\n endfacet\nendsolid c\n";
    std::ofstream(dir + "/meshes/skin.png", std::ios::binary) << redBluePng();
  }
  // a one-link robot: `left` at x = -1.1 and `right` at x = 1.1 (visuals' <geometry> and <material>), z = 0.5
  std::string robot(const std::string& left, const std::string& right) const {
    return tmp.write("robot/look.urdf", "<robot name=\"look\"><link name=\"a\"><visual><origin xyz=\"-1.1 0 0.5\"/>" +
                                            left + "</visual><visual><origin xyz=\"1.1 0 0.5\"/>" + right +
                                            "</visual></link></robot>\n");
  }
  // `render` of the robot from above, the left visual in the image's left half: the exit code, stderr, the image
  tools_test::CliResult render(const std::string& urdf, image::DecodedPng* png) const {
    const std::string out = tmp.path() + "/look.png";
    fs::remove(out);
    const tools_test::CliResult r =
        tools_test::runCli({"render", "--robot", urdf, "--out", out, "--camera-position", "0,0,5.5", "--look-at",
                            "0,0.01,0.5", "--no-shadows", "--ground", "none"});
    if (r.exit_code == 0 && png) *png = image::decodePng(tools_test::readFile(out));
    return r;
  }
};

std::string meshGeometry(const std::string& file) { return "<geometry><mesh filename=\"meshes/" + file + "\"/></geometry>"; }

// pixels of the image's left or right half whose red, green or blue channel clearly dominates
std::array<int, 3> dominant(const image::DecodedPng& png, bool right_half) {
  std::array<int, 3> n{0, 0, 0};
  for (int y = 0; y < png.height; ++y)
    for (int x = right_half ? png.width / 2 : 0; x < (right_half ? png.width : png.width / 2); ++x)
      for (int c = 0; c < 3; ++c)
        n[c] += png.at(x, y, c) > 150 && png.at(x, y, (c + 1) % 3) < 90 && png.at(x, y, (c + 2) % 3) < 90;
  return n;
}

robot::Shape meshVisual() {
  robot::Shape s;
  s.geometry.type = robot::GeometryType::Mesh;
  return s;
}

}  // namespace

TEST_CASE("a mesh part's own colour or texture wins over the URDF material, which colours the parts without one",
          "[render]") {
  const Eigen::Vector4d fallback(0.3, 0.3, 0.3, 1.0);
  robot::Shape visual = meshVisual();
  visual.rgba = Eigen::Vector4d(0.1, 0.8, 0.1, 0.5);
  mesh::MeshPart coloured;
  coloured.diffuse = Eigen::Vector3d(0.9, 0.1, 0.1);
  coloured.mesh.uvs.assign(3, Eigen::Vector2f::Zero());
  mesh::MeshPart textured;
  textured.texture = "/m/own.png";
  textured.mesh.uvs.assign(3, Eigen::Vector2f::Zero());
  mesh::MeshPart bare, bare_with_uvs;
  bare_with_uvs.mesh.uvs.assign(3, Eigen::Vector2f::Zero());
  for (const std::string urdf_texture : {"", "/r/urdf.png"}) {
    INFO("URDF texture '" << urdf_texture << "'");
    const render::PartLook own = render::meshPartLook(coloured, visual, urdf_texture, fallback);
    CHECK(own.rgba.isApprox(Eigen::Vector4d(0.9, 0.1, 0.1, 1.0)));  // the mesh's colour, opaque
    CHECK(own.texture.empty());
    CHECK(render::meshPartLook(textured, visual, urdf_texture, fallback).texture == "/m/own.png");
    const render::PartLook urdf = render::meshPartLook(bare, visual, urdf_texture, fallback);
    CHECK(urdf.rgba.isApprox(*visual.rgba));  // no coordinates to lay a texture on: the URDF colour
    CHECK(urdf.texture.empty());
  }
  CHECK(render::meshPartLook(bare_with_uvs, visual, "/r/urdf.png", fallback).texture == "/r/urdf.png");
  CHECK(render::meshPartLook(bare_with_uvs, visual, "", fallback).rgba.isApprox(*visual.rgba));
  visual.rgba.reset();
  CHECK(render::meshPartLook(bare, visual, "", fallback).rgba.isApprox(fallback));
  CHECK(render::primitiveLook(visual, "", fallback).rgba.isApprox(fallback));
  CHECK(render::primitiveLook(visual, "/r/urdf.png", fallback).texture == "/r/urdf.png");
}

TEST_CASE("a URDF material texture is used when it names a PNG or JPEG file, else the visual keeps its colour",
          "[render]") {
  LookFolder f;
  robot::Shape visual = meshVisual();
  visual.texture_filename = "meshes/skin.png";  // a model built in code: resolved against the robot's folder
  CHECK(fs::equivalent(render::urdfTextureFile(visual, f.dir), f.dir + "/meshes/skin.png"));
  visual.texture_path = "/loaded/skin.JPG";  // as the loader resolved it
  CHECK(render::urdfTextureFile(visual, f.dir) == "/loaded/skin.JPG");
  visual.texture_path = "/loaded/skin.tga";
  CHECK(render::urdfTextureFile(visual, f.dir).empty());
  visual.texture_path.clear();
  visual.texture_filename = "meshes/missing.png";
  CHECK(render::urdfTextureFile(visual, f.dir).empty());
}

TEST_CASE("render draws a Collada mesh in its own materials' colours under a different URDF colour, which colours "
          "a mesh without materials", "[render][cli]") {
  LookFolder f;
  image::DecodedPng png;
  const tools_test::CliResult r = f.render(f.robot(meshGeometry("two.dae") + kGreen, meshGeometry("plain.obj") + kGreen), &png);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::array<int, 3> left = dominant(png, false), right = dominant(png, true);
  CHECK(left[0] > 10000);  // the square's red half
  CHECK(left[2] > 10000);  // and its blue half
  CHECK(left[1] == 0);     // not the URDF's green
  CHECK(right[1] > 20000);  // the OBJ without .mtl: the URDF's green
  CHECK(right[0] == 0);
  CHECK(right[2] == 0);
  // a URDF colour on an STL, which has no materials, colours it too
  const tools_test::CliResult stl = f.render(f.robot(meshGeometry("two.dae"), meshGeometry("square.stl") + kGreen), &png);
  REQUIRE(stl.exit_code == 0);
  CHECK(dominant(png, true)[1] > 20000);
  CHECK(dominant(png, false)[0] > 10000);
}

TEST_CASE("render draws a URDF texture-only material on a mesh with texture coordinates and on a box",
          "[render][cli]") {
  LookFolder f;
  const std::string skin = "<material name=\"skin\"><texture filename=\"meshes/skin.png\"/></material>";
  image::DecodedPng png;
  // without the texture: the link's palette colour (orange), neither red nor blue
  REQUIRE(f.render(f.robot(meshGeometry("plain.obj"), "<geometry><box size=\"2 2 0.01\"/></geometry>"), &png).exit_code == 0);
  for (bool right : {false, true}) {
    CHECK(dominant(png, right)[0] == 0);
    CHECK(dominant(png, right)[2] == 0);
  }
  const tools_test::CliResult r =
      f.render(f.robot(meshGeometry("plain.obj") + skin, "<geometry><box size=\"2 2 0.01\"/></geometry>" + skin), &png);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (bool right : {false, true}) {
    INFO((right ? "the box" : "the OBJ"));
    const std::array<int, 3> n = dominant(png, right);
    CHECK(n[0] > 8000);  // the image's red half
    CHECK(n[2] > 8000);  // and its blue half
    CHECK(n[1] == 0);
  }
  // a mesh's own colours stay under a URDF texture; an STL without texture coordinates takes the URDF colour
  const std::string green_skin = "<material name=\"gs\"><color rgba=\"0.1 0.8 0.1 1\"/>"
                                 "<texture filename=\"meshes/skin.png\"/></material>";
  REQUIRE(f.render(f.robot(meshGeometry("two.dae") + skin, meshGeometry("square.stl") + green_skin), &png).exit_code == 0);
  CHECK(dominant(png, false)[0] > 10000);
  CHECK(dominant(png, false)[2] > 10000);
  CHECK(dominant(png, true)[1] > 20000);
  CHECK(dominant(png, true)[0] == 0);
}

TEST_CASE("a URDF texture that is not a readable image is an error naming it, as a mesh's own texture is",
          "[render][cli]") {
  LookFolder f;
  std::ofstream(f.dir + "/meshes/bad.png") << "not an image\n";
  const std::string bad = "<material name=\"bad\"><texture filename=\"meshes/bad.png\"/></material>";
  const tools_test::CliResult r = f.render(f.robot(meshGeometry("plain.obj") + bad, meshGeometry("square.stl")), nullptr);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("texture ") && Contains("/meshes/bad.png: not a PNG or JPEG image"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(f.tmp.path() + "/look.png"));
  // an image of another format is not drawn: the visual keeps its colour
  std::ofstream(f.dir + "/meshes/skin.tga") << "TGA\n";
  const std::string tga = "<material name=\"tga\"><color rgba=\"0.1 0.8 0.1 1\"/>"
                          "<texture filename=\"meshes/skin.tga\"/></material>";
  image::DecodedPng png;
  REQUIRE(f.render(f.robot(meshGeometry("two.dae"), meshGeometry("plain.obj") + tga), &png).exit_code == 0);
  CHECK(dominant(png, true)[1] > 20000);
}
