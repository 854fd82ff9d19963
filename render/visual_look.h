// How the parts of a URDF visual look, by the rule RViz draws them by: a mesh's own materials (a diffuse colour,
// a texture) win; the visual's URDF <material> (its texture where the part has texture coordinates, else its
// colour) stands in for the parts that have none, and a fallback colour for a visual without either. The renderer
// and the glTF export both draw by it.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "render/image.h"
#include "mesh/mesh_file.h"
#include "robot/model/model.h"

namespace render {

/// The look of one part of a visual: a colour, or a texture image that gives the colour instead.
struct PartLook {
  /// Linear RGB and alpha, each in [0, 1]: the colour of an untextured part; white for a textured one (drawn in its
  /// texture's colours alone). Alpha is the URDF colour's where the URDF material gives the look, else 1.
  Eigen::Vector4d rgba = Eigen::Vector4d::Ones();
  /// The image that colours the part over its texture coordinates, named as mesh::MeshPart::texture names one (an image
  /// file, absolute, or a mesh file's path followed by "*N"); "" for none.
  std::string texture;
  /// The image's pixels when the mesh file holds them itself (mesh::MeshPart::texture_pixels), else null: the file named
  /// by `texture` is read.
  std::shared_ptr<const RgbImage> texture_pixels;
};

/// The image file of a visual's URDF material texture: `texture_path` as the loader resolved it, else
/// `texture_filename` resolved against `robot_folder` as mesh names are (a model built in code). "" for none, for a
/// name that resolves to no file (the loader warned of it), and for a file that is neither PNG nor JPEG by its
/// extension, which is not drawn, as a mesh's own texture of another format is not.
std::string urdfTextureFile(const robot::Shape& visual, const std::string& robot_folder);

/// Whether a mesh part has a material of its own: a diffuse colour or a texture from its mesh file.
bool hasOwnMaterial(const mesh::MeshPart& part);

/// The look of `part` of the mesh visual `visual`: its own texture, else its own diffuse colour (alpha 1). A part
/// without a material of its own takes the visual's URDF material: the image `urdf_texture` (urdfTextureFile; ""
/// for none) when the part has texture coordinates, else the URDF colour, else `fallback` (RGB and alpha in
/// [0, 1]).
PartLook meshPartLook(const mesh::MeshPart& part, const robot::Shape& visual, const std::string& urdf_texture,
                      const Eigen::Vector4d& fallback);

/// The look of a primitive visual (box, sphere, cylinder, capsule: primitive_mesh.h, with texture coordinates):
/// the image `urdf_texture` when there is one, else the URDF colour, else `fallback` (RGB and alpha in [0, 1]).
PartLook primitiveLook(const robot::Shape& visual, const std::string& urdf_texture, const Eigen::Vector4d& fallback);

}  // namespace render
