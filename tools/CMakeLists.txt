# tools: thin command-line front ends.
find_package(CLI11 REQUIRED)

add_executable(robosandbox
  main.cpp
  cli_checks.cpp
  cli_values.cpp
  pose_output.cpp
  cmd_urdf.cpp
  cmd_check.cpp
  cmd_fk.cpp
  cmd_sim.cpp
  cmd_run.cpp
  cmd_render.cpp
  number_text.cpp
  cmd_so3.cpp
  cmd_jacobian.cpp
  cmd_velocity.cpp
  cmd_dynamics.cpp
  cmd_workspace.cpp
  cmd_replay.cpp
  cmd_gltf.cpp
  scene_summary.cpp
  render_module_loader.cpp
)
target_link_libraries(robosandbox PRIVATE robosandbox::robot robosandbox::sim robosandbox::scenes
  CLI11::CLI11 nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# the drawing (OSMesa, LLVM, assimp, cairo), loaded by the executable from its own folder when a command first
# draws something (render_module.h); building the executable builds it
add_library(robosandbox_render_module MODULE
  render_module_entry.cpp
  render_job.cpp
  fig1.cpp
  mesh_check.cpp
  workspace_plots.cpp
  replay_video.cpp
)
target_link_libraries(robosandbox_render_module PRIVATE robosandbox::figures robosandbox::plot robosandbox::scene_drawing
  robosandbox::video)
set_target_properties(robosandbox_render_module PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_options(robosandbox_render_module PRIVATE -Wl,--no-undefined -Wl,-Bsymbolic -Wl,--exclude-libs,ALL)
robosandbox_warnings(robosandbox_render_module)
add_dependencies(robosandbox robosandbox_render_module)
robosandbox_warnings(robosandbox)

if(ROBOSANDBOX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
