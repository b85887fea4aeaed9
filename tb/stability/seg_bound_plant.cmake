# cmake -DCSV=<bound.csv> -DOUT=<copy> -DN=<n> -DABS=<value> -P seg_bound_plant.cmake
# Copies CSV to OUT with n's certified_abs (the second field) replaced by
# ABS: a planted fault that brdf-seg-bound check must catch.
file(STRINGS ${CSV} lines)
set(text "")
set(planted OFF)
foreach(line IN LISTS lines)
  if(line MATCHES "^${N},[^,]*,(.*)$")
    set(line "${N},${ABS},${CMAKE_MATCH_1}")
    set(planted ON)
  endif()
  string(APPEND text "${line}\n")
endforeach()
if(NOT planted)
  message(FATAL_ERROR "${CSV}: no row of n ${N}")
endif()
file(WRITE ${OUT} "${text}")
