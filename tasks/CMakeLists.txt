# tasks: manipulation tasks (seeded placement, a success condition, a scripted solution) run as episodes of the
# simulation, and the report of a batch of seeds.
find_package(Threads REQUIRED)
add_library(robosandbox_tasks STATIC
  task_params.cpp
  arm_script.cpp
  episode_log.cpp
  pick_cube.cpp
  peg_insertion.cpp
  stack_cube.cpp
  task_registry.cpp
  task_report.cpp
  task_batch.cpp
)
add_library(robosandbox::tasks ALIAS robosandbox_tasks)
target_include_directories(robosandbox_tasks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_tasks PUBLIC robosandbox::io robosandbox::robot robosandbox::sim robosandbox::plan robosandbox::world
  robosandbox::scenes
  Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
robosandbox_warnings(robosandbox_tasks)
