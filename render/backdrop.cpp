#include "render/backdrop.h"

#include <algorithm>

namespace render {
namespace {

constexpr int kGroundCells = 24;  // per side
constexpr int kSkyCells = 12;     // per side, over the screen

}  // namespace

bool Backdrop::GroundKey::operator==(const GroundKey& o) const {
  return half == o.half && height == o.height && inner.min == o.inner.min && inner.max == o.inner.max;
}

void Backdrop::create() {
  colour_ground_.create();
  plain_ground_.create();
  sky_.create();
}

void Backdrop::release() {
  colour_ground_.release();
  plain_ground_.release();
  sky_.release();
}

// The ground square as a grid whose lines include the edges of key.inner (an xy box, possibly empty): the cells
// inside it come first in the index buffer (inner_count indices), the others after.
void Backdrop::buildGround(const GroundKey& key, DynamicMesh& mesh, GLsizei& inner_count, GLsizei& total) {
  const float h = static_cast<float>(key.half), z0 = static_cast<float>(key.height);
  const Aabb& inner = key.inner;
  auto lines = [&](std::vector<float>& v, double lo, double hi) {
    v.clear();
    for (int i = 0; i <= kGroundCells; ++i) v.push_back(h * (2.0f * static_cast<float>(i) / kGroundCells - 1.0f));
    if (!inner.empty())
      for (double e : {lo, hi}) v.push_back(static_cast<float>(std::clamp(e, -double(h), double(h))));
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  lines(xs_, inner.min.x(), inner.max.x());
  lines(ys_, inner.min.y(), inner.max.y());
  positions_.clear();
  for (float y : ys_)
    for (float x : xs_) positions_.emplace_back(x, y, z0);
  indices_.clear();
  outer_.clear();
  const auto nx = static_cast<std::uint32_t>(xs_.size());
  for (std::uint32_t j = 0; j + 1 < ys_.size(); ++j)
    for (std::uint32_t i = 0; i + 1 < nx; ++i) {
      const std::uint32_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      const double cx = 0.5 * (xs_[i] + xs_[i + 1]), cy = 0.5 * (ys_[j] + ys_[j + 1]);
      const bool in = !inner.empty() && cx > inner.min.x() && cx < inner.max.x() && cy > inner.min.y() &&
                      cy < inner.max.y();
      std::vector<std::uint32_t>& to = in ? indices_ : outer_;
      to.insert(to.end(), {a, b, d, a, d, c});
    }
  inner_count = static_cast<GLsizei>(indices_.size());
  indices_.insert(indices_.end(), outer_.begin(), outer_.end());
  total = static_cast<GLsizei>(indices_.size());
  mesh.upload(positions_, indices_);
}

void Backdrop::prepareColourGround(double half, double height, const Aabb& inner) {
  const GroundKey key{half, height, inner};
  if (key == colour_key_) return;
  buildGround(key, colour_ground_, colour_inner_, colour_total_);
  colour_key_ = key;
}

bool Backdrop::drawShadowedGround() const {
  if (colour_inner_ == 0) return false;
  colour_ground_.draw(0, colour_inner_);
  return true;
}

void Backdrop::drawOpenGround() const { colour_ground_.draw(colour_inner_, colour_total_ - colour_inner_); }

void Backdrop::drawPlainGround(double half, double height) {
  const GroundKey key{half, height, Aabb{}};
  if (!(key == plain_key_)) {
    buildGround(key, plain_ground_, plain_inner_, plain_total_);
    plain_key_ = key;
  }
  plain_ground_.draw(0, plain_total_);
}

// A grid over the screen, keeping only the cells that reach above the horizon; the rest shows the clear colour
// (the horizon's) or the ground.
void Backdrop::prepareSky(const Eigen::Matrix4d& world_from_clip, const Eigen::Vector3d& eye) {
  if (world_from_clip == sky_world_from_clip_ && eye == sky_eye_) return;
  positions_.clear();
  up_.clear();  // elevation of each vertex's view ray
  for (int j = 0; j <= kSkyCells; ++j)
    for (int i = 0; i <= kSkyCells; ++i) {
      const double x = 2.0 * i / kSkyCells - 1.0, y = 2.0 * j / kSkyCells - 1.0;
      positions_.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.0f);
      const Eigen::Vector4d p = world_from_clip * Eigen::Vector4d(x, y, 1.0, 1.0);
      up_.push_back(static_cast<float>((p.head<3>() / p.w() - eye).normalized().z()));
    }
  indices_.clear();
  const std::uint32_t n = kSkyCells + 1;
  for (std::uint32_t j = 0; j < kSkyCells; ++j)
    for (std::uint32_t i = 0; i < kSkyCells; ++i) {
      const std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      if (std::max({up_[a], up_[b], up_[c], up_[d]}) > -0.02f) indices_.insert(indices_.end(), {a, b, d, a, d, c});
    }
  sky_.upload(positions_, indices_);
  sky_count_ = static_cast<GLsizei>(indices_.size());
  sky_world_from_clip_ = world_from_clip;
  sky_eye_ = eye;
}

void Backdrop::drawSky() const { sky_.draw(0, sky_count_); }

}  // namespace render
