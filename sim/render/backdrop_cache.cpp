#include "sim/render/backdrop_cache.h"

#include <algorithm>
#include <cassert>

#include "sim/render/gl_context.h"
#include "sim/render/render_error.h"

namespace sim::render {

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
  while (entries_.size() > room) {  // a larger size than before: drop the least recently used
    auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                   [](const Entry& a, const Entry& b) { return a.used < b.used; });
    if (oldest->fbo) glDeleteFramebuffers(1, &oldest->fbo);
    if (oldest->texture) glDeleteTextures(1, &oldest->texture);
    entries_.erase(oldest);
  }
  std::size_t slot = entries_.size();
  if (entries_.size() < room) {
    entries_.emplace_back();
  } else {
    slot = static_cast<std::size_t>(
        std::min_element(entries_.begin(), entries_.end(),
                         [](const Entry& a, const Entry& b) { return a.used < b.used; }) -
        entries_.begin());
  }
  Entry& e = entries_[slot];
  e.drawn = false;
  e.key = key;
  e.used = ++clock_;
  if (e.width != key.width || e.height != key.height) {
    GLint bound = 0;  // put back after: the caller may have a texture bound on the active unit
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    if (!e.texture) glGenTextures(1, &e.texture);
    glBindTexture(GL_TEXTURE_2D, e.texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, key.width, key.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
    if (!e.fbo) glGenFramebuffers(1, &e.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, e.fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, e.texture, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("OpenGL: the backdrop framebuffer is incomplete");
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

}  // namespace sim::render
