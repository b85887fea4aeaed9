# cmake -DIVERILOG=<iverilog> -DVVP=<vvp> -DRTL_DIR=<rtl/> -DTB=<range_check_tb.v>
#       -DPROM=<abs .hex> -DWORK_DIR=<dir> -P run_icarus.cmake
# Compiles the RTL with the testbench (-g2012) and runs it, printing what
# Icarus says; fails when either step fails. expect.cmake checks the output.
foreach(v IVERILOG VVP RTL_DIR TB PROM WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_icarus.cmake: -D${v}=... expected")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK_DIR}")
# -s: the bench is the one root (brdf_stream, another, would elaborate its
# block without PromFile, which stops elaboration: rtl/brdf_block.v).
file(GLOB rtl_sources "${RTL_DIR}/*.v")
set(vvp_file "${WORK_DIR}/range_check_tb.vvp")
execute_process(COMMAND "${IVERILOG}" -g2012 -s range_check_tb -I "${RTL_DIR}" "-Prange_check_tb.PromFile=\"${PROM}\""
                        -o "${vvp_file}" "${TB}" ${rtl_sources}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "iverilog failed (exit ${rc})")
endif()
execute_process(COMMAND "${VVP}" -n "${vvp_file}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vvp failed (exit ${rc})")
endif()
