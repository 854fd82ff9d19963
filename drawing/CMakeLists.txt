# drawing: everything the command line draws, built as a module the executable loads on first use, and the
# drawing of scene descriptions (snapshots, videos, plots, glTF) that the module and the Python package link. It
# sees scene definitions, a model and poses, never the simulation; the executable never links it (no OSMesa or
# LLVM at its start).
add_library(robosandbox_scene_drawing STATIC scene_snapshots.cpp scene_video.cpp scene_plots.cpp)
add_library(robosandbox::scene_drawing ALIAS robosandbox_scene_drawing)
target_link_libraries(robosandbox_scene_drawing PUBLIC robosandbox::scene_schema robosandbox::render PRIVATE robosandbox::video robosandbox::plot)
robosandbox_warnings(robosandbox_scene_drawing)
# the glTF export (robosandbox gltf): the robot's visuals and a logged case's animation as one .glb
target_sources(robosandbox_scene_drawing PRIVATE gltf_export.cpp)
target_link_libraries(robosandbox_scene_drawing PRIVATE nlohmann_json::nlohmann_json)

# the drawing (GL, LLVM, cairo), loaded by the executable from its own folder when a command first draws
# something (module.h); building the executable builds it. Two modules of the same code: one draws through
# OSMesa, the other (where EGL and glvnd's libOpenGL are installed) through EGL (`--gl`, tools/render_module_loader.cpp)
add_library(robosandbox_drawing_objects OBJECT
  module_entry.cpp
  render_job.cpp
  fig1.cpp
  workspace_plots.cpp
  replay_video.cpp
)
target_link_libraries(robosandbox_drawing_objects PRIVATE robosandbox::figures robosandbox::plot
  robosandbox::scene_drawing robosandbox::video)
set_target_properties(robosandbox_drawing_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
robosandbox_warnings(robosandbox_drawing_objects)
function(robosandbox_drawing_module target gl)
  add_library(${target} MODULE $<TARGET_OBJECTS:robosandbox_drawing_objects>)
  target_link_libraries(${target} PRIVATE robosandbox::figures robosandbox::plot robosandbox::scene_drawing
    robosandbox::video)
  set_target_properties(${target} PROPERTIES ROBOSANDBOX_GL ${gl}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
  target_link_options(${target} PRIVATE -Wl,-Bsymbolic -Wl,--exclude-libs,ALL)
  # every symbol resolved at link time; not in a sanitizer build, where clang leaves the sanitizers' runtime to
  # the executable that loads the module
  if(NOT ROBOSANDBOX_SANITIZE AND NOT ROBOSANDBOX_FUZZ)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION lib/robosandbox)
endfunction()
robosandbox_drawing_module(robosandbox_render_module osmesa)
if(ROBOSANDBOX_EGL)
  robosandbox_drawing_module(robosandbox_render_module_egl egl)
endif()
