// The backdrop of a frame: the checkered ground square and the sky over the screen, as position-only meshes.
// Each is uploaded again only when what it depends on changes. Internal to the renderer; every call needs the
// renderer's GL context current.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/framing.h"
#include "render/gpu_mesh.h"

namespace render {

/// The ground (for the colour image split into the cells the shadow map reaches and the rest, for the depth and
/// label images one plain grid) and the sky.
class Backdrop {
 public:
  /// Creates the GL objects.
  void create();
  /// Deletes the GL objects.
  void release();

  /// Makes the colour pass's ground: the square of half side `half` (metres) at z = `height`, as a grid whose
  /// lines include the edges of the xy box `inner` (possibly empty); the cells inside `inner` are drawn by
  /// drawShadowedGround, the others by drawOpenGround.
  void prepareColourGround(double half, double height, const Aabb& inner);
  /// Draws the cells of the colour pass's ground inside `inner`; false if there are none.
  bool drawShadowedGround() const;
  /// Whether the colour pass's ground has cells inside `inner`.
  bool hasShadowedGround() const { return colour_inner_ > 0; }
  /// Draws the cells of the colour pass's ground outside `inner`.
  void drawOpenGround() const;
  /// Makes and draws the depth and label pass's ground: the same square as one grid of regular cells, which
  /// does not depend on the shadow, so that depth and labels do not depend on which images are asked for.
  void drawPlainGround(double half, double height);

  /// Makes the sky for the camera whose clip-to-world matrix is `world_from_clip` and whose centre is `eye`
  /// (W, metres): a grid over the screen at the far plane, keeping the cells that reach above the horizon.
  void prepareSky(const Eigen::Matrix4d& world_from_clip, const Eigen::Vector3d& eye);
  /// Draws the sky made by prepareSky.
  void drawSky() const;

 private:
  struct GroundKey {
    double half = -1.0, height = 0.0;
    Aabb inner;
    bool operator==(const GroundKey& o) const;
  };
  void buildGround(const GroundKey& key, DynamicMesh& mesh, GLsizei& inner_count, GLsizei& total);

  DynamicMesh colour_ground_, plain_ground_, sky_;
  GroundKey colour_key_, plain_key_;
  GLsizei colour_inner_ = 0, colour_total_ = 0, plain_inner_ = 0, plain_total_ = 0, sky_count_ = 0;
  Eigen::Matrix4d sky_world_from_clip_ = Eigen::Matrix4d::Zero();
  Eigen::Vector3d sky_eye_ = Eigen::Vector3d::Zero();
  // scratch, reused
  std::vector<Eigen::Vector3f> positions_;
  std::vector<std::uint32_t> indices_, outer_;
  std::vector<float> xs_, ys_, up_;
};

}  // namespace render
