// The sky and the unshadowed ground of a few cameras, kept as images: they do not change while a camera stays,
// and a scene with several cameras draws from each in turn. Internal to the renderer; every call needs the
// renderer's GL context current.
#pragma once

#include <GL/gl.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace render {

/// Up to kMaxEntries single-sampled RGBA8 backdrops (at most kMaxBytes of them together), each for one camera;
/// the least recently used one makes room.
class BackdropCache {
 public:
  static constexpr int kMaxEntries = 4;
  static constexpr std::size_t kMaxBytes = std::size_t{64} << 20;

  /// What a backdrop depends on besides the renderer's fixed options.
  struct Key {
    Eigen::Matrix4d clip_from_world;  ///< as drawn (flipped rows), W to clip coordinates
    Eigen::Vector3d eye;              ///< camera centre in W, metres
    int width = 0, height = 0;        ///< pixels
    bool operator==(const Key& o) const;
  };

  /// The texture holding the backdrop of `key`, or 0 if none is kept.
  GLuint find(const Key& key);
  /// A framebuffer to draw the backdrop of `key` into (its texture sized, its contents undefined; the texture
  /// bound to the active unit is left as it was); the entry is found by find() only after commit(), so that a
  /// drawing cut short by an error is never used.
  GLuint begin(const Key& key);
  /// Marks the entry of the last begin() as drawn; returns its texture.
  GLuint commit();
  /// Deletes the GL objects.
  void release();

 private:
  struct Entry {
    Key key;
    bool drawn = false;
    int width = 0, height = 0;  // of the texture
    GLuint fbo = 0, texture = 0;
    std::uint64_t used = 0;
  };
  std::vector<Entry> entries_;
  std::uint64_t clock_ = 0;
  int pending_ = -1;  // the entry begin() handed out
};

}  // namespace render
