# scenes: the jobs the sandbox runs (today the built-in toy-arm job) and their outputs.
# the default job's scene file, compiled in so that `robosandbox run` needs no file at run time
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/toy_arm_fig2.yaml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/toy_arm_fig2.yaml FIG2_SCENE_TEXT)
configure_file(builtin_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scene.cpp @ONLY)

add_library(robosandbox_scenes STATIC
  log_files.cpp
  scene_def.cpp
  yaml_fields.cpp
  scene_loader.cpp
  scene_bodies.cpp
  scene_cases.cpp
  scene_check.cpp
  toy_arm_job.cpp
  pose_log.cpp
  trajectory.cpp
  scene_runner.cpp
  robot_source.cpp
  batch_runner.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scene.cpp
)
add_library(robosandbox::scenes ALIAS robosandbox_scenes)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
target_link_libraries(robosandbox_scenes PRIVATE yaml-cpp)
target_link_libraries(robosandbox_scenes PRIVATE Threads::Threads)
target_link_libraries(robosandbox_scenes PUBLIC robosandbox::io robosandbox::robot robosandbox::sim)
robosandbox_warnings(robosandbox_scenes)
