# cmake -DTOOL=<brdf-seg-bound> -DSOLLYA=<sollya or NOTFOUND> -DN_LIST=<n,...>
#       -DCSV=<bound.csv> -DWORK=<dir> -P seg_bound_live.cmake
# Runs Sollya live on the n of N_LIST (brdf-seg-bound's input from the
# committed image), then checks the CSV against those bounds and as a whole
# (brdf-seg-bound check): its output and exit status are the test's.
if(NOT SOLLYA)
  message(FATAL_ERROR "sollya not found (scripts/lib/setup.sh installs it; Debian: apt-get install sollya)")
endif()
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${TOOL} sollya --n-list ${N_LIST} OUTPUT_FILE ${WORK}/live.sollya
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "brdf-seg-bound sollya exited ${rc}")
endif()
execute_process(COMMAND ${SOLLYA} --flush ${WORK}/live.sollya OUTPUT_FILE ${WORK}/live.out
                ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sollya exited ${rc}: ${err}")
endif()
execute_process(COMMAND ${TOOL} check --csv ${CSV} --sollya-output ${WORK}/live.out
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "brdf-seg-bound check exited ${rc}")
endif()
