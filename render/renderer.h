// The off-screen renderer: a robot::Model drawn at given link poses (X_WL, indexed like Model::links()), and beside
// it any free bodies (props) at their poses (X_WB), into an OSMesa context, read back as an RGB image, a depth
// image (millimetres) and a per-link label image.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "render/camera.h"
#include "render/framing.h"
#include "render/image.h"
#include "render/primitive_mesh.h"
#include "render/prop.h"

namespace render {

/// How the scene looks. Validated once by the Renderer's constructor.
struct RenderOptions {
  bool shadows = true;               ///< a shadow map from the directional light
  int samples = 4;                   ///< multisampling of the colour image: 1 (none) or 4
  int shadow_map_size = 512;         ///< shadow map side, texels, 256 to 8192 (fitted around the shapes)
  bool ground = true;                ///< a checkered ground plane at z = ground_height (label 0; it has depth)
  double ground_height = 0.0;        ///< world z of the ground plane, metres
  double ground_half_size = 60.0;    ///< the ground square's half side, metres; fades into the horizon
  Eigen::Vector3d to_light{-0.45, -0.55, 1.0};  ///< direction towards the light in W (z > 0), any length
  std::string robot_folder;          ///< the URDF's folder, against which mesh file names are resolved
  TessellationDef tessellation;      ///< how finely curved primitives are drawn
};

/// Which images one render produces.
struct RenderOutputs {
  bool colour = true;  ///< the shaded RGB image
  bool depth = false;  ///< z along the optical axis in millimetres (kDepthUnitM), 0 where nothing is drawn
  bool labels = false; ///< link index + 1 (then the props: propLabel) per pixel, 0 for the ground and background
};

/// The images of one render; each is sized to the camera when produced and left untouched otherwise.
struct Frame {
  RgbImage colour;  ///< shaded image, multisampled as RenderOptions::samples says
  Image16 depth;    ///< millimetres along the camera's z axis, saturating at 65535; 0: background
  Image16 labels;   ///< link index in the model + 1, prop i propLabel(links, i); 0: ground or background
};

/// Draws one robot model and a fixed set of props. Owns its GL context; use it from one thread at a time.
class Renderer {
 public:
  /// Builds the GL context and uploads every visual of `model` (meshes read from options.robot_folder).
  /// Visual colours come from the URDF rgba (alpha ignored); links without one get a colour of a default palette.
  /// @throws RenderError naming the option or mesh at fault, or when OSMesa fails.
  Renderer(const robot::Model& model, const RenderOptions& options = {});
  /// The same, plus `props` drawn beside the robot (lit, shadowed and in the depth and label images like links),
  /// each at the pose given with every frame.
  /// @throws RenderError as above, or "prop NAME: ..." for a prop that cannot be drawn.
  Renderer(const robot::Model& model, const std::vector<world::BodyDef>& props, const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the model with every link L at X_WL[L] and every prop i at X_WB[i] (metres, world frame) as
  /// `camera` sees it into `frame`, reusing its buffers. Allocates nothing when the camera size and outputs repeat.
  /// @throws RenderError "link poses: expected N, got M", "prop poses: expected N, got M", or on a GL failure.
  void render(const std::vector<robot::Pose>& X_WL, const std::vector<robot::Pose>& X_WB, const Camera& camera,
              const RenderOutputs& outputs, Frame& frame);
  /// render() for a renderer without props.
  void render(const std::vector<robot::Pose>& X_WL, const Camera& camera, const RenderOutputs& outputs,
              Frame& frame);
  /// Convenience: a fresh Frame with the requested images, for a renderer without props.
  Frame render(const std::vector<robot::Pose>& X_WL, const Camera& camera, const RenderOutputs& outputs = {});

  /// The world-aligned box around every visual of the model at X_WL (metres); empty without visuals.
  Aabb bounds(const std::vector<robot::Pose>& X_WL) const;
  /// The same box around the model's visuals and the props at X_WB (metres).
  Aabb bounds(const std::vector<robot::Pose>& X_WL, const std::vector<robot::Pose>& X_WB) const;
  /// Appends to `corners` the eight corners of every visual's bounding box at X_WL (world frame, metres).
  void shapeCorners(const std::vector<robot::Pose>& X_WL, std::vector<Eigen::Vector3d>& corners) const;
  /// The same, then the corners of every prop's bounding box at X_WB.
  void shapeCorners(const std::vector<robot::Pose>& X_WL, const std::vector<robot::Pose>& X_WB,
                    std::vector<Eigen::Vector3d>& corners) const;
  /// The number of triangles drawn per image for the model and the props (the ground excluded).
  std::size_t triangleCount() const;
  /// The props it draws, in label order (see propLabel).
  const std::vector<world::BodyDef>& props() const;
  /// The options it was created with.
  const RenderOptions& options() const;
  /// The GL renderer and version in use.
  const std::string& glDescription() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
