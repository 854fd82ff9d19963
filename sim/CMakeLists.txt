# sim: a robot::Model as a Bullet (float64) multibody. Rendering, when it comes, is its own target.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

add_library(robosandbox_sim STATIC
  body_plan.cpp
  world.cpp
  rigid_bodies.cpp
  link_materials.cpp
  collision_checker.cpp
  convex_hull.cpp
  hull_solid.cpp
  dynamics_check.cpp
  contacts.cpp
  computed_torque.cpp
  joint_drives.cpp
)
add_library(robosandbox::sim ALIAS robosandbox_sim)
target_link_libraries(robosandbox_sim PUBLIC robosandbox::robot robosandbox::mesh robosandbox::world PkgConfig::BULLET)
robosandbox_warnings(robosandbox_sim)

# rendering is its own target at the top level (render/), which knows nothing of Bullet
