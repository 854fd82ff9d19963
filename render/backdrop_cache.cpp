#include "render/backdrop_cache.h"

#include <algorithm>
#include <cassert>

#include "render/gl_context.h"
#include "render/render_error.h"
#include "render/render_targets.h"

namespace render {

bool BackdropCache::Key::operator==(const Key& o) const {
  return width == o.width && height == o.height && clip_from_world == o.clip_from_world && eye == o.eye;
}

GLuint BackdropCache::find(const Key& key) {
  for (Entry& e : entries_)
    if (e.drawn && e.key == key) {
      e.used = ++clock_;
      return e.texture;
    }
  return 0;
}

GLuint BackdropCache::begin(const Key& key) {
  // as many entries as fit in kMaxBytes at this size, at least one
  const std::size_t bytes = static_cast<std::size_t>(key.width) * static_cast<std::size_t>(key.height) * 4;
  const std::size_t room = std::clamp<std::size_t>(kMaxBytes / std::max<std::size_t>(bytes, 1), 1, kMaxEntries);
  auto oldest = [this] {
    return std::min_element(entries_.begin(), entries_.end(),
                            [](const Entry& a, const Entry& b) { return a.used < b.used; });
  };
  while (entries_.size() > room) {  // a larger size than before: drop the least recently used
    const auto o = oldest();
    if (o->fbo) glDeleteFramebuffers(1, &o->fbo);
    if (o->texture) glDeleteTextures(1, &o->texture);
    entries_.erase(o);
  }
  std::size_t slot = entries_.size();
  if (entries_.size() < room)
    entries_.emplace_back();
  else
    slot = static_cast<std::size_t>(oldest() - entries_.begin());
  Entry& e = entries_[slot];
  e.drawn = false;
  e.key = key;
  e.used = ++clock_;
  if (e.width != key.width || e.height != key.height) {
    makeColourTexture(key.width, key.height, e.texture, e.fbo, "backdrop");
    checkGlError("creating a backdrop");
    e.width = key.width;
    e.height = key.height;
  }
  pending_ = static_cast<int>(slot);
  return e.fbo;
}

GLuint BackdropCache::commit() {
  assert(pending_ >= 0 && pending_ < static_cast<int>(entries_.size()));
  Entry& e = entries_[static_cast<std::size_t>(pending_)];
  e.drawn = true;
  pending_ = -1;
  return e.texture;
}

void BackdropCache::release() {
  for (Entry& e : entries_) {
    if (e.fbo) glDeleteFramebuffers(1, &e.fbo);
    if (e.texture) glDeleteTextures(1, &e.texture);
  }
  entries_.clear();
  pending_ = -1;
}

}  // namespace render
