# tools/bench: Google Benchmark measurements of the real code paths, with KDL as a reference (benchmark-only
# dependency). Built where Google Benchmark and KDL are installed (the top-level CMakeLists.txt), or with -DROBOSANDBOX_BUILD_BENCH=ON; run
# build/tools/bench/robosandbox_bench.
find_package(benchmark REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/find_kdl.cmake)  # PkgConfig::KDL

add_executable(robosandbox_bench
  bench_main.cpp
  alloc_counter.cpp
  kinematics_bench.cpp
  kdl_bench.cpp
  world_bench.cpp
  batch_bench.cpp
  render_bench.cpp
  mujoco_bench.cpp
  mujoco_step_bench.cpp
  jacobian_bench.cpp
  ik_bench.cpp
  collision_bench.cpp
  plan_bench.cpp
  task_bench.cpp
  bench_robots.cpp
  dynamics_bench.cpp
  load_bench.cpp
  video_bench.cpp
  ${PROJECT_SOURCE_DIR}/drawing/replay_video.cpp
)
target_link_libraries(robosandbox_bench PRIVATE robosandbox::robot robosandbox::sim robosandbox::plan robosandbox::tasks robosandbox::scenes benchmark::benchmark
  PkgConfig::KDL)
target_link_libraries(robosandbox_bench PRIVATE robosandbox::render robosandbox::scene_drawing robosandbox::video)
# the load benchmark's floor: urdfdom and assimp called directly
pkg_check_modules(BENCH_URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(BENCH_ASSIMP REQUIRED IMPORTED_TARGET assimp)
target_link_libraries(robosandbox_bench PRIVATE PkgConfig::BENCH_URDFDOM PkgConfig::BENCH_ASSIMP)
target_compile_definitions(robosandbox_bench PRIVATE ROBOSANDBOX_CLI="$<TARGET_FILE:robosandbox>")
add_dependencies(robosandbox_bench robosandbox)
target_compile_definitions(robosandbox_bench PRIVATE ROBOSANDBOX_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  ROBOSANDBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
robosandbox_warnings(robosandbox_bench)
# MuJoCo, a reference for the renderer and the step (mujoco_bench.cpp, mujoco_step_bench.cpp), where installed:
# only its header is compiled in, the library is opened at run time
find_package(mujoco QUIET)
if(mujoco_FOUND)
  target_compile_definitions(robosandbox_bench PRIVATE ROBOSANDBOX_BENCH_MUJOCO=1)
  target_include_directories(robosandbox_bench PRIVATE
    $<TARGET_PROPERTY:mujoco::mujoco,INTERFACE_INCLUDE_DIRECTORIES>)
endif()
