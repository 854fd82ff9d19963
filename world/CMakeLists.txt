# world: the plain description of what is simulated and drawn beside the robot (free bodies, the ground), shared
# by sim/, render/, scenes/, the tools and Python. Header-only data on robot/'s geometry and poses.
add_library(robosandbox_world INTERFACE)
add_library(robosandbox::world ALIAS robosandbox_world)
target_include_directories(robosandbox_world INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_world INTERFACE robosandbox::robot)
