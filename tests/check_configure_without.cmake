# Configures the project into BUILD with the packages that only the tests and the benchmarks need hidden, as on a
# machine that has only what `bash tools/install_deps.sh` installs, in two states:
#   1. none of them: no Catch2, Google Benchmark, KDL or MuJoCo, and no pytest;
#   2. Google Benchmark as this Debian image ships it, but neither KDL nor MuJoCo.
# In each state configure must succeed, report the tests and the benchmarks OFF on one line that names what is
# missing and the command that installs it, build the `robosandbox` target and run the default job to PASS.
# KDL is hidden from pkg-config (a search path of copies of its .pc files, less orocos-kdl.pc and kdl_parser.pc), the CMake-config
# packages with CMAKE_DISABLE_FIND_PACKAGE_<name>, pytest with a package of that name on PYTHONPATH that fails
# to import. The second state reconfigures the same folder from a fresh cache, so its build reuses the first's
# objects.
#   cmake -DSOURCE=DIR -DBUILD=DIR -P check_configure_without.cmake
cmake_minimum_required(VERSION 3.22)  # the policies of the project itself (IN_LIST, --fresh)
foreach(var SOURCE BUILD)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_configure_without.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${BUILD})
file(MAKE_DIRECTORY ${BUILD}/pkgconfig ${BUILD}/no_pytest/pytest)

# pkg-config's own search path, less the hidden packages' .pc files
find_program(PKG_CONFIG_EXECUTABLE pkg-config REQUIRED)
execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --variable pc_path pkg-config OUTPUT_VARIABLE pc_path
  OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE ":" ";" pc_dirs "${pc_path}")
set(hidden_pc orocos-kdl.pc kdl_parser.pc mujoco.pc benchmark.pc catch2.pc)
foreach(dir ${pc_dirs})
  file(GLOB pcs ${dir}/*.pc)
  foreach(pc ${pcs})
    get_filename_component(name ${pc} NAME)
    if(NOT name IN_LIST hidden_pc AND NOT EXISTS ${BUILD}/pkgconfig/${name})
      # a copy, with the folder it came from written in where it names its own (prefix=${pcfiledir}/../..)
      file(READ ${pc} text)
      string(REPLACE "\${pcfiledir}" "${dir}" text "${text}")
      file(WRITE ${BUILD}/pkgconfig/${name} "${text}")
    endif()
  endforeach()
endforeach()
file(WRITE ${BUILD}/no_pytest/pytest/__init__.py "raise ImportError('pytest is hidden by the test')\n")
set(ENV{PKG_CONFIG_LIBDIR} ${BUILD}/pkgconfig)
unset(ENV{PKG_CONFIG_PATH})
set(ENV{PYTHONPATH} ${BUILD}/no_pytest)

set(state_1_flags -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON)
set(state_2_flags "")
foreach(state 1 2)
  execute_process(COMMAND ${CMAKE_COMMAND} --fresh -S ${SOURCE} -B ${BUILD}/tree
    -DCMAKE_DISABLE_FIND_PACKAGE_Catch2=ON -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON ${state_${state}_flags}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "state ${state}: configure failed (${status}):\n${out}\n${err}")
  endif()
  string(REGEX MATCH "robosandbox: tests [^\n]*" summary "${out}")
  message(STATUS "state ${state}: ${summary}")
  if(NOT summary MATCHES "^robosandbox: tests OFF, benchmarks OFF \\(missing: [^)]*KDL")
    message(FATAL_ERROR "state ${state}: expected the tests and benchmarks OFF with KDL named missing, got: "
      "'${summary}'")
  endif()
  if(NOT summary MATCHES "bash tools/install_deps.sh --tests")
    message(FATAL_ERROR "state ${state}: the line does not name `bash tools/install_deps.sh --tests`: '${summary}'")
  endif()
  if(state EQUAL 1 AND NOT summary MATCHES "Catch2 2, .*Google Benchmark")
    message(FATAL_ERROR "state 1: Catch2 and Google Benchmark are not named missing: '${summary}'")
  endif()
  if(state EQUAL 2 AND summary MATCHES "Google Benchmark")
    message(FATAL_ERROR "state 2: Google Benchmark is named missing though it is there: '${summary}'")
  endif()
  if(EXISTS ${BUILD}/tree/tests/CTestTestfile.cmake OR EXISTS ${BUILD}/tree/tools/bench/Makefile)
    message(FATAL_ERROR "state ${state}: the tests or the benchmarks were configured")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD}/tree --target robosandbox -j2
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "state ${state}: building robosandbox failed (${status}):\n${out}\n${err}")
  endif()
  file(MAKE_DIRECTORY ${BUILD}/run_${state})
  execute_process(COMMAND ${BUILD}/tree/tools/robosandbox run WORKING_DIRECTORY ${BUILD}/run_${state}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT out MATCHES "\nPASS: ")
    message(FATAL_ERROR "state ${state}: the default job did not pass (${status}):\n${out}\n${err}")
  endif()
endforeach()
file(REMOVE_RECURSE ${BUILD})
