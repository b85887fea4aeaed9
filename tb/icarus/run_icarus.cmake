# The RTL under Icarus against a reference, one flow for each unit with RTL:
# compile the unit's sources and its testbench with the unit's parameters,
# run vvp, and compare what Icarus wrote with the Verilated RTL's output
# (block, stream) or check it against the golden model (pow). UNIT is the
# data that differs:
#
# UNIT=block (the default; icarus_matches_verilator*):
#   cmake -DVECTORS=<brdf-vectors[-k<K>]> -DIVERILOG=<iverilog> -DVVP=<vvp>
#         -DRTL_DIR=<rtl/> -DTB=<brdf_block_tb.v>
#         (-DROM_DIR=<rom/> | -DPROM=<abs .hex>) [-DSQUARINGS=<K>]
#         [-DPROM_FAULT=<address>:<bit>]
#         -DWORK_DIR=<dir> [-DSEED=<n>] [-DRANDOM=<n>]
#         [-DTRACE=<prefix>] [-DRTL_SOURCES=<a.v|b.v>] [-DPLUSARGS=<+x=1>]
#         -P run_icarus.cmake
#   SQUARINGS K (0..3, default 0) is Icarus' Squarings and, without PROM,
#   picks Icarus' image: ROM_DIR/a_coeffs.hex for 0, ROM_DIR/a_coeffs_k<K>.hex
#   else; VECTORS must be the tool built with the same K (brdf-vectors-k<K>).
#   brdf-vectors writes a stimulus and runs it through the Verilated block
#   (checked there against the golden); tb/icarus/brdf_block_tb.v runs it
#   through Icarus. TRACE=<dir>/w writes the two waveforms,
#   <dir>/w.verilator.fst and <dir>/w.icarus.vcd (off by default).
#   RTL_SOURCES puts other sources in place of rtl/*.v under Icarus (the
#   mutation tests' netlists), PLUSARGS goes to vvp.
#
# UNIT=stream (rtl_stream_icarus_matches_verilator_k<K>):
#   cmake -DUNIT=stream -DLOCKSTEP=<brdf-lockstep> -DIVERILOG=<iverilog> -DVVP=<vvp>
#         -DSQUARINGS=<K> -DPROM=<abs .hex> -DWORK_DIR=<dir> [-DSEED=<n>]
#         [-DCYCLES=<n>] [-DOUT_REG=0|1] [-DICARUS_OUT_REG=0|1]
#         [-DPROM_FAULT=<address>:<bit>] -P run_icarus.cmake
#   The stream lockstep (the Verilated brdf_stream against the SystemC model
#   and the golden queue, under its random source and sink) records every
#   edge's inputs and the Verilated outputs; tb/rtl/brdf_stream_replay_tb.v
#   replays the inputs through rtl/brdf_stream.f. Every bit of every edge is
#   compared (data while m_valid is low too). OUT_REG (default 0) is the
#   wrapper's OutReg on both sides; ICARUS_OUT_REG, Icarus' alone (default
#   OUT_REG), is a planted fault: the other OutReg.
#
# UNIT=pow (icarus_pow_matches_golden_<id>):
#   cmake -DUNIT=pow -DIVERILOG=<iverilog> -DVVP=<vvp> -DCHECK=<brdf-pow-exhaustive>
#         -DCONFIG=<id> -DROM_DIR=<rom/pow> -DPARAMS=<-GName=value,...>
#         -DWORK_DIR=<dir> [-DSEED=<n>] [-DEDGES=<n>]
#         [-DTABLE_FAULT=log2|exp2:<segment>:<bit>] -P run_icarus.cmake
#   tb/icarus/brdf_pow_tb.v runs rtl/brdf_pow.f with the configuration's
#   parameters and tables and writes every edge; brdf-pow-exhaustive
#   --check-trace checks every line against the golden model, and every
#   edge must be written.
#
# UNIT=seg (icarus_seg_matches_golden_<style>):
#   cmake -DUNIT=seg -DIVERILOG=<iverilog> -DVVP=<vvp> -DCHECK=<brdf-seg-exhaustive>
#         -DPROM=<rom/seg/seg8.hex> [-DPROM_STYLE=file|case] [-DCASE_ROM=<rom/seg/seg8.v>]
#         [-DPROM_FAULT=<address>:<bit>] -DWORK_DIR=<dir> [-DSEED=<n>] [-DEDGES=<n>]
#         -P run_icarus.cmake
#   As pow, with tb/icarus/brdf_seg_tb.v and brdf-seg-exhaustive; PROM_STYLE
#   case (CASE_ROM required) compiles the case ROM and reads no image.
#   RTL_SOURCES (a|b, the mutation tests' netlist and its wrapper
#   brdf_seg_seg8) in place of the list, and PLUSARGS to vvp, as for block.
#
# For every unit: FILE_LIST=<rtl/brdf_*.f>, its RTL as the datapath
# description names it (rtl/datapaths.cmake: BRDF_DATAPATH_<unit>_FILE_LIST),
# paths from SOURCE_DIR; RTL_SOURCES, where given, stands in its place.
# No warning or error message from Icarus, even when the
# outputs agree (a short or unreadable $readmemh image, a width mismatch).
# Block and stream: the two output files identical, line by line, with no
# x/z in Icarus' outputs from the first reset on. PROM_FAULT flips one bit
# of one word of Icarus' image (TABLE_FAULT: of one of its tables), a copy
# in WORK_DIR: a planted fault the comparison or the check must catch.
# SOURCE_DIR (default: the repository holding this file) is the working
# directory of every command, from which the file lists name the RTL.
if(NOT DEFINED UNIT)
  set(UNIT block)
endif()
if(UNIT STREQUAL "block")
  set(required VECTORS RTL_DIR TB)
elseif(UNIT STREQUAL "stream")
  set(required LOCKSTEP SQUARINGS PROM)
elseif(UNIT STREQUAL "pow")
  set(required CHECK CONFIG ROM_DIR PARAMS)
elseif(UNIT STREQUAL "seg")
  set(required CHECK PROM)
else()
  message(FATAL_ERROR "run_icarus.cmake: UNIT: expected block, stream, pow or seg, got '${UNIT}'")
endif()
foreach(v IVERILOG VVP WORK_DIR FILE_LIST ${required})
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_icarus.cmake: -D${v}=... expected")
  endif()
endforeach()
if(NOT DEFINED SOURCE_DIR)
  get_filename_component(SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
endif()
if(NOT DEFINED SQUARINGS)
  set(SQUARINGS 0)
endif()
if(NOT SQUARINGS MATCHES "^[0-3]$")
  message(FATAL_ERROR "run_icarus.cmake: SQUARINGS: expected 0..3, got '${SQUARINGS}'")
endif()
if(NOT DEFINED SEED)
  set(SEED 1)
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
set(vvp_file "${WORK_DIR}/${UNIT}_tb.vvp")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${SOURCE_DIR}")
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc})")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

# The unit's data: the reference run, Icarus' top, parameters, sources and
# plusargs, the line vvp prints when the bench is done, and the files to
# compare (step: what one line of them is).
if(UNIT STREQUAL "block")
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
  if(NOT DEFINED RANDOM)
    set(RANDOM 50000)
  endif()
  set(step cycle)
  set(stim "${WORK_DIR}/stim.txt")
  set(out_v "${WORK_DIR}/verilator.txt")
  set(out_i "${WORK_DIR}/icarus.txt")
  set(top brdf_block_tb)
  # -s: the bench is the one root (a netlist of RTL_SOURCES may hold more).
  if(DEFINED RTL_SOURCES)
    string(REPLACE "|" ";" rtl_sources "${RTL_SOURCES}")
  else()
    set(rtl_sources -c "${FILE_LIST}")
  endif()
  set(sources -I "${RTL_DIR}" "${TB}" ${rtl_sources})
  set(plusargs "+stim=${stim}" "+out=${out_i}")
  set(trace_v)
  if(DEFINED TRACE)
    set(trace_v --trace "${TRACE}.verilator.fst")
    list(APPEND plusargs "+vcd=${TRACE}.icarus.vcd")
  endif()
  list(APPEND plusargs ${PLUSARGS})
  set(done_regex "brdf_block_tb: [0-9]+ cycles")
  file(REMOVE "${stim}" "${out_v}" "${out_i}" "${vvp_file}")
  run("brdf-vectors gen" "${VECTORS}" gen --out "${stim}" --seed ${SEED} --random ${RANDOM})
  run("brdf-vectors run" "${VECTORS}" run --stim "${stim}" --out "${out_v}" ${trace_v})
  # A differing output names the stimulus that produced it, BRDF_LATENCY +
  # SQUARINGS cycles earlier.
  file(STRINGS "${RTL_DIR}/brdf_format.vh" latency_line REGEX "define BRDF_LATENCY ")
  string(REGEX REPLACE ".*BRDF_LATENCY ([0-9]+).*" "\\1" lag "${latency_line}")
  math(EXPR lag "${lag} + ${SQUARINGS}")
elseif(UNIT STREQUAL "stream")
  if(NOT DEFINED CYCLES)
    set(CYCLES 20000)
  endif()
  if(NOT DEFINED OUT_REG)
    set(OUT_REG 0)
  endif()
  if(NOT DEFINED ICARUS_OUT_REG)
    set(ICARUS_OUT_REG ${OUT_REG})
  endif()
  foreach(v OUT_REG ICARUS_OUT_REG)
    if(NOT ${v} MATCHES "^[01]$")
      message(FATAL_ERROR "run_icarus.cmake: ${v}: expected 0 or 1, got '${${v}}'")
    endif()
  endforeach()
  set(step edge)
  set(prefix "${WORK_DIR}/verilator")
  set(stim "${prefix}.stim")
  set(out_v "${prefix}.out")
  set(out_i "${WORK_DIR}/icarus.out")
  set(top brdf_stream_replay_tb)
  set(sources -c "${FILE_LIST}" tb/rtl/brdf_stream_replay_tb.v)
  set(plusargs "+stim=${stim}" "+out=${out_i}")
  set(done_regex "PASS: [0-9]+ edges replayed")
  file(REMOVE "${stim}" "${out_v}" "${out_i}" "${vvp_file}")
  run("brdf-lockstep --stream" "${LOCKSTEP}" --stream --squarings ${SQUARINGS} --prom "${PROM}"
      --out-reg ${OUT_REG} --seed ${SEED} --cycles ${CYCLES} --vectors-out "${prefix}")
  # Each line is the outputs after the edge of the same line's inputs.
  set(lag 0)
else()
  if(NOT DEFINED EDGES)
    set(EDGES 20000)
  endif()
  set(out_i "${WORK_DIR}/icarus.trace")
  set(top brdf_${UNIT}_tb)
  set(sources -c "${FILE_LIST}" tb/icarus/${top}.v)
  if(UNIT STREQUAL "seg" AND PROM_STYLE STREQUAL "case")
    list(APPEND sources "${CASE_ROM}")
  elseif(UNIT STREQUAL "seg" AND DEFINED RTL_SOURCES)
    # The mutation tests' netlist and its wrapper, brdf_seg_seg8, in place of the RTL.
    string(REPLACE "|" ";" rtl_sources "${RTL_SOURCES}")
    set(sources -I rtl -DBRDF_SEG_MODULE=brdf_seg_seg8 tb/icarus/${top}.v ${rtl_sources})
  endif()
  set(plusargs "+out=${out_i}" "+seed=${SEED}" "+edges=${EDGES}" ${PLUSARGS})
  set(done_regex "PASS: ${EDGES} edges written")
  file(REMOVE "${out_i}" "${vvp_file}")
endif()

# Icarus' images, and its parameters (PARAMS from -G, Verilator's form, to -P).
set(icarus_params)
if(UNIT STREQUAL "pow")
  foreach(t log2 exp2)
    set(${t}_file "${ROM_DIR}/${CONFIG}_${t}.hex")
  endforeach()
  if(DEFINED TABLE_FAULT)
    if(NOT TABLE_FAULT MATCHES "^(log2|exp2):([0-9]+:[0-9]+)$")
      message(FATAL_ERROR "TABLE_FAULT: expected log2|exp2:<segment>:<bit>, got '${TABLE_FAULT}'")
    endif()
    set(table ${CMAKE_MATCH_1})
    include("${CMAKE_CURRENT_LIST_DIR}/../cmake/prom_fault.cmake")
    brdf_prom_fault("${${table}_file}" "${CMAKE_MATCH_2}" "${WORK_DIR}" ${table}_file)
  endif()
  string(REPLACE "," ";" PARAMS "${PARAMS}")
  foreach(p IN LISTS PARAMS)
    string(REGEX REPLACE "^-G" "-P${top}." p "${p}")
    list(APPEND icarus_params "${p}")
  endforeach()
  list(APPEND icarus_params "-P${top}.Log2File=\"${log2_file}\"" "-P${top}.Exp2File=\"${exp2_file}\"")
else()
  set(icarus_prom "${PROM}")
  if(DEFINED PROM_FAULT)
    include("${CMAKE_CURRENT_LIST_DIR}/../cmake/prom_fault.cmake")
    brdf_prom_fault("${PROM}" "${PROM_FAULT}" "${WORK_DIR}" icarus_prom)
  endif()
  set(icarus_params "-P${top}.PromFile=\"${icarus_prom}\"")
  if(UNIT STREQUAL "seg")
    if(PROM_STYLE STREQUAL "case")
      set(icarus_params "-P${top}.PromStyle=\"case\"")
    endif()
  else()
    list(APPEND icarus_params "-P${top}.Squarings=${SQUARINGS}")
  endif()
  if(UNIT STREQUAL "stream")
    list(APPEND icarus_params "-P${top}.OutReg=${ICARUS_OUT_REG}")
  endif()
endif()

run("iverilog" "${IVERILOG}" -g2012 -Wall -s ${top} ${icarus_params} -o "${vvp_file}" ${sources})
set(iverilog_output "${run_output}")
run("vvp" "${VVP}" -n "${vvp_file}" ${plusargs})
set(vvp_output "${run_output}")
if(NOT vvp_output MATCHES "${done_regex}")
  message(FATAL_ERROR "the Icarus run did not finish (see above)")
endif()

if(UNIT STREQUAL "pow" OR UNIT STREQUAL "seg")
  set(trace_arg "${out_i}")
  if(UNIT STREQUAL "pow")
    set(trace_arg "${CONFIG}:${out_i}")
  endif()
  run("${CHECK} --check-trace" "${CHECK}" --check-trace "${trace_arg}")
  if(NOT run_output MATCHES "${EDGES} edges of")
    message(FATAL_ERROR "${CHECK} --check-trace did not check ${EDGES} edges")
  endif()
else()
  file(STRINGS "${stim}" stim_lines REGEX "^[^#]")
  file(STRINGS "${out_i}" icarus_lines)
  file(STRINGS "${out_v}" verilator_lines)
  list(LENGTH stim_lines n_stim)
  list(LENGTH icarus_lines n_icarus)
  list(LENGTH verilator_lines n_verilator)
  if(n_stim EQUAL 0 OR NOT n_icarus EQUAL n_stim OR NOT n_verilator EQUAL n_stim)
    message(FATAL_ERROR "${n_stim} stimulus ${step}s, but ${n_icarus} Icarus and ${n_verilator} Verilator output lines")
  endif()

  # From the first step with rst_n = 0 on, every output bit must be 0 or 1.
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
    message(FATAL_ERROR "${stim}: no ${step} with rst_n = 0; expected a reset to check from")
  endif()
  set(i 0)
  foreach(line IN LISTS icarus_lines)
    if(i GREATER_EQUAL first_reset AND line MATCHES "[xXzZ]")
      message(FATAL_ERROR "${out_i}: ${step} ${i}: x/z in the outputs after the reset at ${step} ${first_reset}: '${line}'")
    endif()
    math(EXPR i "${i} + 1")
  endforeach()

  # Identical, line by line; a differing line names the inputs behind it.
  set(i 0)
  foreach(a b IN ZIP_LISTS icarus_lines verilator_lines)
    if(NOT a STREQUAL b)
      set(from "stimulus of ?")
      if(i GREATER_EQUAL lag)
        math(EXPR k "${i} - ${lag}")
        list(GET stim_lines ${k} s)
        if(UNIT STREQUAL "block")
          set(from "stimulus of cycle ${k}, '${s}'")
        else()
          set(from "s_ready m_valid m_range_err m_spec; inputs '${s}'")
        endif()
      endif()
      message(FATAL_ERROR "${step} ${i}: Icarus '${a}', Verilator '${b}' (${from})")
    endif()
    math(EXPR i "${i} + 1")
  endforeach()
endif()

if("${iverilog_output}${vvp_output}" MATCHES "[Ww]arning|WARNING|[Ee]rror|ERROR")
  message(FATAL_ERROR "Icarus reported a problem (see above)")
endif()
if(UNIT STREQUAL "block")
  message("icarus_matches_verilator: Squarings ${SQUARINGS}, ${n_stim} cycles identical, no x/z after cycle ${first_reset}")
elseif(UNIT STREQUAL "stream")
  message("rtl_stream_icarus_matches_verilator: Squarings ${SQUARINGS}, OutReg ${OUT_REG}, ${n_stim} edges identical, no x/z from edge ${first_reset}")
endif()
