# control: ManiSkill's arm controllers (pd_joint_pos, pd_joint_delta_pos, pd_ee_delta_pose and a gripper) at a
# control rate, over sim's joint drives and robot's inverse kinematics.
add_library(robosandbox_control STATIC
  arm_controller.cpp
)
add_library(robosandbox::control ALIAS robosandbox_control)
target_include_directories(robosandbox_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_control PUBLIC robosandbox::robot robosandbox::sim)
robosandbox_warnings(robosandbox_control)
