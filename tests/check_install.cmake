# Installs the build tree BUILD into a fresh prefix under PREFIX and runs the installed executable's default job
# from the root folder: it must find its drawing module and write the figure. Fails on any error.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD} --prefix ${PREFIX} failed")
endif()
foreach(f bin/robosandbox lib/robosandbox/librobosandbox_render_module.so share/robosandbox/assets/toy_arm.urdf
          share/robosandbox/scenes/examples/seven_dof_trajectory.yaml share/doc/robosandbox/LICENSE)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "the installed tree lacks ${f}")
  endif()
endforeach()
execute_process(COMMAND ${PREFIX}/bin/robosandbox run --out ${PREFIX}/out WORKING_DIRECTORY /
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${PREFIX}/out/fig1.png)
  message(FATAL_ERROR "the installed robosandbox run failed (exit ${rc}): ${err}")
endif()
execute_process(COMMAND ${PREFIX}/bin/robosandbox run ${PREFIX}/share/robosandbox/scenes/examples/seven_dof_trajectory.yaml
  --out ${PREFIX}/out7 WORKING_DIRECTORY / RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed example scene failed (exit ${rc}): ${err}")
endif()
file(REMOVE_RECURSE ${PREFIX})
