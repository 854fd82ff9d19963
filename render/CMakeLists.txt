# render: off-screen rendering of a robot::Model at given link poses, with its own GL 3.3 core renderer. Knows
# nothing of Bullet. Its GL context comes from one of two small libraries, each with the GL library its gl* calls
# resolve to: robosandbox_gl_osmesa (OSMesa, which exports the gl* functions itself: linking libGL/libOpenGL
# before it would turn every GL call into a silent no-op) and robosandbox_gl_egl (EGL, with glvnd's libOpenGL
# dispatching to the context's driver). A target that links the renderer gets OSMesa's unless it sets its
# property ROBOSANDBOX_GL to egl (the EGL drawing module, tools/CMakeLists.txt).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(robosandbox_render STATIC
  camera.cpp
  camera_json.cpp
  framing.cpp
  primitive_mesh.cpp
  visual_look.cpp
  gl_check.cpp
  gl_program.cpp
  shaders.cpp
  gpu_mesh.cpp
  render_targets.cpp
  light_frame.cpp
  renderer.cpp
  backdrop.cpp
  backdrop_cache.cpp
  colour_pass.cpp
  label_pass.cpp
  process_heap.cpp
  program_cache.cpp
)
add_library(robosandbox::render ALIAS robosandbox_render)
target_link_libraries(robosandbox_render PUBLIC robosandbox::robot robosandbox::image robosandbox::mesh robosandbox::world
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(robosandbox_render PRIVATE GL_GLEXT_PROTOTYPES)
robosandbox_warnings(robosandbox_render)

add_library(robosandbox_gl_osmesa STATIC gl_context_osmesa.cpp)
target_include_directories(robosandbox_gl_osmesa PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_gl_osmesa PUBLIC PkgConfig::OSMESA)
robosandbox_warnings(robosandbox_gl_osmesa)
find_package(OpenGL QUIET COMPONENTS OpenGL EGL)
if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND)
  set(ROBOSANDBOX_EGL ON CACHE INTERNAL "the EGL drawing module is built")
  add_library(robosandbox_gl_egl STATIC gl_context_egl.cpp)
  target_include_directories(robosandbox_gl_egl PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(robosandbox_gl_egl PUBLIC OpenGL::EGL OpenGL::OpenGL)
  robosandbox_warnings(robosandbox_gl_egl)
else()
  set(ROBOSANDBOX_EGL OFF CACHE INTERNAL "the EGL drawing module is built")
  message(STATUS "robosandbox: EGL drawing module OFF (needs libegl-dev and libopengl-dev)")
endif()
# the GL context of the target being linked: EGL's where it asks for it, else OSMesa's (after the renderer's
# archive on the link line, as it depends on it)
target_link_libraries(robosandbox_render INTERFACE
  "$<IF:$<STREQUAL:$<TARGET_PROPERTY:ROBOSANDBOX_GL>,egl>,robosandbox_gl_egl,robosandbox_gl_osmesa>")

add_subdirectory(figures)  # robosandbox::figures: images composed from renders (Fig. 1, contact sheets, captions)
