# cmake -DMESHGEN=<brdf-meshgen> -DARGS=<arguments> -DCOMMITTED=<obj> -DDIR=<dir>
#       [-DEXPECT_DIFFERENT=ON] -P mesh_generated.cmake
# Generates the mesh afresh and fails unless it equals the committed file
# byte for byte; with EXPECT_DIFFERENT it must differ (a planted change).
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${MESHGEN} ${args} -o ${DIR}/fresh.obj RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "brdf-meshgen ${ARGS}: exit code ${rc}: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/fresh.obj ${COMMITTED}
                RESULT_VARIABLE differ)
if(EXPECT_DIFFERENT AND differ EQUAL 0)
  message(FATAL_ERROR "expected brdf-meshgen ${ARGS} to differ from ${COMMITTED}")
elseif(NOT EXPECT_DIFFERENT AND NOT differ EQUAL 0)
  message(FATAL_ERROR "${COMMITTED} is not what brdf-meshgen ${ARGS} writes now")
endif()
