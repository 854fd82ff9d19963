// Mesh visuals: file names resolved against the robot's folder as ROS resolves them, and real mesh files only.
#include <cstddef>
#include <cstdio>
#include <jpeglib.h>

#include <catch2/catch.hpp>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../tools/cli_runner.h"
#include "mesh/mesh_file.h"
#include "image/png.h"
#include "image/texture_image.h"
#include "render/render_error.h"
#include "render/renderer.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// An ASCII STL of the unit cube [-0.5, 0.5]^3 (12 facets).
std::string cubeStl() {
  const float c[8][3] = {{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {-.5f, .5f, -.5f},
                         {-.5f, -.5f, .5f},  {.5f, -.5f, .5f},  {.5f, .5f, .5f},  {-.5f, .5f, .5f}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  std::string s = "solid cube\n";
  for (const auto& t : f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k)
      s += "   vertex " + std::to_string(c[t[k]][0]) + " " + std::to_string(c[t[k]][1]) + " " +
           std::to_string(c[t[k]][2]) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

// A Wavefront OBJ of a tetrahedron with a mtllib line that must not be followed.
std::string tetraObj() {
  return "mtllib ../../../etc/nothing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
         "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
}

robot::Model meshModel(const std::string& filename, const Eigen::Vector3d& scale) {
  robot::ModelDef def;
  def.name = "meshy";
  robot::LinkDef link;
  link.name = "body";
  robot::Shape s;
  s.geometry.type = robot::GeometryType::Mesh;
  s.geometry.mesh_filename = filename;
  s.geometry.mesh_scale = scale;
  s.X_LG = robot::Pose::translation({0, 0, 0.5});
  link.visuals.push_back(s);
  def.links.push_back(link);
  return robot::Model::create(def);
}

// A robot folder laid out as a ROS package: PKG/urdf (the URDF's folder) and PKG/meshes.
struct RobotFolder {
  tools_test::TempDir tmp;
  std::string pkg, urdf_dir;
  RobotFolder() {
    pkg = tmp.path() + "/my_robot";
    urdf_dir = pkg + "/urdf";
    fs::create_directories(urdf_dir + "/meshes");
    fs::create_directories(pkg + "/meshes");
    std::ofstream(pkg + "/meshes/cube.stl") << cubeStl();
    std::ofstream(urdf_dir + "/meshes/tetra.obj") << tetraObj();
    std::ofstream(urdf_dir + "/meshes/garbage.stl") << "this is not a mesh at all\n";
    std::ofstream(urdf_dir + "/meshes/notes.txt") << "v 0 0 0\n";
    std::ofstream(tmp.path() + "/outside.stl") << cubeStl();
  }
};

}  // namespace

TEST_CASE("mesh file names resolve against the robot's folder: package://, relative, file:// and absolute",
          "[render]") {
  RobotFolder r;
  const std::string cube = fs::canonical(r.pkg + "/meshes/cube.stl").string();
  const std::string tetra = fs::canonical(r.urdf_dir + "/meshes/tetra.obj").string();
  CHECK(mesh::resolveMeshPath("package://my_robot/meshes/cube.stl", r.urdf_dir) == cube);
  CHECK(mesh::resolveMeshPath("meshes/tetra.obj", r.urdf_dir) == tetra);
  CHECK(mesh::resolveMeshPath("./meshes/../meshes/tetra.obj", r.urdf_dir) == tetra);
  CHECK(mesh::resolveMeshPath("file://" + tetra, r.urdf_dir) == tetra);
  CHECK(mesh::resolveMeshPath(tetra, r.urdf_dir) == tetra);
  // a package the folder is not part of: looked for inside the URDF's folder
  CHECK(mesh::resolveMeshPath("package://other/meshes/tetra.obj", r.urdf_dir) == tetra);
}

TEST_CASE("mesh paths outside the robot's folder are read as ROS reads them, and a missing one names where it was "
          "looked for", "[render]") {
  RobotFolder r;
  const std::string outside = fs::canonical(r.tmp.path() + "/outside.stl").string();
  CHECK(mesh::resolveMeshPath("../../outside.stl", r.urdf_dir) == outside);
  CHECK(mesh::resolveMeshPath(r.tmp.path() + "/outside.stl", r.urdf_dir) == outside);
  // but a package's name stays inside it
  CHECK_THROWS_WITH(mesh::resolveMeshPath("package://my_robot/../outside.stl", r.urdf_dir),
                    Contains("climbs out of package 'my_robot'"));
  fs::create_symlink(r.tmp.path() + "/outside.stl", r.urdf_dir + "/meshes/link.stl");
  CHECK(mesh::resolveMeshPath("meshes/link.stl", r.urdf_dir) == outside);
  const std::string missing = fs::weakly_canonical(r.urdf_dir + "/meshes/missing.stl").string();
  CHECK_THROWS_WITH(mesh::resolveMeshPath("meshes/missing.stl", r.urdf_dir),
                    "mesh \"meshes/missing.stl\": no such file (looked in " + missing + ")");
  CHECK_THROWS_WITH(mesh::resolveMeshPath("meshes/tetra.obj", ""), Contains("no folder to resolve it against"));
}

TEST_CASE("a file that is not a mesh is an error naming it, not a silent empty shape", "[render]") {
  RobotFolder r;
  CHECK_THROWS_WITH(mesh::loadMeshFile(r.urdf_dir + "/meshes/garbage.stl"), Contains("garbage.stl"));
  CHECK_THROWS_WITH(mesh::loadMeshFile(r.urdf_dir + "/meshes/notes.txt"), Contains("expected an .stl, .obj"));
  render::RenderOptions options;
  options.robot_folder = r.urdf_dir;
  CHECK_THROWS_WITH(render::Renderer(meshModel("meshes/garbage.stl", Eigen::Vector3d::Ones()), options),
                    Contains("garbage.stl"));
}

TEST_CASE("STL and OBJ meshes load scaled per axis and are drawn with their link's label", "[render]") {
  RobotFolder r;
  const render::TriangleMesh cube =
      mesh::loadMeshFile(mesh::resolveMeshPath("package://my_robot/meshes/cube.stl", r.urdf_dir), {2, 1, 0.5});
  CHECK(cube.triangleCount() == 12);
  for (const Eigen::Vector3f& p : cube.positions) CHECK(p.cwiseAbs().isApprox(Eigen::Vector3f(1.0f, 0.5f, 0.25f)));
  const render::TriangleMesh tetra = mesh::loadMeshFile(r.urdf_dir + "/meshes/tetra.obj");
  CHECK(tetra.triangleCount() == 4);

  render::RenderOptions options;
  options.robot_folder = r.urdf_dir;
  for (const char* name : {"package://my_robot/meshes/cube.stl", "meshes/tetra.obj"}) {
    const robot::Model model = meshModel(name, {0.8, 0.8, 0.8});
    render::Renderer renderer(model, options);
    render::CameraDef def;
    def.position = {3, 0.3, 0.7};  // the tetrahedron's corner at the origin, the cube's centre at z = 0.5
    def.look_at = {0.1, 0.1, 0.55};
    const render::Frame f = renderer.render({robot::Pose::identity()}, render::Camera::create(def), {true, false, true});
    INFO(name);
    CHECK(f.labels.at(320, 240) == 1);
    CHECK(f.labels.at(5, 5) == 0);
    const std::uint8_t* c = f.colour.at(320, 240);
    CHECK(c[0] + c[1] + c[2] > 60);  // lit, not black
  }
}


TEST_CASE("a Collada mesh is read one part per material with its diffuse colour, an STL with none", "[render]") {
  RobotFolder r;
  std::ofstream(r.urdf_dir + "/meshes/two.dae") << kTwoMaterialDae;
  const auto parts = mesh::loadMeshParts(r.urdf_dir + "/meshes/two.dae");
  REQUIRE(parts.size() == 2);
  REQUIRE(parts[0].diffuse.has_value());
  REQUIRE(parts[1].diffuse.has_value());
  const bool red_first = parts[0].diffuse->x() > parts[1].diffuse->x();  // in assimp's order of materials
  CHECK(parts[red_first ? 0 : 1].diffuse->isApprox(Eigen::Vector3d(0.9, 0.1, 0.1), 1e-6));
  CHECK(parts[red_first ? 1 : 0].diffuse->isApprox(Eigen::Vector3d(0.1, 0.1, 0.9), 1e-6));
  CHECK(parts[0].mesh.triangleCount() == 2);
  CHECK(mesh::loadMeshFile(r.urdf_dir + "/meshes/two.dae").triangleCount() == 4);
  const auto stl = mesh::loadMeshParts(r.pkg + "/meshes/cube.stl");
  REQUIRE(stl.size() == 1);
  CHECK_FALSE(stl[0].diffuse.has_value());
}

namespace {

// a 2 m x 2 m square in z = 0 with texture coordinates, its material in quad.mtl naming `image`
void writeTexturedQuad(const std::string& dir, const std::string& image) {
  std::ofstream(dir + "/quad.obj") << "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl skin\n"
                                      "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
  std::ofstream(dir + "/quad.mtl") << "newmtl skin\nKd 0.5 0.5 0.5\nmap_Kd " << image << "\n";
}

// a 16 x 16 JPEG of one green
std::string greenJpeg() {
  jpeg_compress_struct info{};
  jpeg_error_mgr err{};
  info.err = jpeg_std_error(&err);
  jpeg_create_compress(&info);
  unsigned char* out = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&info, &out, &size);
  info.image_width = 16;
  info.image_height = 16;
  info.input_components = 3;
  info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_start_compress(&info, TRUE);
  std::vector<unsigned char> row(16 * 3);
  for (int x = 0; x < 16; ++x) row[3 * x] = 20, row[3 * x + 1] = 210, row[3 * x + 2] = 20;
  while (info.next_scanline < 16) {
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&info, &r, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  std::string bytes(reinterpret_cast<char*>(out), size);
  std::free(out);
  return bytes;
}

// pixels whose red, green or blue channel clearly dominates, in an RGB PNG
std::array<int, 3> dominant(const image::DecodedPng& png) {
  std::array<int, 3> n{0, 0, 0};
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x)
      for (int c = 0; c < 3; ++c)
        n[c] += png.at(x, y, c) > 150 && png.at(x, y, (c + 1) % 3) < 90 && png.at(x, y, (c + 2) % 3) < 90;
  return n;
}

}  // namespace

TEST_CASE("an OBJ's .mtl texture is read from the mesh's folder with its coordinates, PNG or JPEG", "[render]") {
  RobotFolder r;
  const std::string dir = r.urdf_dir + "/meshes";
  std::ofstream(dir + "/skin.png", std::ios::binary) << redBluePng();
  writeTexturedQuad(dir, "skin.png");
  const auto parts = mesh::loadMeshParts(dir + "/quad.obj");
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].texture == fs::canonical(dir + "/skin.png").string());
  CHECK(parts[0].mesh.uvs.size() == parts[0].mesh.positions.size());
  // a texture outside the mesh's folder is not read
  writeTexturedQuad(dir, "../../../outside.png");
  std::ofstream(r.tmp.path() + "/outside.png", std::ios::binary) << redBluePng();
  CHECK(mesh::loadMeshParts(dir + "/quad.obj")[0].texture.empty());
  // its coordinates stay, for a URDF material's texture
  CHECK(mesh::loadMeshParts(dir + "/quad.obj")[0].mesh.uvs.size() == 4);
  std::ofstream(dir + "/skin.jpg", std::ios::binary) << greenJpeg();
  const render::RgbImage green = image::readTextureImage(dir + "/skin.jpg");
  CHECK(green.width == 16);
  CHECK(std::abs(int(green.pixels[1]) - 210) < 8);
  std::ofstream(dir + "/bad.png", std::ios::binary) << "not an image";
  CHECK_THROWS_WITH(image::readTextureImage(dir + "/bad.png"), Contains("not a PNG or JPEG image"));
}

TEST_CASE("render draws a textured mesh in its texture's colours", "[render][cli]") {
  RobotFolder r;
  const std::string dir = r.urdf_dir + "/meshes";
  const std::string urdf = r.urdf_dir + "/quad.urdf";
  std::ofstream(urdf) << "<robot name=\"quad\"><link name=\"a\"><visual><origin xyz=\"0 0 0.5\"/><geometry>"
                         "<mesh filename=\"meshes/quad.obj\"/></geometry></visual></link></robot>\n";
  const auto draw = [&] {
    const std::string out = r.tmp.path() + "/quad.png";
    const auto res = tools_test::runCli({"render", "--robot", urdf, "--out", out, "--camera-position", "0,0,4",
                                         "--look-at", "0,0.01,0.5", "--no-shadows"});
    INFO(res.err);
    REQUIRE(res.exit_code == 0);
    return dominant(image::decodePng(tools_test::readFile(out)));
  };
  std::ofstream(dir + "/skin.png", std::ios::binary) << redBluePng();
  writeTexturedQuad(dir, "skin.png");
  const auto rb = draw();
  CHECK(rb[0] > 20000);
  CHECK(rb[2] > 20000);
  CHECK(rb[1] == 0);
  std::ofstream(dir + "/skin.jpg", std::ios::binary) << greenJpeg();
  writeTexturedQuad(dir, "skin.jpg");
  const auto g = draw();
  CHECK(g[1] > 50000);
  CHECK(g[0] == 0);
}

namespace {

// A 2 x 2 image: red, green on top; blue, white below.
render::RgbImage fourColours() {
  render::RgbImage img;
  img.resize(2, 2);
  img.pixels = {230, 20, 20, 20, 230, 20, 20, 20, 230, 240, 240, 240};
  return img;
}

// A binary glTF (.glb) of writeTexturedQuad's square (2 m x 2 m in z = 0, normal +z, the image's left edge at
// x = -1 and its top at y = 1), whose material's base colour texture is the image `bytes` of type `mime`, held
// in the file's own buffer as a bufferView.
std::string texturedQuadGlb(const std::string& bytes, const std::string& mime = "image/png") {
  std::string bin;
  const auto put = [&bin](const auto& value) { bin.append(reinterpret_cast<const char*>(&value), sizeof value); };
  for (float f : {-1.f, -1.f, 0.f, 1.f, -1.f, 0.f, 1.f, 1.f, 0.f, -1.f, 1.f, 0.f}) put(f);  // positions: 0 to 48
  for (int v = 0; v < 4; ++v)
    for (float f : {0.f, 0.f, 1.f}) put(f);  // normals: 48 to 96
  for (float f : {0.f, 1.f, 1.f, 1.f, 1.f, 0.f, 0.f, 0.f}) put(f);  // uvs, v down the image: 96 to 128
  for (std::uint16_t i : {0, 1, 2, 0, 2, 3}) put(i);                 // indices: 128 to 140
  const std::size_t image_at = bin.size();
  bin += bytes;
  while (bin.size() % 4) bin += '\0';
  std::string json =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3,"material":0}]}],)"
      R"("materials":[{"name":"skin","pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
      R"("textures":[{"source":0}],"images":[{"bufferView":4,"mimeType":")" + mime + R"("}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},)"
      R"({"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},)"
      R"({"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},)"
      R"({"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},)"
      R"({"buffer":0,"byteOffset":96,"byteLength":32},{"buffer":0,"byteOffset":128,"byteLength":12},)"
      R"({"buffer":0,"byteOffset":)" + std::to_string(image_at) + R"(,"byteLength":)" + std::to_string(bytes.size()) +
      R"(}],"buffers":[{"byteLength":)" + std::to_string(bin.size()) + "}]}";
  while (json.size() % 4) json += ' ';
  std::string glb = "glTF";
  const auto word = [&glb](std::uint32_t w) { glb.append(reinterpret_cast<const char*>(&w), 4); };
  word(2);
  word(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  word(static_cast<std::uint32_t>(json.size()));
  glb += "JSON" + json;
  word(static_cast<std::uint32_t>(bin.size()));
  glb += std::string("BIN\0", 4) + bin;
  return glb;
}

}  // namespace

TEST_CASE("a glTF binary's embedded PNG texture is read with its mesh, decoded to its pixels", "[render]") {
  RobotFolder r;
  const std::string dir = r.urdf_dir + "/meshes";
  std::ofstream(dir + "/quad.glb", std::ios::binary) << texturedQuadGlb(image::encodePng(fourColours()));
  const auto parts = mesh::loadMeshParts(dir + "/quad.glb");
  REQUIRE(parts.size() == 1);
  const mesh::MeshPart& part = parts[0];
  CHECK(part.texture == fs::canonical(dir + "/quad.glb").string() + "*0");
  REQUIRE(part.texture_pixels);
  CHECK(part.texture_pixels->width == 2);
  CHECK(part.texture_pixels->height == 2);
  CHECK(part.texture_pixels->pixels == fourColours().pixels);
  CHECK(part.mesh.triangleCount() == 2);
  // coordinates as an OBJ's: (0, 0) at the image's bottom left
  REQUIRE(part.mesh.uvs.size() == part.mesh.positions.size());
  for (size_t v = 0; v < part.mesh.positions.size(); ++v) {
    const Eigen::Vector3f& p = part.mesh.positions[v];
    CHECK(part.mesh.uvs[v].isApprox(Eigen::Vector2f((p.x() + 1) / 2, (p.y() + 1) / 2)));
  }
  CHECK(mesh::loadMeshFile(dir + "/quad.glb").triangleCount() == 2);
  // an embedded image of another format leaves the part untextured, as an image file of another format does
  std::ofstream(dir + "/other.glb", std::ios::binary) << texturedQuadGlb("GIF89a and more", "image/gif");
  const auto other = mesh::loadMeshParts(dir + "/other.glb");
  REQUIRE(other.size() == 1);
  CHECK(other[0].texture.empty());
  CHECK_FALSE(other[0].texture_pixels);
  CHECK(other[0].mesh.uvs.size() == 4);  // its coordinates kept, for a URDF material's texture
  // a PNG that does not decode is an error naming it
  std::string broken = image::encodePng(fourColours());
  broken.resize(20);
  std::ofstream(dir + "/broken.glb", std::ios::binary) << texturedQuadGlb(broken);
  CHECK_THROWS_WITH(mesh::loadMeshParts(dir + "/broken.glb"), Contains("texture *0 embedded in " + dir + "/broken.glb"));
  CHECK(mesh::loadMeshFile(dir + "/broken.glb").triangleCount() == 2);  // which reads no texture
}

TEST_CASE("render draws a glTF binary's embedded texture as it draws the same image from a file", "[render][cli]") {
  RobotFolder r;
  const std::string dir = r.urdf_dir + "/meshes";
  const auto draw = [&](const std::string& mesh) {
    const std::string urdf = r.urdf_dir + "/quad.urdf";
    std::ofstream(urdf) << "<robot name=\"quad\"><link name=\"a\"><visual><origin xyz=\"0 0 0.5\"/><geometry>"
                           "<mesh filename=\"meshes/" + mesh + "\"/></geometry></visual></link></robot>\n";
    const std::string out = r.tmp.path() + "/quad.png";
    const auto res = tools_test::runCli({"render", "--robot", urdf, "--out", out, "--camera-position", "0,0,4",
                                         "--look-at", "0,0.01,0.5", "--no-shadows"});
    INFO(res.err);
    REQUIRE(res.exit_code == 0);
    return image::decodePng(tools_test::readFile(out));
  };
  std::ofstream(dir + "/quad.glb", std::ios::binary) << texturedQuadGlb(redBluePng());
  const image::DecodedPng glb = draw("quad.glb");
  const auto rb = dominant(glb);
  CHECK(rb[0] > 20000);
  CHECK(rb[2] > 20000);
  CHECK(rb[1] == 0);
  // the OBJ square with the image as a file: the same picture, red and blue on the same sides
  std::ofstream(dir + "/skin.png", std::ios::binary) << redBluePng();
  writeTexturedQuad(dir, "skin.png");
  const image::DecodedPng obj = draw("quad.obj");
  REQUIRE(obj.width == glb.width);
  REQUIRE(obj.height == glb.height);
  int differ = 0;
  for (int y = 0; y < obj.height; ++y)
    for (int x = 0; x < obj.width; ++x)
      for (int c = 0; c < 3; ++c) differ += std::abs(int(obj.at(x, y, c)) - int(glb.at(x, y, c))) > 8;
  CHECK(differ < obj.width * obj.height / 200);
}
