# scenes: the jobs the sandbox runs (today the built-in toy-arm job) and their outputs.
add_library(robosandbox_scenes STATIC
  atomic_file.cpp
  toy_arm_job.cpp
)
add_library(robosandbox::scenes ALIAS robosandbox_scenes)
target_link_libraries(robosandbox_scenes PUBLIC robosandbox::robot robosandbox::sim)
robosandbox_warnings(robosandbox_scenes)
