#include "mesh/mesh_file.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "robot/urdf/resource_path.h"
#include "image/texture_image.h"

namespace mesh {
namespace fs = std::filesystem;
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext.empty() ? ext : ext.substr(1);
}

// The side files of a mesh (an OBJ's .mtl, textures): inside the mesh's folder only, relative names from there.
class FolderIo : public Assimp::DefaultIOSystem {
 public:
  explicit FolderIo(fs::path folder) : folder_(std::move(folder)) {}
  /// The file `name` stands for, or "" when it lies outside the folder or is no regular file of a sane size.
  std::string resolve(const std::string& name) const {
    if (name.empty()) return "";
    fs::path p(name);
    if (p.is_relative()) p = folder_ / p;
    std::error_code ec;
    p = fs::weakly_canonical(p, ec);
    if (ec) return "";
    const std::string s = p.string(), f = folder_.string() + "/";
    if (s.compare(0, f.size(), f) != 0 || !fs::is_regular_file(p, ec) || fs::file_size(p, ec) > kMaxMeshFileBytes)
      return "";
    return s;
  }
  bool Exists(const char* file) const override { return !resolve(file).empty(); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    const std::string p = resolve(file);
    if (p.empty() || std::string(mode).find_first_of("wa+") != std::string::npos) return nullptr;
    return DefaultIOSystem::Open(p.c_str(), mode);
  }

 private:
  fs::path folder_;
};

bool isImage(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == "png" || ext == "jpg" || ext == "jpeg";
}

}  // namespace

std::string resolveMeshPath(const std::string& filename, const std::string& robot_folder) {
  const robot::ResolvedResource r = robot::resolveResource(filename, robot_folder);
  if (r.path.empty()) throw MeshError("mesh \"" + filename + "\": " + robot::describeMissing(r));
  return r.path;
}

std::string meshFileOf(const robot::Geometry& mesh, const std::string& robot_folder) {
  if (!mesh.mesh_path.empty()) return mesh.mesh_path;
  if (!mesh.mesh_missing.empty()) throw MeshError("mesh \"" + mesh.mesh_filename + "\": " + mesh.mesh_missing);
  return resolveMeshPath(mesh.mesh_filename, robot_folder);
}

namespace {

// The pixels of an image the mesh file embeds (`what` names it in errors), or null when it is compressed in a
// format other than PNG and JPEG.
std::shared_ptr<const RgbImage> embeddedPixels(const aiTexture& t, const std::string& what) {
  if (!t.pcData) return nullptr;
  if (t.mHeight == 0) {  // compressed: the mWidth bytes of an image file, whose format achFormatHint names
    const std::string bytes(reinterpret_cast<const char*>(t.pcData), t.mWidth);
    const std::string hint(t.achFormatHint, strnlen(t.achFormatHint, sizeof t.achFormatHint));
    if (!image::isPngOrJpeg(bytes) && hint != "png" && hint != "jpg" && hint != "jpeg") return nullptr;
    return std::make_shared<const RgbImage>(image::decodeTextureImage(bytes, what));
  }
  // uncompressed: mWidth x mHeight texels (b, g, r, a), rows top to bottom as in an image file
  if (t.mWidth == 0) return nullptr;
  if (t.mWidth > static_cast<unsigned>(image::kMaxTextureSide) || t.mHeight > static_cast<unsigned>(image::kMaxTextureSide))
    throw MeshError("texture " + what + ": expected 1 to " + std::to_string(image::kMaxTextureSide) +
                      " pixels a side, got " + std::to_string(t.mWidth) + " x " + std::to_string(t.mHeight));
  auto image = std::make_shared<RgbImage>();
  image->resize(static_cast<int>(t.mWidth), static_cast<int>(t.mHeight));
  for (std::size_t i = 0; i < static_cast<std::size_t>(t.mWidth) * t.mHeight; ++i) {
    const aiTexel& texel = t.pcData[i];
    image->pixels[3 * i] = texel.r;
    image->pixels[3 * i + 1] = texel.g;
    image->pixels[3 * i + 2] = texel.b;
  }
  return image;
}

// loadMeshParts; without `textures`, no part has a texture or uvs (loadMeshFile).
std::vector<MeshPart> readMeshParts(const std::string& path, const Eigen::Vector3d& scale, bool textures) {
  const std::string ext = lowerExtension(path);
  if (ext != "stl" && ext != "obj" && ext != "dae" && ext != "gltf" && ext != "glb")
    throw MeshError("mesh " + path + ": expected an .stl, .obj, .dae, .gltf or .glb file, got \"" + ext + "\"");
  if (!scale.allFinite() || (scale.array() == 0.0).any())
    throw MeshError("mesh " + path + ": expected a finite non-zero scale");
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw MeshError("mesh " + path + ": cannot read: " + ec.message());
  if (size > kMaxMeshFileBytes)
    throw MeshError("mesh " + path + ": expected at most " + std::to_string(kMaxMeshFileBytes) + " bytes, got " +
                      std::to_string(size));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw MeshError("mesh " + path + ": cannot read");
  if (bytes.empty()) throw MeshError("mesh " + path + ": not a mesh (empty file)");

  // from memory; the side files it names through FolderIo, which keeps them inside the mesh's folder
  Assimp::Importer importer;
  std::error_code cec;
  const fs::path file = fs::weakly_canonical(fs::absolute(path), cec);
  const fs::path folder = file.parent_path();
  auto* io = new FolderIo(folder);  // the importer owns it
  importer.SetIOHandler(io);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // STL and OBJ give every corner of every face a vertex of its own: joined, they share them. COLLADA and glTF
  // files are indexed already, and joining them would be most of their reading (docs/benchmarks.md, "Meshes").
  const bool unindexed = ext == "stl" || ext == "obj";
  const unsigned flags = aiProcess_Triangulate | (unindexed ? unsigned{aiProcess_JoinIdenticalVertices} : 0u) |
                         aiProcess_GenNormals | aiProcess_PreTransformVertices | aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, ext.c_str());
  if (!scene) {
    // assimp names a file read from memory by a placeholder of its own: say the file's name instead
    std::string why = importer.GetErrorString();
    const std::string placeholder = "$$$___magic___$$$", name = std::filesystem::path(path).filename().string();
    for (std::size_t at = why.find(placeholder); at != std::string::npos; at = why.find(placeholder, at)) {
      std::size_t end = at + placeholder.size();  // and the extension after it
      while (end < why.size() && (std::isalnum(static_cast<unsigned char>(why[end])) || why[end] == '.')) ++end;
      why.replace(at, end - at, name);
      at += name.size();
    }
    throw MeshError("mesh " + path + ": not a readable mesh: " + why);
  }

  // one part per material, in the order the materials first appear
  std::vector<MeshPart> parts;
  std::vector<int> part_of_material(std::max(1u, scene->mNumMaterials), -1);  // a file without any: one part
  const Eigen::Vector3d inv = scale.cwiseInverse();
  const bool mirrored = scale.prod() < 0.0;
  std::map<int, std::shared_ptr<const RgbImage>> embedded_pixels;  // by index in scene->mTextures, decoded once
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !mesh->HasNormals()) continue;
    const unsigned mi = mesh->mMaterialIndex;
    int& pi = part_of_material.at(mi < part_of_material.size() ? mi : 0);
    if (pi < 0) {
      pi = static_cast<int>(parts.size());
      parts.emplace_back();
      parts.back().mesh.closed = false;
      const aiMaterial* material = mi < scene->mNumMaterials ? scene->mMaterials[mi] : nullptr;
      aiString name;
      aiColor3D diffuse;
      // assimp gives a file without materials its default one: that is no colour of the file's
      if (material && material->Get(AI_MATKEY_NAME, name) == AI_SUCCESS &&
          std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME &&
          material->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS)
        parts.back().diffuse = Eigen::Vector3d(diffuse.r, diffuse.g, diffuse.b).cwiseMax(0.0).cwiseMin(1.0);
      aiString texture;
      if (textures && material && material->GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS &&
          texture.length > 0) {
        // an image of the file's own: "*N" (scene->mTextures[N]), or the file name one of them carries
        const auto [embedded, index] = scene->GetEmbeddedTextureAndIndex(texture.C_Str());
        if (embedded) {
          const std::string name = "*" + std::to_string(index);
          auto [it, fresh] = embedded_pixels.try_emplace(index);
          if (fresh) it->second = embeddedPixels(*embedded, name + " embedded in " + path);
          if (it->second) parts.back().texture = file.string() + name, parts.back().texture_pixels = it->second;
        } else if (texture.C_Str()[0] != '*' && isImage(texture.C_Str())) {
          parts.back().texture = io->resolve(texture.C_Str());
        }
      }
    }
    MeshPart& part = parts[static_cast<size_t>(pi)];
    TriangleMesh& m = part.mesh;
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    // texture coordinates on every vertex of the part, or none: a texture of its own (or the URDF's) needs them all
    const bool uvs = textures && mesh->HasTextureCoords(0) && m.uvs.size() == m.positions.size();
    if (!uvs) part.texture.clear(), part.texture_pixels.reset(), m.uvs.clear();
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const aiVector3D& n = mesh->mNormals[v];
      m.positions.push_back(Eigen::Vector3d(p.x, p.y, p.z).cwiseProduct(scale).cast<float>());
      Eigen::Vector3d nn = Eigen::Vector3d(n.x, n.y, n.z).cwiseProduct(inv);
      m.normals.push_back((nn.norm() > 0 ? nn.normalized() : Eigen::Vector3d::UnitZ()).cast<float>());
      if (uvs) m.uvs.emplace_back(mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      m.indices.push_back(base + face.mIndices[0]);
      m.indices.push_back(base + face.mIndices[mirrored ? 2 : 1]);
      m.indices.push_back(base + face.mIndices[mirrored ? 1 : 2]);
    }
  }
  std::vector<MeshPart> out;
  for (MeshPart& part : parts) {
    for (const Eigen::Vector3f& p : part.mesh.positions)
      if (!p.allFinite()) throw MeshError("mesh " + path + ": not a mesh (non-finite vertex)");
    if (!part.mesh.indices.empty()) out.push_back(std::move(part));
  }
  if (out.empty()) throw MeshError("mesh " + path + ": not a mesh (no triangles)");
  return out;
}

}  // namespace

std::vector<MeshPart> loadMeshParts(const std::string& path, const Eigen::Vector3d& scale) {
  return readMeshParts(path, scale, true);
}

TriangleMesh loadMeshFile(const std::string& path, const Eigen::Vector3d& scale) {
  std::vector<MeshPart> parts = readMeshParts(path, scale, false);
  TriangleMesh m = std::move(parts.front().mesh);
  for (size_t i = 1; i < parts.size(); ++i) {
    const TriangleMesh& p = parts[i].mesh;
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), p.positions.begin(), p.positions.end());
    m.normals.insert(m.normals.end(), p.normals.begin(), p.normals.end());
    for (std::uint32_t index : p.indices) m.indices.push_back(base + index);
  }
  m.uvs.clear();  // one untextured mesh
  return m;
}

std::vector<Eigen::Vector3d> readMeshVertices(const std::string& path, const Eigen::Vector3d& scale) {
  const TriangleMesh mesh = loadMeshFile(path, scale);
  std::vector<Eigen::Vector3d> out;
  out.reserve(mesh.positions.size());
  for (const Eigen::Vector3f& p : mesh.positions) out.push_back(p.cast<double>());
  return out;
}

}  // namespace mesh
