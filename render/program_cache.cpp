#include "render/program_cache.h"

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "io/checksum.h"

namespace render {
namespace {

namespace fs = std::filesystem;

// Version of the file layout: a 4-byte binary format, then the driver's bytes.
constexpr const char* kLayout = "robosandbox-program-1";

// FNV-1a of `s` and a NUL after it, which ends every string, so that ("ab", "c") and ("a", "bc") differ
std::uint64_t fnv1a(std::uint64_t h, const char* s) { return io::fnv1a64(std::string_view(s, std::strlen(s) + 1), h); }

bool turnedOff() {
  const char* v = std::getenv("MESA_SHADER_CACHE_DISABLE");
  if (!v) return false;
  const std::string s(v);
  return s == "1" || s == "true" || s == "yes" || s == "y";
}

std::string cacheFolder() {
  if (turnedOff()) return {};
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/') return std::string(xdg) + "/robosandbox";
  if (const char* home = std::getenv("HOME"); home && *home == '/') return std::string(home) + "/.cache/robosandbox";
  return {};
}

}  // namespace

ProgramCache::ProgramCache(std::string driver) : driver_(std::move(driver)), folder_(cacheFolder()) {}

std::string ProgramCache::path(const char* vertex_source, const char* fragment_source) const {
  std::uint64_t h = io::kFnv1aOffset;
  for (const char* s : {kLayout, driver_.c_str(), vertex_source, fragment_source}) h = fnv1a(h, s);
  char name[40];
  std::snprintf(name, sizeof name, "program-%016llx.bin", static_cast<unsigned long long>(h));
  return folder_ + "/" + name;
}

bool ProgramCache::load(GLuint program, const char* vertex_source, const char* fragment_source) const {
  if (!enabled()) return false;
  std::ifstream in(path(vertex_source, fragment_source), std::ios::binary);
  if (!in) return false;
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  GLenum format = 0;
  if (bytes.size() <= sizeof format) return false;
  std::memcpy(&format, bytes.data(), sizeof format);
  glProgramBinary(program, format, bytes.data() + sizeof format, static_cast<GLsizei>(bytes.size() - sizeof format));
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  while (glGetError() != GL_NO_ERROR) {
  }  // a refused binary is no error of the renderer's
  return ok == GL_TRUE;
}

void ProgramCache::store(GLuint program, const char* vertex_source, const char* fragment_source) const {
  if (!enabled()) return;
  GLint length = 0;
  glGetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
  if (length <= 0) return;
  GLenum format = 0;
  std::vector<char> bytes(sizeof format + static_cast<std::size_t>(length));
  GLsizei written = 0;
  glGetProgramBinary(program, length, &written, &format, bytes.data() + sizeof format);
  while (glGetError() != GL_NO_ERROR) {
  }
  if (written != length) return;
  std::memcpy(bytes.data(), &format, sizeof format);
  std::error_code ec;
  fs::create_directories(folder_, ec);
  const std::string final_path = path(vertex_source, fragment_source);
  static std::atomic<unsigned> counter{0};  // several renderers of one process may store at once
  const std::string temporary =
      final_path + ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter.fetch_add(1));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()))) {
      fs::remove(temporary, ec);
      return;
    }
  }
  fs::rename(temporary, final_path, ec);
  if (ec) fs::remove(temporary, ec);
}

}  // namespace render
