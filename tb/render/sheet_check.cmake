# cmake -DRENDER=<brdf-render> -DMETRICS=<brdf-image-metrics> -DPYTHON=/usr/bin/python3
#       -DSCENE=<json> -DDIR=<dir> -DCHECK=<sheet_check.py> -DROOT=<source dir>
#       -DLIST=<names> [-DPLANT=<ROW=NAME>] [-DEXPECT_RC=<code>] -P sheet_check.cmake
# Renders the sheet of LIST at 64x64 with its CSV, requires exactly the two
# files, then sheet_check.py compares each row with that configuration's
# single run; it must exit EXPECT_RC (default 0). PLANT: the check renders
# another configuration for one row (a planted fault).
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}/sheet" "${DIR}/runs")
if(NOT DEFINED EXPECT_RC)
  set(EXPECT_RC 0)
endif()
execute_process(COMMAND ${RENDER} ${SCENE} --size 64x64 --compare ${LIST} -o ${DIR}/sheet/sheet.png
                        --csv ${DIR}/sheet/sheet.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the sheet: expected exit code 0, got ${rc}")
endif()
file(GLOB written RELATIVE "${DIR}/sheet" "${DIR}/sheet/*" "${DIR}/sheet/.*")
list(SORT written)
if(NOT "${written}" STREQUAL "sheet.csv;sheet.png")
  message(FATAL_ERROR "expected exactly sheet.csv and sheet.png, found '${written}'")
endif()
set(plant)
if(PLANT)
  set(plant --plant ${PLANT})
endif()
execute_process(COMMAND ${PYTHON} ${CHECK} ${RENDER} ${METRICS} ${SCENE} 64x64 ${DIR}/sheet/sheet.csv
                        ${DIR}/runs ${ROOT} ${plant}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "sheet_check.py: expected exit code ${EXPECT_RC}, got ${rc}")
endif()
