# Icarus and Verilator on one stream stimulus (rtl_stream_icarus_matches_verilator_k<K>):
#   cmake -DLOCKSTEP=<brdf-lockstep> -DIVERILOG=<iverilog> -DVVP=<vvp>
#         -DSOURCE_DIR=<repository root> -DSQUARINGS=<K> -DPROM=<abs .hex>
#         -DWORK_DIR=<dir> [-DSEED=<n>] [-DCYCLES=<n>] [-DPROM_FAULT=<address>:<bit>]
#         -P run_stream_icarus.cmake
# The stream lockstep (the Verilated brdf_stream against the SystemC model
# and the golden queue, under its random source and sink) records every
# edge's inputs and the Verilated outputs; Icarus replays the inputs through
# rtl/brdf_stream.f. The two output files must be identical, every bit of
# every cycle (data while m_valid is low too), with no x/z from the first
# reset on and no warning from Icarus. PROM_FAULT flips one bit of one word
# of Icarus' image only: a planted fault the comparison must catch.
foreach(v LOCKSTEP IVERILOG VVP SOURCE_DIR SQUARINGS PROM WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_stream_icarus.cmake: -D${v}=... expected")
  endif()
endforeach()
if(NOT DEFINED SEED)
  set(SEED 1)
endif()
if(NOT DEFINED CYCLES)
  set(CYCLES 20000)
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/verilator")
set(out_i "${WORK_DIR}/icarus.out")
set(vvp_file "${WORK_DIR}/replay.vvp")
file(REMOVE "${prefix}.stim" "${prefix}.out" "${out_i}" "${vvp_file}")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${SOURCE_DIR}")
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc})")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

run("brdf-lockstep --stream" "${LOCKSTEP}" --stream --squarings ${SQUARINGS} --prom "${PROM}"
    --seed ${SEED} --cycles ${CYCLES} --vectors-out "${prefix}")

set(icarus_prom "${PROM}")
if(DEFINED PROM_FAULT)
  include("${CMAKE_CURRENT_LIST_DIR}/../cmake/prom_fault.cmake")
  brdf_prom_fault("${PROM}" "${PROM_FAULT}" "${WORK_DIR}" icarus_prom)
endif()
run("iverilog" "${IVERILOG}" -g2012 -Wall "-Pbrdf_stream_replay_tb.Squarings=${SQUARINGS}"
    "-Pbrdf_stream_replay_tb.PromFile=\"${icarus_prom}\"" -o "${vvp_file}"
    -c rtl/brdf_stream.f tb/rtl/brdf_stream_replay_tb.v)
set(iverilog_output "${run_output}")
run("vvp" "${VVP}" -n "${vvp_file}" "+stim=${prefix}.stim" "+out=${out_i}")
set(vvp_output "${run_output}")
if(NOT vvp_output MATCHES "PASS: [0-9]+ edges replayed")
  message(FATAL_ERROR "the Icarus replay did not finish (see above)")
endif()

file(STRINGS "${prefix}.stim" stim_lines)
file(STRINGS "${prefix}.out" verilator_lines)
file(STRINGS "${out_i}" icarus_lines)
list(LENGTH stim_lines n_stim)
list(LENGTH verilator_lines n_verilator)
list(LENGTH icarus_lines n_icarus)
if(n_stim EQUAL 0 OR NOT n_icarus EQUAL n_stim OR NOT n_verilator EQUAL n_stim)
  message(FATAL_ERROR "${n_stim} stimulus edges, but ${n_icarus} Icarus and ${n_verilator} Verilator output lines")
endif()

# From the first edge in reset on, every output bit must be 0 or 1.
set(first_reset -1)
set(i 0)
foreach(line IN LISTS stim_lines)
  if(line MATCHES "^0 ")
    set(first_reset ${i})
    break()
  endif()
  math(EXPR i "${i} + 1")
endforeach()
if(first_reset LESS 0)
  message(FATAL_ERROR "${prefix}.stim: no edge with rst_n = 0; expected a reset to check from")
endif()

set(i 0)
foreach(a b s IN ZIP_LISTS icarus_lines verilator_lines stim_lines)
  if(i GREATER_EQUAL first_reset AND a MATCHES "[xXzZ]")
    message(FATAL_ERROR "${out_i}: edge ${i}: x/z in the outputs after the reset at edge ${first_reset}: '${a}'")
  endif()
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "edge ${i}: Icarus '${a}', Verilator '${b}' (s_ready m_valid m_range_err m_spec; inputs '${s}')")
  endif()
  math(EXPR i "${i} + 1")
endforeach()

if("${iverilog_output}${vvp_output}" MATCHES "[Ww]arning|WARNING|[Ee]rror|ERROR")
  message(FATAL_ERROR "Icarus reported a problem (see above)")
endif()
message("rtl_stream_icarus_matches_verilator: Squarings ${SQUARINGS}, ${n_stim} edges identical, no x/z from edge ${first_reset}")
