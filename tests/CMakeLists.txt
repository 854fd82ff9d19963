# One Catch2 executable per source folder; every TEST_CASE becomes its own CTest test.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(robosandbox_catch_main STATIC catch_main.cpp)
target_link_libraries(robosandbox_catch_main PUBLIC Catch2::Catch2)

# robosandbox_add_test(NAME FOLDER LIBS...): all tests/FOLDER/*.cpp linked against LIBS
function(robosandbox_add_test name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE robosandbox_catch_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    ROBOSANDBOX_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
    ROBOSANDBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROBOSANDBOX_CLI="$<TARGET_FILE:robosandbox>")
  robosandbox_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${folder}: ")
endfunction()

robosandbox_add_test(io_tests io robosandbox::io)
robosandbox_add_test(robot_tests robot robosandbox::robot)
if(TARGET robosandbox::sim)
  robosandbox_add_test(sim_tests sim robosandbox::sim)
endif()
robosandbox_add_test(plan_tests plan robosandbox::plan robosandbox::scenes)
robosandbox_add_test(control_tests control robosandbox::control)
robosandbox_add_test(tasks_tests tasks robosandbox::tasks)
robosandbox_add_test(image_tests image robosandbox::image robosandbox::video)
robosandbox_add_test(scenes_tests scenes robosandbox::scenes nlohmann_json::nlohmann_json)
if(TARGET robosandbox)
  robosandbox_add_test(tools_tests tools nlohmann_json::nlohmann_json Eigen3::Eigen)
  add_dependencies(tools_tests robosandbox)
endif()

if(TARGET robosandbox::render AND TARGET robosandbox)
  find_package(JPEG REQUIRED)  # the texture tests write a JPEG
  robosandbox_add_test(render_tests render robosandbox::figures robosandbox::scenes nlohmann_json::nlohmann_json
    JPEG::JPEG)
  target_sources(render_tests PRIVATE tools/cli_runner.cpp ${PROJECT_SOURCE_DIR}/drawing/fig1.cpp)
  target_link_libraries(render_tests PRIVATE robosandbox::scene_drawing)
  add_dependencies(render_tests robosandbox)
endif()

# tests/kdl: forward kinematics and Jacobians against orocos-KDL, a test-only dependency
include(${PROJECT_SOURCE_DIR}/tools/bench/find_kdl.cmake)  # PkgConfig::KDL
robosandbox_add_test(kdl_tests kdl robosandbox::robot PkgConfig::KDL)

# layering: what each folder may include (the targets' links enforce the rest at build time)
function(robosandbox_layering name dir bad)
  add_test(NAME "layering: ${name}" COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/${dir} "-DBAD=${bad}"
    "-DWHAT=${name}" "-DFILES=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
endfunction()
set(bullet_or_gl "Bullet|btBullet|LinearMath|BulletDynamics|BulletCollision|GL/|osmesa")
robosandbox_layering("io includes nothing of the project but io" io "\"(robot|mesh|world|sim|render|image|scenes|drawing|tools)/")
robosandbox_layering("image includes nothing of the project but image" image
  "\"(io|robot|mesh|world|sim|render|scenes|drawing|tools)/")
robosandbox_layering("robot includes nothing from Bullet, OpenGL, sim, render, scenes or tools" robot
  "(${bullet_or_gl}|\"(mesh|world|sim|render|image|scenes|drawing|tools)/)")
# inside robot/: math below the model, the model below URDF and kinematics, dynamics and analysis above them
robosandbox_layering("robot's math includes nothing of robot but math" robot/math
  "\"robot/(model|urdf|builtin|kinematics|dynamics|analysis)/")
robosandbox_layering("robot's model includes only robot's math and model" robot/model
  "\"robot/(urdf|builtin|kinematics|dynamics|analysis)/")
robosandbox_layering("robot's URDF reading and writing includes only robot's math, model and URDF" robot/urdf
  "\"robot/(builtin|kinematics|dynamics|analysis)/")
robosandbox_layering("robot's built-in robots include nothing of kinematics, dynamics or analysis" robot/builtin
  "\"robot/(kinematics|dynamics|analysis)/")
robosandbox_layering("robot's kinematics includes only robot's math, model and kinematics" robot/kinematics
  "\"robot/(urdf|builtin|dynamics|analysis)/")
robosandbox_layering("robot's dynamics includes nothing of URDF, built-in robots or analysis" robot/dynamics
  "\"robot/(urdf|builtin|analysis)/")
robosandbox_layering("robot's analysis includes nothing of URDF, built-in robots or dynamics" robot/analysis
  "\"robot/(urdf|builtin|dynamics)/")
robosandbox_layering("sim includes nothing from OpenGL, render, scenes or tools" sim
  "(GL/|osmesa|\"(render|image|scenes|drawing|tools|plan|tasks)/)")
robosandbox_layering("plan includes nothing from Bullet, OpenGL, render, scenes or tools" plan
  "(Bullet|bt[A-Z]|GL/|osmesa|\"(render|image|scenes|drawing|tools)/)")
robosandbox_layering("tasks includes nothing from Bullet, OpenGL, render or tools, and of scenes only the logs" tasks
  "(Bullet|bt[A-Z]|GL/|osmesa|\"(render|image|drawing|tools)/|\"scenes/(batch|builtin|drive|pose_log_reader|robot|scene|snapshots|trajectory|yaml))")
robosandbox_layering("scenes include nothing from tasks" scenes "\"tasks/")
robosandbox_layering("control includes nothing from Bullet, OpenGL, render, scenes, tasks or tools" control
  "(Bullet|bt[A-Z]|GL/|osmesa|\"(render|image|drawing|scenes|tasks|tools)/)")
add_test(NAME "layering: the renderer core includes nothing from Bullet, sim, scenes, tools or the figures"
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/render
  "-DBAD=(Bullet|btBullet|LinearMath|\"(sim|scenes|tools|render/figures)/)" "-DWHAT=the renderer core"
  "-DEXCLUDE=/render/figures/" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
robosandbox_layering("the figures include nothing from Bullet, OpenGL, sim, scenes or tools" render/figures
  "(${bullet_or_gl}|\"(sim|scenes|tools)/)")
robosandbox_layering("the scene schema includes nothing from Bullet or sim" scenes "(Bullet|btBullet|\"sim/)"
  scene_def.h scene_def.cpp yaml_fields.h yaml_fields.cpp scene_loader.h scene_loader.cpp scene_sections.h
  scene_bodies.cpp scene_cases.cpp scene_check.cpp snapshots.h snapshots.cpp trajectory.h trajectory.cpp
  robot_source.h robot_source.cpp builtin_scene.h pose_log.h pose_log.cpp pose_log_reader.h pose_log_reader.cpp)
robosandbox_layering("mesh includes nothing of the project but io, image and robot" mesh
  "(${bullet_or_gl}|\"(sim|render|scenes|drawing|tools|world)/)")
robosandbox_layering("world includes nothing of the project but robot" world
  "(${bullet_or_gl}|\"(io|image|mesh|sim|render|scenes|drawing|tools)/)")
robosandbox_layering("plot includes nothing of the project but io and image" plot
  "\"(robot|sim|render|scenes|tools)/")
robosandbox_layering("the drawing module and the drawing of scenes include nothing from Bullet, sim or tools" drawing
  "(Bullet|btBullet|\"(sim|tools)/)")
if(TARGET robosandbox_render_module)
  add_test(NAME "layering: the built drawing module holds no Bullet or sim symbol"
    COMMAND ${CMAKE_COMMAND} -DMODULE=$<TARGET_FILE:robosandbox_render_module>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_module_symbols.cmake)
endif()
if(TARGET robosandbox_render_module_egl)
  add_test(NAME "layering: the built EGL drawing module holds no Bullet or sim symbol"
    COMMAND ${CMAKE_COMMAND} -DMODULE=$<TARGET_FILE:robosandbox_render_module_egl>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_module_symbols.cmake)
endif()

# packaging: the installed tree works from any folder
add_test(NAME "install: an installed robosandbox runs its default job and an example scene from any folder"
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_check
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)

# a machine with only what `bash tools/install_deps.sh` installs: configure goes on without the tests' packages
# and the default job builds and passes (not in the sanitizer build, whose compiler and flags it would not share)
if(NOT ROBOSANDBOX_SANITIZE)
  add_test(NAME "install: without the tests' packages, configure reports tests and benchmarks off and the default job passes"
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${CMAKE_CURRENT_BINARY_DIR}/configure_without
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_configure_without.cmake)
  set_tests_properties("install: without the tests' packages, configure reports tests and benchmarks off and the default job passes"
    PROPERTIES TIMEOUT 2400)
endif()

# tests/python: the Python package, each test file a CTest test of its own (pytest), and the examples run as a
# user runs them; test_stub.py compares the type stubs with the module both ways and runs mypy on the examples
if(TARGET robosandbox_python)
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "ROBOSANDBOX_CLI=$<TARGET_FILE:robosandbox>"
    "PYTHONDONTWRITEBYTECODE=1")
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t ${python_tests})
    get_filename_component(stem ${t} NAME_WE)
    add_test(NAME "python: ${stem}" COMMAND ${ROBOSANDBOX_PYTHON} -m pytest -q -p no:cacheprovider ${t})
    set_tests_properties("python: ${stem}" PROPERTIES ENVIRONMENT "${python_env}")
  endforeach()
  file(GLOB python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.py)
  foreach(e ${python_examples})
    get_filename_component(stem ${e} NAME_WE)
    add_test(NAME "python example: ${stem}" COMMAND ${ROBOSANDBOX_PYTHON} ${e} ${CMAKE_CURRENT_BINARY_DIR}/examples_out/${stem}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties("python example: ${stem}" PROPERTIES ENVIRONMENT "${python_env}")
  endforeach()
endif()
robosandbox_layering("the Python module includes nothing from tools" python "\"tools/")

# tests/tools/test_*.py: the command line driven as whole processes (kill -9 mid-batch, a Slurm array), one CTest
# test per file (pytest); a file named *slurm* carries the label `slurm`
if(ROBOSANDBOX_PYTHON)
  file(GLOB process_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_*.py)
  foreach(t ${process_tests})
    get_filename_component(stem ${t} NAME_WE)
    add_test(NAME "tools: ${stem}" COMMAND ${ROBOSANDBOX_PYTHON} -m pytest -q -p no:cacheprovider ${t}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties("tools: ${stem}" PROPERTIES TIMEOUT 900 ENVIRONMENT
      "ROBOSANDBOX_CLI=$<TARGET_FILE:robosandbox>;ROBOSANDBOX_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
    if(stem MATCHES "slurm")
      set_tests_properties("tools: ${stem}" PROPERTIES LABELS slurm)
    endif()
  endforeach()
endif()


# the fuzz targets (tools/fuzz) run once on each seed of their corpus and on every input that once failed
set(fuzz_seeds_urdf ${PROJECT_SOURCE_DIR}/assets/*.urdf ${PROJECT_SOURCE_DIR}/tools/fuzz/corpus/urdf/*)
set(fuzz_seeds_scene ${PROJECT_SOURCE_DIR}/scenes/examples/*.yaml)
set(fuzz_seeds_value ${PROJECT_SOURCE_DIR}/tools/fuzz/corpus/value/*)
foreach(target urdf scene value)
  file(GLOB inputs CONFIGURE_DEPENDS ${fuzz_seeds_${target}} ${PROJECT_SOURCE_DIR}/tools/fuzz/regressions/${target}/*)
  add_test(NAME "fuzz: the ${target} target passes its seeds and every input that once failed"
    COMMAND fuzz_${target} ${inputs})
endforeach()

# the viewer's frame report in headless Chromium, through the frame-rate benchmark's own driver (the rate itself
# is the benchmark's: tools/bench/viewer_fps.py)
find_program(CHROMIUM chromium)
if(ROBOSANDBOX_PYTHON AND CHROMIUM)
  foreach(aa on off)
    add_test(NAME "render: the viewer in headless Chromium reports the timing of 60 frames it plays, multisampling ${aa}"
      COMMAND ${ROBOSANDBOX_PYTHON} ${PROJECT_SOURCE_DIR}/tools/bench/viewer_fps.py --cli $<TARGET_FILE:robosandbox>
      --chromium ${CHROMIUM} --frames 60 --target-fps 0 --aa ${aa})
  endforeach()
endif()
