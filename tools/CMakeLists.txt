# tools: thin command-line front ends.
find_package(CLI11 REQUIRED)
add_subdirectory(plot)  # robosandbox::plot, the workspace command's PNG charts (cairo)

add_executable(robosandbox
  main.cpp
  cli_values.cpp
  pose_output.cpp
  cmd_urdf.cpp
  cmd_check.cpp
  cmd_fk.cpp
  cmd_sim.cpp
  cmd_run.cpp
  cmd_render.cpp
  fig1.cpp
  scene_snapshots.cpp
  number_text.cpp
  cmd_so3.cpp
  cmd_jacobian.cpp
  cmd_velocity.cpp
  cmd_workspace.cpp
  workspace_plots.cpp
)
target_link_libraries(robosandbox PRIVATE robosandbox::robot robosandbox::sim robosandbox::scenes
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(robosandbox PRIVATE robosandbox::render)
target_link_libraries(robosandbox PRIVATE robosandbox::plot)
robosandbox_warnings(robosandbox)

if(ROBOSANDBOX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
