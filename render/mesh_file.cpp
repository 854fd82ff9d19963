#include "render/mesh_file.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "robot/resource_path.h"
#include "render/render_error.h"

namespace render {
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
  if (r.path.empty()) throw RenderError("mesh \"" + filename + "\": " + robot::describeMissing(r));
  return r.path;
}

std::string meshFileOf(const robot::Geometry& mesh, const std::string& robot_folder) {
  if (!mesh.mesh_path.empty()) return mesh.mesh_path;
  if (!mesh.mesh_missing.empty()) throw RenderError("mesh \"" + mesh.mesh_filename + "\": " + mesh.mesh_missing);
  return resolveMeshPath(mesh.mesh_filename, robot_folder);
}

std::vector<MeshPart> loadMeshParts(const std::string& path, const Eigen::Vector3d& scale) {
  const std::string ext = lowerExtension(path);
  if (ext != "stl" && ext != "obj" && ext != "dae")
    throw RenderError("mesh " + path + ": expected an .stl, .obj or .dae file, got \"" + ext + "\"");
  if (!scale.allFinite() || (scale.array() == 0.0).any())
    throw RenderError("mesh " + path + ": expected a finite non-zero scale");
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw RenderError("mesh " + path + ": cannot read: " + ec.message());
  if (size > kMaxMeshFileBytes)
    throw RenderError("mesh " + path + ": expected at most " + std::to_string(kMaxMeshFileBytes) + " bytes, got " +
                      std::to_string(size));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw RenderError("mesh " + path + ": cannot read");
  if (bytes.empty()) throw RenderError("mesh " + path + ": not a mesh (empty file)");

  // from memory; the side files it names through FolderIo, which keeps them inside the mesh's folder
  Assimp::Importer importer;
  std::error_code cec;
  const fs::path folder = fs::weakly_canonical(fs::absolute(path), cec).parent_path();
  auto* io = new FolderIo(folder);  // the importer owns it
  importer.SetIOHandler(io);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenNormals |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType;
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
    throw RenderError("mesh " + path + ": not a readable mesh: " + why);
  }

  // one part per material, in the order the materials first appear
  std::vector<MeshPart> parts;
  std::vector<int> part_of_material(std::max(1u, scene->mNumMaterials), -1);  // a file without any: one part
  const Eigen::Vector3d inv = scale.cwiseInverse();
  const bool mirrored = scale.prod() < 0.0;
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
      if (material && material->GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS &&
          texture.C_Str()[0] != '*' && isImage(texture.C_Str()))  // "*N": embedded, not read
        parts.back().texture = io->resolve(texture.C_Str());
    }
    MeshPart& part = parts[static_cast<size_t>(pi)];
    TriangleMesh& m = part.mesh;
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const bool uvs = !part.texture.empty() && mesh->HasTextureCoords(0);
    if (!part.texture.empty() && (!uvs || m.uvs.size() != m.positions.size()))
      part.texture.clear(), m.uvs.clear();  // a textured part needs coordinates on every vertex
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const aiVector3D& n = mesh->mNormals[v];
      m.positions.push_back(Eigen::Vector3d(p.x, p.y, p.z).cwiseProduct(scale).cast<float>());
      Eigen::Vector3d nn = Eigen::Vector3d(n.x, n.y, n.z).cwiseProduct(inv);
      m.normals.push_back((nn.norm() > 0 ? nn.normalized() : Eigen::Vector3d::UnitZ()).cast<float>());
      if (!part.texture.empty()) m.uvs.emplace_back(mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y);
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
      if (!p.allFinite()) throw RenderError("mesh " + path + ": not a mesh (non-finite vertex)");
    if (!part.mesh.indices.empty()) out.push_back(std::move(part));
  }
  if (out.empty()) throw RenderError("mesh " + path + ": not a mesh (no triangles)");
  return out;
}

TriangleMesh loadMeshFile(const std::string& path, const Eigen::Vector3d& scale) {
  std::vector<MeshPart> parts = loadMeshParts(path, scale);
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

}  // namespace render
