# srec_cat, an independent reader of the MIF, must turn it into exactly the
# committed binary image (little-endian words of ceil(width / 8) bytes).
if(NOT SREC_CAT)
  message(FATAL_ERROR "srec_cat not found at configure time: install the Debian package srecord")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(
  COMMAND ${SREC_CAT} ${ROM_DIR}/a_coeffs.mif -mif -o ${WORK_DIR}/a_coeffs.bin -binary
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "srec_cat failed (${rc}): ${err}")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/a_coeffs.bin ${ROM_DIR}/a_coeffs.bin
  RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "srec_cat's binary of rom/a_coeffs.mif differs from rom/a_coeffs.bin")
endif()
