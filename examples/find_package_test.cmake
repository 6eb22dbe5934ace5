# cmake -DIAC_BINARY_DIR=... -DCONSUMER_SOURCE_DIR=... -DWORK_DIR=... -P find_package_test.cmake
# Installs the iac build tree into WORK_DIR/prefix, then configures, builds and runs
# examples/consumer against that prefix (find_package(iac REQUIRED)). Fails on any step.
foreach(variable IAC_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR)
  if(NOT ${variable})
    message(FATAL_ERROR "find_package_test.cmake: pass -D${variable}=...")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${IAC_BINARY_DIR} --prefix ${prefix})
foreach(file include/iac/framework/diagram_builder.h include/iac/framework/primitives/gain.h
             include/iac/diagrams/run/experiment_runner.h share/iac/plot/common.gp
             bin/iac lib/cmake/iac/iacConfig.cmake)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "install: ${prefix}/${file} is missing")
  endif()
endforeach()
# The engines are internal to plant/: none of their headers is installed, and no installed
# header includes Simbody or MuJoCo.
foreach(file include/iac/plant/simbody/simbody_system.h include/iac/plant/simbody/simbody_task.h
             include/iac/plant/mujoco/mujoco_load.h include/iac/plant/mujoco/mujoco_task.h)
  if(EXISTS ${prefix}/${file})
    message(FATAL_ERROR "install: ${prefix}/${file} is internal to plant/ and must not be installed")
  endif()
endforeach()
file(GLOB_RECURSE installed_headers ${prefix}/include/iac/*.h)
foreach(header IN LISTS installed_headers)
  file(STRINGS ${header} engine_includes REGEX "#include [<\"](Simbody|SimTK|mujoco)")
  if(engine_includes)
    message(FATAL_ERROR "install: ${header} includes an engine: ${engine_includes}")
  endif()
endforeach()
run_step("installed iac list" ${prefix}/bin/iac list)
# The installed iac plot must find the installed scripts (<prefix>/share/iac/plot).
unset(ENV{IAC_PLOT_DIR})
run_step("installed iac run" ${prefix}/bin/iac run fig2 --set t_end=0.2 --out ${WORK_DIR}/run)
execute_process(COMMAND ${prefix}/bin/iac plot ${WORK_DIR}/run RESULT_VARIABLE status
                ERROR_VARIABLE plot_err)
if(NOT status EQUAL 0 OR NOT EXISTS ${WORK_DIR}/run/figures/fig2.png
   OR NOT plot_err MATCHES "scripts from ${prefix}/share/iac/plot")
  message(FATAL_ERROR "installed iac plot failed or did not use the installed scripts:\n${plot_err}")
endif()
message(STATUS "installed iac plot: ok")

set(configure_args -S ${CONSUMER_SOURCE_DIR} -B ${build} -DCMAKE_PREFIX_PATH=${prefix}
                   -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
if(CMAKE_CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
endif()
run_step("configure consumer" ${CMAKE_COMMAND} ${configure_args})
run_step("build consumer" ${CMAKE_COMMAND} --build ${build} -j1)
run_step("run consumer" ${build}/custom_diagram ${build}/custom_diagram.dot
         ${build}/custom_diagram.csv)
message(STATUS "${step_output}")
if(NOT step_output MATCHES "rms error" OR NOT EXISTS ${build}/custom_diagram.dot)
  message(FATAL_ERROR "consumer custom_diagram printed no result or wrote no DOT")
endif()
