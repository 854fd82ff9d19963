#include "render/visual_look.h"

#include <cctype>
#include <filesystem>

#include "robot/urdf/resource_path.h"

namespace render {
namespace {

bool isPngOrJpegName(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

// the URDF material's look: its texture when there is one and it can be laid on, else its colour, else `fallback`
PartLook urdfLook(const robot::Shape& visual, const std::string& urdf_texture, bool has_uvs,
                  const Eigen::Vector4d& fallback) {
  PartLook look;
  const Eigen::Vector4d colour = visual.rgba.value_or(fallback);
  if (!urdf_texture.empty() && has_uvs) {
    look.texture = urdf_texture;
    look.rgba.w() = colour.w();
  } else {
    look.rgba = colour;
  }
  return look;
}

}  // namespace

std::string urdfTextureFile(const robot::Shape& visual, const std::string& robot_folder) {
  std::string path = visual.texture_path;
  if (path.empty() && !visual.texture_filename.empty())
    path = robot::resolveResource(visual.texture_filename, robot_folder).path;
  return isPngOrJpegName(path) ? path : std::string();
}

bool hasOwnMaterial(const mesh::MeshPart& part) { return part.diffuse.has_value() || !part.texture.empty(); }

PartLook meshPartLook(const mesh::MeshPart& part, const robot::Shape& visual, const std::string& urdf_texture,
                      const Eigen::Vector4d& fallback) {
  if (!hasOwnMaterial(part)) return urdfLook(visual, urdf_texture, !part.mesh.uvs.empty(), fallback);
  PartLook look;
  if (!part.texture.empty()) {
    look.texture = part.texture;
    look.texture_pixels = part.texture_pixels;
  } else {
    look.rgba.head<3>() = *part.diffuse;
  }
  return look;
}

PartLook primitiveLook(const robot::Shape& visual, const std::string& urdf_texture, const Eigen::Vector4d& fallback) {
  return urdfLook(visual, urdf_texture, true, fallback);
}

}  // namespace render
