# scenes: the jobs the sandbox runs (today the built-in toy-arm job) and their outputs.
# the default job's scene file, compiled in so that `robosandbox run` needs no file at run time
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/toy_arm_fig2.yaml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/examples/toy_arm_fig2.yaml FIG2_SCENE_TEXT)
configure_file(builtin_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scene.cpp @ONLY)

# the scene schema: scene files read and checked against their robot, into plain definitions (scene_def.h), and
# the pose log's format, written and read back.
# It knows nothing of the simulation, so that the drawing module can take a scene's cameras and bodies.
add_library(robosandbox_scene_schema STATIC
  scene_def.cpp
  yaml_fields.cpp
  scene_loader.cpp
  scene_bodies.cpp
  scene_cases.cpp
  scene_check.cpp
  scene_writer.cpp
  snapshots.cpp
  trajectory.cpp
  robot_source.cpp
  pose_log.cpp
  pose_log_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scene.cpp
)
add_library(robosandbox::scene_schema ALIAS robosandbox_scene_schema)
find_package(yaml-cpp REQUIRED)
target_link_libraries(robosandbox_scene_schema PUBLIC robosandbox::io robosandbox::robot robosandbox::world PRIVATE yaml-cpp)
robosandbox_warnings(robosandbox_scene_schema)

# the runner and the batch: scenes simulated, their logs and summaries written
add_library(robosandbox_scenes STATIC
  log_files.cpp
  scene_runner.cpp
  summary_fields.cpp
  drive_expectation.cpp
  batch_plan.cpp
  batch_loading.cpp
  batch_runner.cpp
  batch_spool.cpp
  batch_sources.cpp
)
add_library(robosandbox::scenes ALIAS robosandbox_scenes)
find_package(Threads REQUIRED)
target_link_libraries(robosandbox_scenes PUBLIC robosandbox::scene_schema robosandbox::sim PRIVATE Threads::Threads nlohmann_json::nlohmann_json)
robosandbox_warnings(robosandbox_scenes)

