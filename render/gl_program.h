// A linked GLSL program from vertex and fragment sources, with its uniform locations looked up by name.
#pragma once

#include <GL/gl.h>

#include <Eigen/Core>
#include <string>

namespace render {

class ProgramCache;

/// A GLSL program owned by the current GL context. Create and use it with that context current.
class GlProgram {
 public:
  GlProgram() = default;
  /// Compiles and links the two stages, or loads the program from `cache` when it holds it (storing it there
  /// after a compile). @throws RenderError naming `name` with the compiler's log.
  GlProgram(const std::string& name, const char* vertex_source, const char* fragment_source,
            const ProgramCache* cache = nullptr);
  ~GlProgram();
  GlProgram(GlProgram&& other) noexcept;
  GlProgram& operator=(GlProgram&& other) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  /// Binds the program.
  void use() const;
  /// The location of a uniform (-1 if the program has none of that name, e.g. optimised away).
  GLint uniform(const char* name) const;
  /// The GL object name.
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

/// Sets a mat4 uniform from a double matrix (converted to float, column-major as GL expects).
void setUniform(GLint location, const Eigen::Matrix4d& m);
/// Sets a mat3 uniform from a double matrix.
void setUniform(GLint location, const Eigen::Matrix3d& m);
/// Sets a vec3 uniform from a double vector.
void setUniform(GLint location, const Eigen::Vector3d& v);

}  // namespace render
