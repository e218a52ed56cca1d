# Runs as `cmake -P`: install PAB, build the consumer against the install,
# run it and the installed `pab`, and check what they print.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK_DIR}/consumer-build
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer-build -j 2)

set(urdf ${prefix}/share/pab/robots/mercury/mercury.urdf)
run(${WORK_DIR}/consumer-build/pab_consumer ${urdf})
if(NOT last_output MATCHES "mass 20.2752 kg")
  message(FATAL_ERROR "consumer printed an unexpected mass: ${last_output}")
endif()
# min 1/2 x^2 - x subject to x >= 2: the bound is active, x = 2.
if(NOT last_output MATCHES "qp x 2.000")
  message(FATAL_ERROR "consumer's QP printed: ${last_output}")
endif()

run(${prefix}/bin/pab model ${urdf})
if(NOT last_output MATCHES "20.2752")
  message(FATAL_ERROR "installed pab model printed: ${last_output}")
endif()
message(STATUS "install consumer: ok")
