# robot: the model and the math. Eigen only in its interface; urdfdom and TinyXML stay private.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

add_library(robosandbox_robot STATIC
  math/pose.cpp
  model/geometry.cpp
  model/model.cpp
  model/articulation_builder.cpp
  kinematics/kinematics.cpp
  dynamics/joint_inertia.cpp
  dynamics/dynamics.cpp
  dynamics/floating_dynamics.cpp
  builtin/toy_arm.cpp
  builtin/builtin_robots.cpp
  urdf/urdf_writer.cpp
  urdf/xml_guard.cpp
  urdf/srdf_reader.cpp
  urdf/urdf_loader.cpp
  urdf/urdf_scan.cpp
  urdf/urdf_xml.cpp
  urdf/urdf_fallbacks.cpp
  model/assumed_inertials.cpp
  urdf/resource_path.cpp
  model/collision_visuals.cpp
  kinematics/lowest_point.cpp
  math/rotation.cpp
  kinematics/kinematic_chain.cpp
  kinematics/jacobian.cpp
  analysis/trig_polynomial.cpp
  analysis/symbolic_fk.cpp
  kinematics/joint_ranges.cpp
  kinematics/point_reacher.cpp
  kinematics/inverse_kinematics.cpp
  analysis/workspace.cpp
  analysis/workspace_closed_form.cpp
)
add_library(robosandbox::robot ALIAS robosandbox_robot)
target_include_directories(robosandbox_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_robot PUBLIC Eigen3::Eigen robosandbox::io PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML)
robosandbox_warnings(robosandbox_robot)
