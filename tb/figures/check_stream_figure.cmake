# cmake -DSCRIPT=<scripts/stream-figure> -DFRESH=<out.svg> -DCOMMITTED=<svg>
#       [-DIVERILOG=<path>] [-DVVP=<path>] [-DPYTHON3=<path>] -P check_stream_figure.cmake
# Draws the backpressure episode afresh into FRESH and fails, in one line,
# unless it is byte for byte the COMMITTED figure.
set(env)
foreach(tool IVERILOG VVP PYTHON3)
  if(DEFINED ${tool})
    list(APPEND env BRDF_${tool}=${${tool}})
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env} ${SCRIPT} --out ${FRESH}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "stream-figure: the fresh drawing failed (exit ${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${COMMITTED} ${FRESH} RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "${COMMITTED} differs from a fresh drawing (${FRESH}): run scripts/stream-figure, review the diff, commit")
endif()
message("${COMMITTED} equals a fresh drawing")
