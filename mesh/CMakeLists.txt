# mesh: mesh files read through assimp (triangles, materials, textures) and resolved as ROS resolves them. Below
# sim/ (collision hulls) and render/ (drawing), so that simulating a mesh robot does not load the drawing module.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)

add_library(robosandbox_mesh STATIC mesh_file.cpp)
add_library(robosandbox::mesh ALIAS robosandbox_mesh)
target_include_directories(robosandbox_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_mesh PUBLIC robosandbox::robot robosandbox::image PRIVATE PkgConfig::ASSIMP)
robosandbox_warnings(robosandbox_mesh)
