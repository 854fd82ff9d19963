# tools: thin command-line front ends.
find_package(CLI11 REQUIRED)

add_executable(robosandbox
  main.cpp
  cli_checks.cpp
  cli_values.cpp
  pose_output.cpp
  cmd_urdf.cpp
  cmd_check.cpp
  cmd_fk.cpp
  cmd_ik.cpp
  cmd_collide.cpp
  cmd_plan.cpp
  cmd_task.cpp
  scene_robot.cpp
  cmd_sim.cpp
  cmd_run.cpp
  cmd_render.cpp
  number_text.cpp
  cmd_so3.cpp
  cmd_jacobian.cpp
  cmd_velocity.cpp
  cmd_dynamics.cpp
  cmd_workspace.cpp
  cmd_replay.cpp
  cmd_gltf.cpp
  cmd_view.cpp
  case_gltf.cpp
  mesh_check.cpp
  scene_summary.cpp
  case_replay.cpp
  render_module_loader.cpp
  executable_folder.cpp
  stop_signals.cpp
)
target_link_libraries(robosandbox PRIVATE robosandbox::robot robosandbox::sim robosandbox::plan robosandbox::tasks robosandbox::scenes
  CLI11::CLI11 nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# the drawing module (drawing/), built with the executable and loaded from its folder
add_dependencies(robosandbox robosandbox_render_module)
if(TARGET robosandbox_render_module_egl)
  add_dependencies(robosandbox robosandbox_render_module_egl)
endif()
robosandbox_warnings(robosandbox)
# where `task` looks for example-robot-data's panda when ROBOSANDBOX_ROBOTS is not set
target_compile_definitions(robosandbox PRIVATE ROBOSANDBOX_DEFAULT_ROBOTS="${PROJECT_SOURCE_DIR}/../shared/robots")

# the viewer of `robosandbox view`, read at run time from viewer/ beside the executable: its player page and the
# three.js modules it embeds, copied from tools/npm (tools/install_deps.sh installs the npm package three there)
# when they are there; the command says what to run when they are not
set(robosandbox_three ${PROJECT_SOURCE_DIR}/tools/npm/node_modules/three)
set(robosandbox_viewer ${CMAKE_CURRENT_BINARY_DIR}/viewer)
configure_file(viewer/player.html ${robosandbox_viewer}/player.html COPYONLY)
foreach(f build/three.module.js build/three.core.js examples/jsm/loaders/GLTFLoader.js
    examples/jsm/controls/OrbitControls.js examples/jsm/utils/BufferGeometryUtils.js
    examples/jsm/utils/SkeletonUtils.js LICENSE package.json)
  if(EXISTS ${robosandbox_three}/${f})
    configure_file(${robosandbox_three}/${f} ${robosandbox_viewer}/three/${f} COPYONLY)
  endif()
endforeach()
include(GNUInstallDirs)
install(DIRECTORY ${robosandbox_viewer}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robosandbox/viewer)

