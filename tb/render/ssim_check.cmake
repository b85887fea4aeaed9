# cmake -DRENDER=<brdf-render> -DMETRICS=<brdf-image-metrics> -DPYTHON=/usr/bin/python3
#       -DSCENE=<json> -DDIR=<dir> -DCHECK=<ssim_check.py> [-DPLANT=<args>]
#       [-DEXPECT_RC=<code>] -P ssim_check.cmake
# The fixture: the scene at 64x64 through the exact engine and the golden
# engine with its heat map. Then ssim_check.py compares brdf-image-metrics
# with scikit-image on two pairs, exact against golden (close: SSIM near 1)
# and exact against the heat map (far apart), each expected to exit
# EXPECT_RC (default 0); PLANT goes to brdf-image-metrics (a planted fault).
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
if(NOT DEFINED EXPECT_RC)
  set(EXPECT_RC 0)
endif()
foreach(run "exact;--engine;exact" "golden;--heatmap;${DIR}/heat.png")
  list(POP_FRONT run name)
  execute_process(COMMAND ${RENDER} ${SCENE} --size 64x64 -o ${DIR}/${name}.png ${run}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rendering the fixture (${name}) failed: ${err}")
  endif()
endforeach()
set(plant)
if(PLANT)
  set(plant -- ${PLANT})
endif()
execute_process(COMMAND ${PYTHON} ${CHECK} ${METRICS} ${DIR}/exact.png ${DIR}/golden.png
                        ${DIR}/heat.png ${plant}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "expected exit code ${EXPECT_RC}, got ${rc}")
endif()
