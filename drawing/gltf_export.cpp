#include "drawing/gltf_export.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>
#include <nlohmann/json.hpp>

#include "image/png.h"
#include "io/atomic_file.h"
#include "mesh/mesh_file.h"
#include "render/primitive_mesh.h"
#include "render/render_error.h"
#include "image/texture_image.h"
#include "render/visual_look.h"

namespace drawing {
namespace {

using nlohmann::json;

// glTF's constants
constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr std::uint32_t kGlbMagic = 0x46546C67, kChunkJson = 0x4E4F534A, kChunkBin = 0x004E4942;

// glTF quaternions are (x, y, z, w), Eigen's coeffs() order; robosandbox prints (w, x, y, z)
json quaternionXyzw(const Eigen::Quaterniond& q) { return json::array({q.x(), q.y(), q.z(), q.w()}); }

json translationOf(const robot::Pose& X) { return json::array({X.p.x(), X.p.y(), X.p.z()}); }

// a node's translation and rotation (no scale: every pose is rigid); the identity as no fields at all
void setTransform(json& node, const robot::Pose& X) {
  if (!X.p.isZero(0.0)) node["translation"] = translationOf(X);
  const Eigen::Quaterniond q = X.quaternion();
  if (q.w() != 1.0) node["rotation"] = quaternionXyzw(q);
}

class GlbBuilder {
 public:
  json doc = json::object();
  std::string bin;

  GlbBuilder() {
    doc["asset"] = {{"version", "2.0"}, {"generator", "robosandbox gltf"}};
    for (const char* k : {"nodes", "meshes", "materials", "accessors", "bufferViews"}) doc[k] = json::array();
  }

  // appends `bytes` (4-byte aligned) as a buffer view; returns its index
  int view(const void* data, std::size_t bytes, int target) {
    while (bin.size() % 4) bin.push_back('\0');
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    bin.append(static_cast<const char*>(data), bytes);
    doc["bufferViews"].push_back(v);
    return static_cast<int>(doc["bufferViews"].size()) - 1;
  }

  int accessor(json a) {
    doc["accessors"].push_back(std::move(a));
    return static_cast<int>(doc["accessors"].size()) - 1;
  }

  // floats of `n` components per element: VEC2, VEC3, VEC4 or SCALAR, with min and max when asked
  int floats(const std::vector<float>& v, int n, int target, bool bounds) {
    static const char* kTypes[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    json a = {{"bufferView", view(v.data(), v.size() * sizeof(float), target)},
              {"componentType", kFloat},
              {"count", v.size() / static_cast<std::size_t>(n)},
              {"type", kTypes[n]}};
    if (bounds) {
      std::vector<float> lo(static_cast<std::size_t>(n), std::numeric_limits<float>::infinity());
      std::vector<float> hi(static_cast<std::size_t>(n), -std::numeric_limits<float>::infinity());
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(n);
        lo[c] = std::min(lo[c], v[i]);
        hi[c] = std::max(hi[c], v[i]);
      }
      a["min"] = lo;
      a["max"] = hi;
    }
    return accessor(std::move(a));
  }

  // a triangle primitive of `mesh` with a material of colour `rgba` and texture `texture` (-1: none), seen from
  // both sides when the mesh is not closed (as the renderer culls no faces of such a mesh)
  json primitive(const render::TriangleMesh& mesh, const Eigen::Vector4d& rgba, int texture) {
    const int material = this->material(rgba, texture, !mesh.closed);
    std::vector<float> positions, normals, uvs;
    positions.reserve(mesh.positions.size() * 3);
    normals.reserve(mesh.normals.size() * 3);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const Eigen::Vector3f& p = mesh.positions[i];
      positions.insert(positions.end(), {p.x(), p.y(), p.z()});
      Eigen::Vector3f n = i < mesh.normals.size() ? mesh.normals[i] : Eigen::Vector3f::Zero();
      n = n.norm() > 1e-12f ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::UnitZ();
      normals.insert(normals.end(), {n.x(), n.y(), n.z()});
    }
    json attributes = {{"POSITION", floats(positions, 3, kArrayBuffer, true)},
                       {"NORMAL", floats(normals, 3, kArrayBuffer, false)}};
    if (!mesh.uvs.empty()) {
      // glTF's texture coordinates start at the image's top left corner, the renderer's at its bottom left
      for (const Eigen::Vector2f& t : mesh.uvs) uvs.insert(uvs.end(), {t.x(), 1.0f - t.y()});
      attributes["TEXCOORD_0"] = floats(uvs, 2, kArrayBuffer, false);
    }
    const int indices = accessor({{"bufferView", view(mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t),
                                                      kElementArrayBuffer)},
                                  {"componentType", kUnsignedInt},
                                  {"count", mesh.indices.size()},
                                  {"type", "SCALAR"}});
    return {{"attributes", attributes}, {"indices", indices}, {"material", material}, {"mode", 4}};
  }

  // a material of colour `rgba` (and texture `texture` >= 0), shared by every primitive of the same look
  int material(const Eigen::Vector4d& rgba, int texture, bool double_sided) {
    const auto key = std::make_tuple(std::vector<double>(rgba.data(), rgba.data() + 4), texture, double_sided);
    const auto it = materials_.find(key);
    if (it != materials_.end()) return it->second;
    json pbr = {{"baseColorFactor", std::get<0>(key)}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}};
    if (texture >= 0) pbr["baseColorTexture"] = {{"index", texture}};
    json m = {{"pbrMetallicRoughness", pbr}};
    if (rgba[3] < 1.0) m["alphaMode"] = "BLEND";
    if (double_sided) m["doubleSided"] = true;
    doc["materials"].push_back(m);
    const int index = static_cast<int>(doc["materials"].size()) - 1;
    materials_.emplace(key, index);
    return index;
  }

  // the texture of a part's look (an image file or one the mesh file embeds), embedded as PNG; once per image
  int texture(const render::PartLook& look) {
    const auto it = textures_.find(look.texture);
    if (it != textures_.end()) return it->second;
    const std::string png = image::encodePng(look.texture_pixels ? *look.texture_pixels
                                                                 : image::readTextureImage(look.texture));
    if (!doc.contains("images")) doc["images"] = doc["textures"] = doc["samplers"] = json::array();
    if (doc["samplers"].empty())
      doc["samplers"].push_back({{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}});
    doc["images"].push_back({{"bufferView", view(png.data(), png.size(), 0)}, {"mimeType", "image/png"}});
    doc["textures"].push_back({{"sampler", 0}, {"source", doc["images"].size() - 1}});
    const int index = static_cast<int>(doc["textures"].size()) - 1;
    textures_.emplace(look.texture, index);
    return index;
  }

  int mesh(json primitives, const std::string& name) {
    doc["meshes"].push_back({{"name", name}, {"primitives", std::move(primitives)}});
    return static_cast<int>(doc["meshes"].size()) - 1;
  }

  int node(json n) {
    doc["nodes"].push_back(std::move(n));
    return static_cast<int>(doc["nodes"].size()) - 1;
  }

  // the file but for the binary chunk's bytes (`bin`, which follow it): the header, the JSON chunk and the
  // binary chunk's header, so that the buffer is never copied into a second string
  std::string glbHead() {
    if (!bin.empty()) {
      while (bin.size() % 4) bin.push_back('\0');
      doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
    } else {
      doc.erase("bufferViews");
      doc.erase("accessors");
    }
    for (const char* k : {"meshes", "materials"})
      if (doc[k].empty()) doc.erase(k);
    std::string text = doc.dump();
    while (text.size() % 4) text.push_back(' ');
    std::string out;
    const auto u32 = [&out](std::uint32_t v) {
      char b[4];
      std::memcpy(b, &v, 4);  // glb is little-endian, as every target of this project
      out.append(b, 4);
    };
    const std::size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
    if (total > std::numeric_limits<std::uint32_t>::max())
      throw render::RenderError("glTF: the file would be " + std::to_string(total) + " bytes, over the 4 GiB of .glb");
    out.reserve(12 + 8 + text.size() + 8);
    u32(kGlbMagic);
    u32(2);
    u32(static_cast<std::uint32_t>(total));
    u32(static_cast<std::uint32_t>(text.size()));
    u32(kChunkJson);
    out += text;
    if (!bin.empty()) {
      u32(static_cast<std::uint32_t>(bin.size()));
      u32(kChunkBin);
    }
    return out;
  }

 private:
  std::map<std::tuple<std::vector<double>, int, bool>, int> materials_;
  std::map<std::string, int> textures_;
};

// the primitives of one visual, drawn as the renderer draws it (render/visual_look.h): a mesh's parts in their own
// materials' colours and textures, the URDF's texture or colour (rgba) for a part without, else the default grey
json visualPrimitives(GlbBuilder& b, const robot::Shape& s, const std::string& robot_folder) {
  const Eigen::Vector4d grey(kGltfDefaultGrey, kGltfDefaultGrey, kGltfDefaultGrey, 1.0);
  const std::string urdf_texture = render::urdfTextureFile(s, robot_folder);
  json primitives = json::array();
  const auto add = [&](render::TriangleMesh& mesh, const render::PartLook& look) {
    if (look.texture.empty()) mesh.uvs.clear();
    primitives.push_back(b.primitive(mesh, look.rgba, look.texture.empty() ? -1 : b.texture(look)));
  };
  if (s.geometry.type != robot::GeometryType::Mesh) {
    render::TriangleMesh mesh = render::primitiveMesh(s.geometry);
    add(mesh, render::primitiveLook(s, urdf_texture, grey));
    return primitives;
  }
  if (!s.geometry.mesh_missing.empty()) return primitives;  // found nowhere when loaded: left out, as RViz does
  const std::string path = mesh::meshFileOf(s.geometry, robot_folder);
  for (mesh::MeshPart& part : mesh::loadMeshParts(path, s.geometry.mesh_scale))
    add(part.mesh, render::meshPartLook(part, s, urdf_texture, grey));
  return primitives;
}

// one animation channel pair (translation, rotation) of node `node` from the track's poses of `name`
void animate(GlbBuilder& b, json& samplers, json& channels, int input, int node, const scenes::CaseTrack& track,
             int name) {
  std::vector<float> t, r;
  t.reserve(track.times.size() * 3);
  r.reserve(track.times.size() * 4);
  Eigen::Quaterniond previous(1, 0, 0, 0);
  for (std::size_t k = 0; k < track.times.size(); ++k) {
    const robot::Pose& X = track.poses[k][static_cast<std::size_t>(name)];
    Eigen::Quaterniond q = X.quaternion();
    // q and -q are one rotation: keep each key in the hemisphere of the one before, so that LINEAR (slerp)
    // interpolation takes the short way
    if (k > 0 && q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();
    previous = q;
    t.insert(t.end(), {float(X.p.x()), float(X.p.y()), float(X.p.z())});
    r.insert(r.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});  // glTF order: x, y, z, w
  }
  for (const auto& [path, values, n] : {std::tuple{"translation", &t, 3}, std::tuple{"rotation", &r, 4}}) {
    const int output = b.floats(*values, n, 0, false);
    samplers.push_back({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
    channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  }
}

// fills `b` with the job's glTF
void buildGltf(const GltfJob& job, GlbBuilder& b) {
  const robot::Model& model = *job.model;
  const std::size_t links = model.links().size();
  if (job.X_WL.size() != links)
    throw render::RenderError("glTF: expected " + std::to_string(links) + " link poses, got " +
                              std::to_string(job.X_WL.size()));
  if (job.X_WB.size() != job.bodies.size())
    throw render::RenderError("glTF: expected " + std::to_string(job.bodies.size()) + " body poses, got " +
                              std::to_string(job.X_WB.size()));
  if (job.track) {
    const auto bad = [&](const std::vector<int>& names, std::size_t n) {
      if (names.size() != n) return true;
      for (int i : names)
        if (i < 0 || static_cast<std::size_t>(i) >= job.track->names.size()) return true;
      return false;
    };
    if (bad(job.link_names, links) || bad(job.body_names, job.bodies.size()) || job.track->times.empty())
      throw render::RenderError("glTF: the track's names do not match the model's links and the bodies");
  }
  // the root: glTF is y up, the robot's world z up; a rotation of -90 degrees about x takes W's z to glTF's y
  // (and W's y to glTF's -z), so every node below keeps its pose in W
  const int root = b.node({{"name", "Z-up world"}, {"rotation", {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}}});
  json root_children = json::array();
  std::vector<int> link_nodes, body_nodes;
  for (std::size_t l = 0; l < links; ++l) {
    const robot::Link& link = model.links()[l];
    json node = {{"name", link.name}};
    setTransform(node, job.X_WL[l]);  // X_WL: flat below the root, not a chain of joints
    json children = json::array();
    for (std::size_t v = 0; v < link.visuals.size(); ++v) {
      const robot::Shape& s = link.visuals[v];
      const std::string name = link.name + "/visual/" + (s.name.empty() ? std::to_string(v) : s.name);
      json primitives = visualPrimitives(b, s, job.robot_folder);
      if (primitives.empty()) continue;  // a mesh found nowhere: no node (a glTF mesh needs a primitive)
      json child = {{"name", name}, {"mesh", b.mesh(std::move(primitives), name)}};
      setTransform(child, s.X_LG);
      children.push_back(b.node(std::move(child)));
    }
    if (!children.empty()) node["children"] = children;
    link_nodes.push_back(b.node(std::move(node)));
    root_children.push_back(link_nodes.back());
  }
  for (std::size_t i = 0; i < job.bodies.size(); ++i) {
    const world::BodyDef& body = job.bodies[i];
    const std::string name = "body/" + body.name;
    render::TriangleMesh mesh = render::primitiveMesh(body.geometry);
    mesh.uvs.clear();  // untextured
    json prims = json::array({b.primitive(mesh, body.rgba, -1)});
    json node = {{"name", name}, {"mesh", b.mesh(std::move(prims), name)}};
    setTransform(node, job.X_WB[i]);
    body_nodes.push_back(b.node(std::move(node)));
    root_children.push_back(body_nodes.back());
  }
  if (!root_children.empty()) b.doc["nodes"][static_cast<std::size_t>(root)]["children"] = root_children;
  b.doc["scenes"] = json::array({{{"name", model.name()}, {"nodes", {root}}}});
  b.doc["scene"] = 0;

  if (job.track) {
    const scenes::CaseTrack& track = *job.track;
    std::vector<float> times(track.times.begin(), track.times.end());  // s
    for (std::size_t k = 1; k < times.size(); ++k)
      if (!(times[k] > times[k - 1]))
        throw render::RenderError("glTF: the logged times " + std::to_string(track.times[k - 1]) + " and " +
                                  std::to_string(track.times[k]) + " s are not increasing in single precision");
    const int input = b.floats(times, 1, 0, true);                      // a sampler's input needs min and max
    json samplers = json::array(), channels = json::array();
    for (std::size_t l = 0; l < links; ++l)
      animate(b, samplers, channels, input, link_nodes[l], track, job.link_names[l]);
    for (std::size_t i = 0; i < job.bodies.size(); ++i)
      animate(b, samplers, channels, input, body_nodes[i], track, job.body_names[i]);
    if (!channels.empty())
      b.doc["animations"] =
          json::array({{{"name", job.animation_name}, {"samplers", samplers}, {"channels", channels}}});
  }
}

}  // namespace

std::string gltfBytes(const GltfJob& job) {
  GlbBuilder b;
  buildGltf(job, b);
  std::string out = b.glbHead();
  out += b.bin;
  return out;
}

std::size_t writeGltf(const GltfJob& job, const std::string& path) {
  GlbBuilder b;
  buildGltf(job, b);
  const std::string head = b.glbHead();
  io::AtomicFileWriter file(path);  // the head, then the buffer as it is: complete or absent
  file.append(head);
  file.append(b.bin);
  file.commit();
  return head.size() + b.bin.size();
}

}  // namespace drawing
