# Regenerates every committed image set (k = 0..3), the pow unit's tables
# (rom/pow/), the segmented quadratic's PROM (rom/seg/) and the Verilog header into WORK_DIR and fails when any
# committed copy differs, or rom/pow/ or rom/seg/ holds a file the generator no longer
# writes (OpenTitan's check-generated).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(
  COMMAND ${PROMGEN} --out-dir ${WORK_DIR} --verilog-header ${WORK_DIR}/brdf_format.vh
          --datapaths ${WORK_DIR}/datapaths.cmake --quiet
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "brdf-promgen failed (${rc}): ${err}")
endif()
# The image sets of the blocks with squaring stages, rom/a_coeffs_k<K>.*
foreach(k 1 2 3)
  execute_process(
    COMMAND ${PROMGEN} --out-dir ${WORK_DIR} --squarings ${k} --quiet
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "brdf-promgen --squarings ${k} failed (${rc}): ${err}")
  endif()
endforeach()
# The pow unit's tables, manifests and index, rom/pow/* (docs/pow.md), and
# the segmented quadratic's PROM, rom/seg/* (docs/seg.md): each folder holds
# exactly what the generator writes.
set(stale "")
foreach(unit pow seg)
  file(MAKE_DIRECTORY ${WORK_DIR}/${unit})
  if(unit STREQUAL "pow")
    set(args --pow all)
  else()
    set(args --seg)
  endif()
  execute_process(
    COMMAND ${PROMGEN} ${args} --out-dir ${WORK_DIR}/${unit} --quiet
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "brdf-promgen ${args} failed (${rc}): ${err}")
  endif()
  file(GLOB fresh RELATIVE ${WORK_DIR}/${unit} ${WORK_DIR}/${unit}/*)
  file(GLOB committed RELATIVE ${ROM_DIR}/${unit} ${ROM_DIR}/${unit}/*)
  foreach(name IN LISTS fresh committed)
    if(NOT EXISTS ${ROM_DIR}/${unit}/${name} OR NOT EXISTS ${WORK_DIR}/${unit}/${name})
      list(APPEND stale rom/${unit}/${name})
      continue()
    endif()
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/${unit}/${name} ${ROM_DIR}/${unit}/${name}
      RESULT_VARIABLE diff)
    if(NOT diff EQUAL 0)
      list(APPEND stale rom/${unit}/${name})
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES stale)
foreach(base a_coeffs a_coeffs_k1 a_coeffs_k2 a_coeffs_k3)
  foreach(ext hex mif coe bin v json)
    set(name ${base}.${ext})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/${name} ${ROM_DIR}/${name}
      RESULT_VARIABLE diff)
    if(NOT diff EQUAL 0)
      list(APPEND stale rom/${name})
    endif()
  endforeach()
endforeach()
foreach(name brdf_format.vh datapaths.cmake)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/${name} ${RTL_DIR}/${name}
    RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    list(APPEND stale rtl/${name})
  endif()
endforeach()
if(stale)
  string(REPLACE ";" ", " stale "${stale}")
  message(FATAL_ERROR "stale generated files: ${stale}; run scripts/update-generated")
endif()
