# tools: thin command-line front ends.
find_package(CLI11 REQUIRED)

add_executable(robosandbox
  main.cpp
  cli_values.cpp
  pose_output.cpp
  cmd_urdf.cpp
  cmd_check.cpp
  cmd_fk.cpp
  cmd_sim.cpp
  cmd_run.cpp
)
target_link_libraries(robosandbox PRIVATE robosandbox::robot robosandbox::sim robosandbox::scenes
  CLI11::CLI11 nlohmann_json::nlohmann_json)
robosandbox_warnings(robosandbox)

if(ROBOSANDBOX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
