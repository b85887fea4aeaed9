# The flow of icarus_matches_verilator:
#   cmake -DVECTORS=<brdf-vectors[-k<K>]> -DIVERILOG=<iverilog> -DVVP=<vvp>
#         -DRTL_DIR=<rtl/> -DTB=<brdf_block_tb.v>
#         (-DROM_DIR=<rom/> | -DPROM=<abs .hex>) [-DSQUARINGS=<K>]
#         [-DPROM_FAULT=<address>:<bit>]
#         -DWORK_DIR=<dir> [-DSEED=<n>] [-DRANDOM=<n>]
#         [-DTRACE=<prefix>] [-DRTL_SOURCES=<a.v|b.v>] [-DPLUSARGS=<+x=1>]
#         -P run_icarus.cmake
# SQUARINGS K (0..3, default 0) is Icarus' Squarings and, without PROM, picks
# Icarus' image: ROM_DIR/a_coeffs.hex for 0, ROM_DIR/a_coeffs_k<K>.hex else;
# VECTORS must be the tool built with the same K (brdf-vectors-k<K>).
# PROM_FAULT flips one bit of one word of Icarus' image (a copy in WORK_DIR):
# a planted fault the comparison must catch.
# Writes a stimulus with brdf-vectors, runs it through the Verilated block
# (checked there against the golden) and through Icarus, then requires no
# x/z in Icarus' outputs from the first reset on, the two output files
# identical, and no warning from Icarus. TRACE=<dir>/w writes the two
# waveforms, <dir>/w.verilator.fst and <dir>/w.icarus.vcd (off by default).
# RTL_SOURCES puts other sources in place of rtl/*.v under Icarus (the
# mutation tests' netlists), PLUSARGS goes to vvp.
foreach(v VECTORS IVERILOG VVP RTL_DIR TB WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_icarus.cmake: -D${v}=... expected")
  endif()
endforeach()
if(NOT DEFINED SQUARINGS)
  set(SQUARINGS 0)
endif()
if(NOT SQUARINGS MATCHES "^[0-3]$")
  message(FATAL_ERROR "run_icarus.cmake: SQUARINGS: expected 0..3, got '${SQUARINGS}'")
endif()
# The Verilated side's Squarings is built into the tool: its name says it.
get_filename_component(vectors_name "${VECTORS}" NAME)
set(vectors_expected brdf-vectors)
if(SQUARINGS GREATER 0)
  set(vectors_expected brdf-vectors-k${SQUARINGS})
endif()
if(NOT vectors_name STREQUAL vectors_expected)
  message(FATAL_ERROR "run_icarus.cmake: VECTORS: expected ${vectors_expected} for SQUARINGS ${SQUARINGS}, got ${vectors_name}")
endif()
if(NOT DEFINED PROM)
  if(NOT DEFINED ROM_DIR)
    message(FATAL_ERROR "run_icarus.cmake: -DPROM=... or -DROM_DIR=... expected")
  endif()
  set(PROM "${ROM_DIR}/a_coeffs.hex")
  if(SQUARINGS GREATER 0)
    set(PROM "${ROM_DIR}/a_coeffs_k${SQUARINGS}.hex")
  endif()
endif()
if(NOT DEFINED SEED)
  set(SEED 1)
endif()
if(NOT DEFINED RANDOM)
  set(RANDOM 50000)
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
set(stim "${WORK_DIR}/stim.txt")
set(out_v "${WORK_DIR}/verilator.txt")
set(out_i "${WORK_DIR}/icarus.txt")
set(vvp_file "${WORK_DIR}/brdf_block_tb.vvp")
file(REMOVE "${stim}" "${out_v}" "${out_i}" "${vvp_file}")

if(DEFINED PROM_FAULT)
  include("${CMAKE_CURRENT_LIST_DIR}/../cmake/prom_fault.cmake")
  brdf_prom_fault("${PROM}" "${PROM_FAULT}" "${WORK_DIR}" PROM)
endif()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc})")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

run("brdf-vectors gen" "${VECTORS}" gen --out "${stim}" --seed ${SEED} --random ${RANDOM})
set(trace_v)
set(trace_i)
if(DEFINED TRACE)
  set(trace_v --trace "${TRACE}.verilator.fst")
  set(trace_i "+vcd=${TRACE}.icarus.vcd")
endif()
run("brdf-vectors run" "${VECTORS}" run --stim "${stim}" --out "${out_v}" ${trace_v})

# One module per file: every .v of rtl/ is part of the design. -s: the
# bench is the one root; brdf_stream, another, would elaborate its block
# without PromFile, which stops elaboration (rtl/brdf_block.v).
if(DEFINED RTL_SOURCES)
  string(REPLACE "|" ";" rtl_sources "${RTL_SOURCES}")
else()
  file(GLOB rtl_sources "${RTL_DIR}/*.v")
endif()
run("iverilog" "${IVERILOG}" -g2012 -Wall -s brdf_block_tb -I "${RTL_DIR}" "-Pbrdf_block_tb.PromFile=\"${PROM}\""
    "-Pbrdf_block_tb.Squarings=${SQUARINGS}"
    -o "${vvp_file}" "${TB}" ${rtl_sources})
set(iverilog_output "${run_output}")
run("vvp" "${VVP}" -n "${vvp_file}" "+stim=${stim}" "+out=${out_i}" ${trace_i} ${PLUSARGS})
set(vvp_output "${run_output}")

file(STRINGS "${stim}" stim_lines REGEX "^[^#]")
file(STRINGS "${out_i}" icarus_lines)
file(STRINGS "${out_v}" verilator_lines)
list(LENGTH stim_lines n_stim)
list(LENGTH icarus_lines n_icarus)
list(LENGTH verilator_lines n_verilator)
if(NOT n_icarus EQUAL n_stim OR NOT n_verilator EQUAL n_stim)
  message(FATAL_ERROR "${n_stim} stimulus cycles, but ${n_icarus} Icarus and ${n_verilator} Verilator output lines")
endif()

# From the first cycle with rst_n = 0 on, every output bit must be 0 or 1.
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
  message(FATAL_ERROR "${stim}: no cycle with rst_n = 0; expected a reset to check from")
endif()
set(i 0)
foreach(line IN LISTS icarus_lines)
  if(i GREATER_EQUAL first_reset AND line MATCHES "[xXzZ]")
    message(FATAL_ERROR "${out_i}: cycle ${i}: x/z in the outputs after the reset at cycle ${first_reset}: '${line}'")
  endif()
  math(EXPR i "${i} + 1")
endforeach()

# Identical, line by line. A differing output names the stimulus that
# produced it, BRDF_LATENCY + SQUARINGS cycles earlier.
file(STRINGS "${RTL_DIR}/brdf_format.vh" latency_line REGEX "define BRDF_LATENCY ")
string(REGEX REPLACE ".*BRDF_LATENCY ([0-9]+).*" "\\1" latency "${latency_line}")
math(EXPR latency "${latency} + ${SQUARINGS}")
set(i 0)
foreach(a b IN ZIP_LISTS icarus_lines verilator_lines)
  if(NOT a STREQUAL b)
    set(from "?")
    if(i GREATER_EQUAL latency)
      math(EXPR k "${i} - ${latency}")
      list(GET stim_lines ${k} s)
      set(from "cycle ${k}, '${s}'")
    endif()
    message(FATAL_ERROR "cycle ${i}: Icarus '${a}', Verilator '${b}' (stimulus of ${from})")
  endif()
  math(EXPR i "${i} + 1")
endforeach()

# A warning or error message (a short or unreadable $readmemh image, a
# width mismatch) fails even when the outputs agree.
if("${iverilog_output}${vvp_output}" MATCHES "[Ww]arning|WARNING|[Ee]rror|ERROR")
  message(FATAL_ERROR "Icarus reported a problem (see above)")
endif()
message("icarus_matches_verilator: Squarings ${SQUARINGS}, ${n_stim} cycles identical, no x/z after cycle ${first_reset}")
