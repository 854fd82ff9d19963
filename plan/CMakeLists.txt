# plan: motion planning in joint space on OMPL, over the simulation's collision checker and the robot's IK.
add_library(robosandbox_plan STATIC
  motion_planner.cpp
  time_parameterization.cpp
)
add_library(robosandbox::plan ALIAS robosandbox_plan)
target_include_directories(robosandbox_plan PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(robosandbox_plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(robosandbox_plan PUBLIC robosandbox::robot robosandbox::sim PRIVATE ${OMPL_LIBRARIES})
robosandbox_warnings(robosandbox_plan)
