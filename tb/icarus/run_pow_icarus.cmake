# The log2/exp2 pow unit under Icarus against its golden model
# (icarus_pow_matches_golden_<id>):
#   cmake -DIVERILOG=<iverilog> -DVVP=<vvp> -DCHECK=<brdf-pow-exhaustive>
#         -DSOURCE_DIR=<repository root> -DCONFIG=<id> -DROM_DIR=<rom/pow>
#         -DPARAMS=<-GName=value,...> -DWORK_DIR=<dir> [-DSEED=<n>] [-DEDGES=<n>]
#         [-DTABLE_FAULT=log2|exp2:<segment>:<bit>] -P run_pow_icarus.cmake
# tb/icarus/brdf_pow_tb.v runs rtl/brdf_pow.f with the configuration's
# parameters and tables and writes every edge; brdf-pow-exhaustive
# --check-trace checks every line against the golden model. No warning from
# Icarus, and every edge written. TABLE_FAULT flips one bit of one word of
# Icarus' copy of a table: a planted fault the check must catch.
foreach(v IVERILOG VVP CHECK SOURCE_DIR CONFIG ROM_DIR PARAMS WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_pow_icarus.cmake: -D${v}=... expected")
  endif()
endforeach()
if(NOT DEFINED SEED)
  set(SEED 1)
endif()
if(NOT DEFINED EDGES)
  set(EDGES 20000)
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
set(trace "${WORK_DIR}/icarus.trace")
set(vvp_file "${WORK_DIR}/pow_tb.vvp")
file(REMOVE "${trace}" "${vvp_file}")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${SOURCE_DIR}")
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc})")
  endif()
  if(out MATCHES "[Ww]arning" OR err MATCHES "[Ww]arning")
    message(FATAL_ERROR "${what}: a warning (above)")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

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

# The configuration's parameters, from -G (Verilator's form) to -P.
string(REPLACE "," ";" PARAMS "${PARAMS}")
set(icarus_params)
foreach(p IN LISTS PARAMS)
  string(REGEX REPLACE "^-G" "-Pbrdf_pow_tb." p "${p}")
  list(APPEND icarus_params "${p}")
endforeach()
run("iverilog" "${IVERILOG}" -g2012 -Wall -s brdf_pow_tb ${icarus_params}
    "-Pbrdf_pow_tb.Log2File=\"${log2_file}\"" "-Pbrdf_pow_tb.Exp2File=\"${exp2_file}\""
    -o "${vvp_file}" -c rtl/brdf_pow.f tb/icarus/brdf_pow_tb.v)
run("vvp" "${VVP}" -n "${vvp_file}" "+out=${trace}" "+seed=${SEED}" "+edges=${EDGES}")
if(NOT run_output MATCHES "PASS: ${EDGES} edges written")
  message(FATAL_ERROR "the Icarus run did not finish (see above)")
endif()
execute_process(COMMAND "${CHECK}" --check-trace "${CONFIG}:${trace}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "brdf-pow-exhaustive --check-trace: exit ${rc}")
endif()
if(NOT out MATCHES "${EDGES} edges of")
  message(FATAL_ERROR "brdf-pow-exhaustive --check-trace did not check ${EDGES} edges")
endif()
