# python: the robosandbox Python package, a pybind11 module over the libraries the CLI uses (robot, sim, scenes,
# render) and a little Python of its own (python/robosandbox). Built where pybind11 and Python's headers are
# installed (tools/install_deps.sh): build/python/robosandbox is then an importable package
# (PYTHONPATH=build/python), and `cmake --install` puts it in lib/python3/dist-packages.
# Debian's own interpreter, where Debian's numpy is, unless one is given (-DPython_EXECUTABLE=...)
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "robosandbox: Python package OFF (needs pybind11-dev and python3-dev)")
  return()
endif()
message(STATUS "robosandbox: Python package ON (${Python_EXECUTABLE})")

set(ROBOSANDBOX_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/robosandbox CACHE INTERNAL "the built Python package")
set(ROBOSANDBOX_PYTHON ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the Python package is built for")
pybind11_add_module(robosandbox_python MODULE
  src/module.cpp
  src/errors.cpp
  src/pose_bindings.cpp
  src/model_bindings.cpp
  src/builder_bindings.cpp
  src/kinematics_bindings.cpp
  src/ik_bindings.cpp
  src/collision_bindings.cpp
  src/plan_bindings.cpp
  src/sim_bindings.cpp
  src/render_bindings.cpp
  src/scene_bindings.cpp
  src/task_bindings.cpp
  src/control_bindings.cpp
)
set_target_properties(robosandbox_python PROPERTIES OUTPUT_NAME _robosandbox
  LIBRARY_OUTPUT_DIRECTORY ${ROBOSANDBOX_PYTHON_DIR})
target_include_directories(robosandbox_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(robosandbox_python PRIVATE robosandbox::robot robosandbox::sim robosandbox::plan robosandbox::control robosandbox::tasks robosandbox::scenes
  robosandbox::scene_drawing robosandbox::render robosandbox::image)
target_link_options(robosandbox_python PRIVATE -Wl,--exclude-libs,ALL)
robosandbox_warnings(robosandbox_python)

# the package's Python files beside the module
foreach(f __init__.py __init__.pyi py.typed _arguments.py poselog.py poselog.pyi _robosandbox/__init__.pyi
    _robosandbox/so3.pyi)
  configure_file(robosandbox/${f} ${ROBOSANDBOX_PYTHON_DIR}/${f} COPYONLY)
endforeach()
# the interpreter the module is built for (robosandbox/_build.py: an import from another one fails with one line
# naming it) and build/robosandbox-python, that interpreter with the package on its path, whatever `python3` is
# first on PATH
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sys; print(sys.prefix)"
  OUTPUT_VARIABLE ROBOSANDBOX_PYTHON_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE)
set(ROBOSANDBOX_PYTHON_LAUNCHER ${PROJECT_BINARY_DIR}/robosandbox-python CACHE INTERNAL
  "the build tree's Python launcher")
configure_file(robosandbox/_build.py.in ${ROBOSANDBOX_PYTHON_DIR}/_build.py @ONLY)
configure_file(robosandbox-python.in ${ROBOSANDBOX_PYTHON_LAUNCHER} @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

install(TARGETS robosandbox_python LIBRARY DESTINATION lib/python3/dist-packages/robosandbox)
install(FILES robosandbox/__init__.py robosandbox/__init__.pyi robosandbox/py.typed robosandbox/_arguments.py
  robosandbox/poselog.py robosandbox/poselog.pyi ${ROBOSANDBOX_PYTHON_DIR}/_build.py
  DESTINATION lib/python3/dist-packages/robosandbox)
install(FILES robosandbox/_robosandbox/__init__.pyi robosandbox/_robosandbox/so3.pyi
  DESTINATION lib/python3/dist-packages/robosandbox/_robosandbox)
