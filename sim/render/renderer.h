// The off-screen renderer: a robot::Model drawn at given link poses (X_WL, indexed like Model::links()) into an
// OSMesa context, read back as an RGB image, a depth image (millimetres) and a per-link label image.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "robot/model.h"
#include "sim/render/camera.h"
#include "sim/render/framing.h"
#include "sim/render/image.h"
#include "sim/render/primitive_mesh.h"

namespace sim::render {

/// How the scene looks. Validated once by the Renderer's constructor.
struct RenderOptions {
  bool shadows = true;               ///< a shadow map from the directional light
  int samples = 4;                   ///< multisampling of the colour image: 1 (none) or 4
  int shadow_map_size = 1024;        ///< shadow map side, texels, 256 to 8192
  bool ground = true;                ///< a checkered ground plane at z = 0 (label 0; it has depth)
  double ground_half_size = 60.0;    ///< the ground square's half side, metres; fades into the horizon
  Eigen::Vector3d to_light{-0.45, -0.55, 1.0};  ///< direction towards the light in W (z > 0), any length
  std::string robot_folder;          ///< the URDF's folder, against which mesh file names are resolved
  TessellationDef tessellation;      ///< how finely curved primitives are drawn
};

/// Which images one render produces.
struct RenderOutputs {
  bool colour = true;  ///< the shaded RGB image
  bool depth = false;  ///< z along the optical axis in millimetres (kDepthUnitM), 0 where nothing is drawn
  bool labels = false; ///< link index + 1 per pixel, 0 for the ground and the background
};

/// The images of one render; each is sized to the camera when produced and left untouched otherwise.
struct Frame {
  RgbImage colour;  ///< shaded image, multisampled as RenderOptions::samples says
  Image16 depth;    ///< millimetres along the camera's z axis, saturating at 65535; 0: background
  Image16 labels;   ///< link index in the model + 1; 0: ground or background
};

/// Draws one robot model. Owns its GL context; use it from one thread at a time.
class Renderer {
 public:
  /// Builds the GL context and uploads every visual of `model` (meshes read from options.robot_folder).
  /// Visual colours come from the URDF rgba (alpha ignored); links without one get a colour of a default palette.
  /// @throws RenderError naming the option or mesh at fault, or when OSMesa fails.
  Renderer(const robot::Model& model, const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the model with every link L at X_WL[L] (metres, world frame) as `camera` sees it into `frame`,
  /// reusing its buffers. Allocates nothing when the camera size and outputs repeat.
  /// @throws RenderError "link poses: expected N, got M", or on a GL failure.
  void render(const std::vector<robot::Pose>& X_WL, const Camera& camera, const RenderOutputs& outputs,
              Frame& frame);
  /// Convenience: a fresh Frame with the requested images.
  Frame render(const std::vector<robot::Pose>& X_WL, const Camera& camera, const RenderOutputs& outputs = {});

  /// The world-aligned box around every visual of the model at X_WL (metres); empty without visuals.
  Aabb bounds(const std::vector<robot::Pose>& X_WL) const;
  /// Appends to `corners` the eight corners of every visual's bounding box at X_WL (world frame, metres).
  void shapeCorners(const std::vector<robot::Pose>& X_WL, std::vector<Eigen::Vector3d>& corners) const;
  /// The number of triangles drawn per image for the model (the ground excluded).
  std::size_t triangleCount() const;
  /// The options it was created with.
  const RenderOptions& options() const;
  /// The GL renderer and version in use.
  const std::string& glDescription() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim::render
