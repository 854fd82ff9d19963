# tools/fuzz: fuzz targets for the parsers that read what users write: the URDF loader, the scene loader and the
# value grammar. With ROBOSANDBOX_FUZZ (clang) they are libFuzzer programs (tools/fuzz/run_fuzzers.sh runs them
# from a seed corpus of the project's robots and scenes); otherwise each is linked with replay_main.cpp, which
# runs the target once per file named on its command line, and the tests run them on the seeds and on every
# input that once failed (tools/fuzz/regressions/TARGET/).
foreach(target urdf scene value)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  if(ROBOSANDBOX_FUZZ)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${target} PRIVATE replay_main.cpp)
  endif()
  robosandbox_warnings(fuzz_${target})
endforeach()
target_link_libraries(fuzz_urdf PRIVATE robosandbox::robot)
target_link_libraries(fuzz_scene PRIVATE robosandbox::scene_schema)
target_link_libraries(fuzz_value PRIVATE robosandbox::io)
