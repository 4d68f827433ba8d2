# Installs meshq into a scratch prefix, builds the consumer project against it, runs the seed
# example on spot.obj when the shared meshes are present.
# Inputs: MESHQ_BINARY_DIR, CONSUMER_SOURCE_DIR, SEED_EXAMPLE_SOURCE, WORK_DIR, SHARED_MESH_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${MESHQ_BINARY_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DSEED_EXAMPLE_SOURCE=${SEED_EXAMPLE_SOURCE}
                        -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer project failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer project failed")
endif()
if(EXISTS ${SHARED_MESH_DIR}/spot.obj)
  execute_process(COMMAND ${WORK_DIR}/build/seed_example WORKING_DIRECTORY ${SHARED_MESH_DIR}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "${out}")
  if(rc OR NOT out MATCHES "5856 faces")
    message(FATAL_ERROR "seed example failed: ${out}")
  endif()
else()
  message(STATUS "skipped: running the seed example (../shared/meshes not found)")
endif()
