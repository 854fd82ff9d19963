cmake_minimum_required(VERSION 3.22)
project(robosandbox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROBOSANDBOX_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# a sanitizer build (docs/sanitizers.md): -DROBOSANDBOX_SANITIZE=address,undefined instruments every target and
# links the sanitizers' runtimes; with clang, -DROBOSANDBOX_FUZZ=ON also instruments the code for libFuzzer's
# coverage and builds the fuzz targets of tools/fuzz
set(ROBOSANDBOX_SANITIZE "" CACHE STRING "sanitizers to build with (-fsanitize=...), e.g. address,undefined")
option(ROBOSANDBOX_FUZZ "Build the libFuzzer targets in tools/fuzz (clang)" OFF)
if(ROBOSANDBOX_SANITIZE)
  add_compile_options(-fsanitize=${ROBOSANDBOX_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ROBOSANDBOX_SANITIZE})
endif()
if(ROBOSANDBOX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROBOSANDBOX_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# math functions never report through errno here, which lets the compiler pair sin and cos into one sincos call
add_compile_options(-fno-math-errno)
# the libraries also go into the render module (tools/), which is loaded at run time: position-independent code,
# with calls inside the project bound and inlined as in an executable
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(ompl 1.5 REQUIRED)  # motion planning (plan/); Debian's libompl-dev

# What the tests and the benchmarks need beyond the build itself (tools/install_deps.sh --tests): Catch2 2 and KDL
# for the tests (and pytest where the Python package is built), Google Benchmark and KDL for the benchmarks.
# Looked for quietly: where something is missing, the build goes on without them (see the end of this file).
find_package(Catch2 2 QUIET)
find_package(benchmark QUIET)
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/bench/find_kdl.cmake)  # PkgConfig::KDL, where KDL is installed

# warnings for the project's own targets
function(robosandbox_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic)
  if(ROBOSANDBOX_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_subdirectory(io)
add_subdirectory(image)
add_subdirectory(robot)
add_subdirectory(mesh)
add_subdirectory(world)
add_subdirectory(sim)
add_subdirectory(plan)  # motion planning on OMPL, over sim's collision checker
add_subdirectory(control)  # arm controllers at a control rate over the joint drives
add_subdirectory(tasks)  # manipulation tasks as seeded episodes, and their reports
add_subdirectory(plot)  # charts (cairo): the workspace plots and the scenes' plots
add_subdirectory(render)
add_subdirectory(scenes)
add_subdirectory(drawing)
add_subdirectory(tools)
option(ROBOSANDBOX_BUILD_PYTHON "Build the Python package where pybind11 and Python's headers are installed" ON)
if(ROBOSANDBOX_BUILD_PYTHON)
  add_subdirectory(python)  # the Python package, where pybind11 is installed
endif()

# Unless given on the command line, the tests and the benchmarks are built where every package they need is
# installed; otherwise one line names what is missing. The choice is made again at every configure, so that
# installing the packages later and configuring again builds them.
set(robosandbox_tests_missing "")
if(NOT Catch2_FOUND)
  list(APPEND robosandbox_tests_missing "Catch2 2")
endif()
if(NOT TARGET PkgConfig::KDL)
  list(APPEND robosandbox_tests_missing "KDL (orocos-kdl, kdl_parser)")
endif()
if(ROBOSANDBOX_PYTHON)
  execute_process(COMMAND ${ROBOSANDBOX_PYTHON} -c "import pytest" RESULT_VARIABLE robosandbox_pytest_status
    OUTPUT_QUIET ERROR_QUIET)
  if(NOT robosandbox_pytest_status EQUAL 0)
    list(APPEND robosandbox_tests_missing "pytest for ${ROBOSANDBOX_PYTHON}")
  endif()
endif()
set(robosandbox_bench_missing "")
if(NOT benchmark_FOUND)
  list(APPEND robosandbox_bench_missing "Google Benchmark")
endif()
if(NOT TARGET PkgConfig::KDL)
  list(APPEND robosandbox_bench_missing "KDL (orocos-kdl, kdl_parser)")
endif()
foreach(part TESTS BENCH)
  string(TOLOWER ${part} part_lower)
  if(NOT DEFINED ROBOSANDBOX_BUILD_${part})
    set(ROBOSANDBOX_BUILD_${part} OFF)
    if(PROJECT_IS_TOP_LEVEL AND NOT robosandbox_${part_lower}_missing)
      set(ROBOSANDBOX_BUILD_${part} ON)
    endif()
  endif()
endforeach()
set(robosandbox_summary "robosandbox: tests ${ROBOSANDBOX_BUILD_TESTS}, benchmarks ${ROBOSANDBOX_BUILD_BENCH}")
list(REMOVE_DUPLICATES robosandbox_tests_missing)
set(robosandbox_missing ${robosandbox_tests_missing} ${robosandbox_bench_missing})
list(REMOVE_DUPLICATES robosandbox_missing)
if(robosandbox_missing AND PROJECT_IS_TOP_LEVEL AND NOT (ROBOSANDBOX_BUILD_TESTS AND ROBOSANDBOX_BUILD_BENCH))
  string(REPLACE ";" ", " robosandbox_missing_text "${robosandbox_missing}")
  string(APPEND robosandbox_summary
    " (missing: ${robosandbox_missing_text}; `bash tools/install_deps.sh --tests` installs them)")
endif()
message(STATUS "${robosandbox_summary}")

if(ROBOSANDBOX_BUILD_BENCH)
  add_subdirectory(tools/bench)
endif()
if(ROBOSANDBOX_BUILD_TESTS OR ROBOSANDBOX_FUZZ)
  add_subdirectory(tools/fuzz)
endif()
if(ROBOSANDBOX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# `cmake --install build --prefix P`: P/bin/robosandbox, the drawing module it loads in P/lib/robosandbox, and
# the robots and example scenes in P/share/robosandbox
include(GNUInstallDirs)
install(TARGETS robosandbox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robosandbox/assets)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/scenes/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/robosandbox/scenes)
file(GLOB robosandbox_example_scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes/examples/*.yaml)
install(FILES ${robosandbox_example_scenes} DESTINATION ${CMAKE_INSTALL_DATADIR}/robosandbox/scenes/examples)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
