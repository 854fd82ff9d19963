cmake_minimum_required(VERSION 3.22)
project(robosandbox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROBOSANDBOX_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(ROBOSANDBOX_BUILD_BENCH "Build the benchmarks in tools/bench (needs Google Benchmark and KDL)" OFF)
option(ROBOSANDBOX_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

# math functions never report through errno here, which lets the compiler pair sin and cos into one sincos call
add_compile_options(-fno-math-errno)
# the libraries also go into the render module (tools/), which is loaded at run time: position-independent code,
# with calls inside the project bound and inlined as in an executable
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

# warnings for the project's own targets
function(robosandbox_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic)
  if(ROBOSANDBOX_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_subdirectory(io)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(image)
add_subdirectory(render)
add_subdirectory(scenes)
add_subdirectory(tools)

if(ROBOSANDBOX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
