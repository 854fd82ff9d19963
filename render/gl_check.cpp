// What every GL context of the renderer shares, whichever API made it (render/gl_context.h): the check of a
// new context and of GL errors.
#include <GL/gl.h>

#include <cstdio>
#include <string>

#include "render/gl_context.h"
#include "render/render_error.h"

namespace render {

std::string describeCurrentContext(const char* api) {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const std::string description = std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
  // the renderer copies its kept backdrop with glCopyImageSubData: core in 4.3, else an extension
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  bool copy_image = major > 4 || (major == 4 && minor >= 3);
  GLint extensions = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
  for (GLint i = 0; i < extensions && !copy_image; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    copy_image = name && std::string(name) == "GL_ARB_copy_image";
  }
  if (!copy_image)
    throw RenderError(std::string(api) + ": " + description +
                      " has neither version 4.3 nor GL_ARB_copy_image, which the renderer needs");
  return description;
}

void checkGlError(const char* what) {
  GLenum first = GL_NO_ERROR;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
    if (first == GL_NO_ERROR) first = e;
  if (first != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", first);
    throw RenderError(std::string("OpenGL: ") + what + " failed with error " + buf);
  }
}

}  // namespace render
