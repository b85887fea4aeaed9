# cmake -DREADME=FILE -DBUILD_DIR=DIR -P readme_test_count.cmake
# A count of the tests in the README ("runs 536 ctest tests") must be the
# count that ctest gives in this build; a README that names no count passes.
file(READ "${README}" text)
string(REGEX MATCH "([0-9]+) ctest tests" claim "${text}")
if(NOT claim)
  message(STATUS "${README}: names no test count")
  return()
endif()
set(claimed ${CMAKE_MATCH_1})
execute_process(COMMAND "${CMAKE_CTEST_COMMAND}" -N WORKING_DIRECTORY "${BUILD_DIR}"
                OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
string(REGEX MATCH "Total Tests: ([0-9]+)" total "${listing}")
if(NOT rc EQUAL 0 OR NOT total)
  message(FATAL_ERROR "ctest -N in ${BUILD_DIR} failed (${rc})")
endif()
if(NOT claimed EQUAL CMAKE_MATCH_1)
  message(FATAL_ERROR "${README}: says '${claim}'; ctest -N gives ${CMAKE_MATCH_1}")
endif()
