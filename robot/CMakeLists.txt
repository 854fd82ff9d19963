# robot: the model and the math. Eigen only in its interface; urdfdom and TinyXML stay private.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

add_library(robosandbox_robot STATIC
  pose.cpp
  geometry.cpp
  model.cpp
  articulation_builder.cpp
  kinematics.cpp
  joint_inertia.cpp
  dynamics.cpp
  floating_dynamics.cpp
  toy_arm.cpp
  builtin_robots.cpp
  urdf_writer.cpp
  xml_guard.cpp
  urdf_loader.cpp
  urdf_scan.cpp
  urdf_xml.cpp
  urdf_fallbacks.cpp
  assumed_inertials.cpp
  resource_path.cpp
  collision_visuals.cpp
  lowest_point.cpp
  rotation.cpp
  kinematic_chain.cpp
  jacobian.cpp
  trig_polynomial.cpp
  symbolic_fk.cpp
  joint_ranges.cpp
  point_reacher.cpp
  workspace.cpp
  workspace_closed_form.cpp
)
add_library(robosandbox::robot ALIAS robosandbox_robot)
target_include_directories(robosandbox_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_robot PUBLIC Eigen3::Eigen robosandbox::io PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML)
robosandbox_warnings(robosandbox_robot)
