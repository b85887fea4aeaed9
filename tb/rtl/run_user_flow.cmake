# A user's own Verilator build of the block, as the README's "File list"
# gives it, checked against the golden datapath:
#   cmake -DVERILATOR=<verilator> -DCHECK=<brdf-user-flow-check>
#         -DSOURCE_DIR=<repository root> -DLIST=<rtl/brdf_block.f> -DTB=<tb .sv>
#         -DTOP=<tb module> -DPROM=<image, relative to the root> -DWORK_DIR=<dir>
#         [-DPROM_FAULT=<address>:<bit>] -P run_user_flow.cmake
# Builds TB with `verilator --binary --timing -f LIST -GPromFile="PROM"` from
# SOURCE_DIR (nothing else: no define, no C++ of the project's), runs it
# there, and checks its results with CHECK; Verilator's warnings fail the
# run. PROM_FAULT (the executable of an earlier run in WORK_DIR reused, not
# rebuilt) runs it from a copy of the tree's PROM path in WORK_DIR whose
# image has that bit flipped: a planted fault the check must catch.
foreach(v VERILATOR CHECK SOURCE_DIR LIST TB TOP PROM WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_user_flow.cmake: -D${v}=... expected")
  endif()
endforeach()
set(obj_dir "${WORK_DIR}/obj_dir")
set(exe "${obj_dir}/V${TOP}")

function(run what dir)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${dir}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message("${out}${err}")
    message(FATAL_ERROR "${what} failed (exit ${rc})")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

set(run_dir "${SOURCE_DIR}")
set(results "${WORK_DIR}/results.txt")
if(DEFINED PROM_FAULT)
  if(NOT EXISTS "${exe}")
    message(FATAL_ERROR "${exe}: no executable of an earlier run to plant the fault under")
  endif()
  set(run_dir "${WORK_DIR}/fault_root")
  get_filename_component(prom_dir "${run_dir}/${PROM}" DIRECTORY)
  file(MAKE_DIRECTORY "${prom_dir}")
  include("${CMAKE_CURRENT_LIST_DIR}/../cmake/prom_fault.cmake")
  brdf_prom_fault("${SOURCE_DIR}/${PROM}" "${PROM_FAULT}" "${WORK_DIR}" faulty)
  file(RENAME "${faulty}" "${run_dir}/${PROM}")
  set(results "${WORK_DIR}/results_fault.txt")
else()
  file(REMOVE_RECURSE "${obj_dir}")
  file(MAKE_DIRECTORY "${obj_dir}")
  run("verilator" "${SOURCE_DIR}" "${VERILATOR}" --binary --timing -f "${LIST}"
      "-GPromFile=\"${PROM}\"" "${TB}" --top-module "${TOP}" --Mdir "${obj_dir}")
  if(run_output MATCHES "%Warning")
    message("${run_output}")
    message(FATAL_ERROR "verilator warned (see above)")
  endif()
endif()

file(REMOVE "${results}")
run("${TOP}" "${run_dir}" "${exe}")
file(WRITE "${results}" "${run_output}")
run("brdf-user-flow-check" "${WORK_DIR}" "${CHECK}" "${results}")
message("${run_output}")
