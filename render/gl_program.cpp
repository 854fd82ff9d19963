#include "render/gl_program.h"

#include <vector>

#include "render/program_cache.h"
#include "render/render_error.h"

namespace render {
namespace {

GLuint compile(const std::string& name, GLenum stage, const char* source) {
  const GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<size_t>(std::max(len, 1)));
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    std::string text(log.data());
    for (char& c : text)
      if (c == '\n') c = ' ';
    throw RenderError("shader " + name + (stage == GL_VERTEX_SHADER ? " (vertex)" : " (fragment)") +
                      ": does not compile: " + text);
  }
  return s;
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const char* vertex_source, const char* fragment_source,
                     const ProgramCache* cache) {
  if (cache && cache->enabled()) {
    id_ = glCreateProgram();
    if (cache->load(id_, vertex_source, fragment_source)) return;
    glDeleteProgram(id_);
    id_ = 0;
  }
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  GLuint fs = 0;
  try {
    fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  if (cache && cache->enabled()) glProgramParameteri(id_, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<size_t>(std::max(len, 1)));
    glGetProgramInfoLog(id_, len, nullptr, log.data());
    glDeleteProgram(id_);
    id_ = 0;
    throw RenderError("shader " + name + ": does not link: " + std::string(log.data()));
  }
  if (cache) cache->store(id_, vertex_source, fragment_source);
}

GlProgram::~GlProgram() {
  if (id_) glDeleteProgram(id_);
}

GlProgram::GlProgram(GlProgram&& other) noexcept : id_(other.id_) { other.id_ = 0; }

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

void GlProgram::use() const { glUseProgram(id_); }

GLint GlProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

void setUniform(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();  // Eigen is column-major, as GL wants
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
}

void setUniform(GLint location, const Eigen::Matrix3d& m) {
  const Eigen::Matrix3f f = m.cast<float>();
  glUniformMatrix3fv(location, 1, GL_FALSE, f.data());
}

void setUniform(GLint location, const Eigen::Vector3d& v) {
  glUniform3f(location, static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

}  // namespace render
