# render: off-screen rendering of a robot::Model at given link poses through OSMesa (llvmpipe), with its
# own GL 3.3 core renderer. Knows nothing of Bullet. OSMesa comes through pkg-config alone: it exports the gl*
# functions itself, and linking libGL/libOpenGL before it would turn every GL call into a silent no-op.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
find_package(JPEG REQUIRED)  # mesh textures

add_library(robosandbox_render STATIC
  camera.cpp
  camera_json.cpp
  framing.cpp
  primitive_mesh.cpp
  mesh_file.cpp
  texture_image.cpp
  gl_context.cpp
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
target_link_libraries(robosandbox_render PUBLIC robosandbox::robot robosandbox::image
  PRIVATE PkgConfig::OSMESA PkgConfig::ASSIMP JPEG::JPEG nlohmann_json::nlohmann_json)
target_compile_definitions(robosandbox_render PRIVATE GL_GLEXT_PROTOTYPES)
robosandbox_warnings(robosandbox_render)

add_subdirectory(figures)  # robosandbox::figures: images composed from renders (Fig. 1, contact sheets, captions)
