# The PROM image set: committed images fresh (OpenTitan's check-generated),
# formats consistent with each other and with srec_cat, brdf-promgen's errors
# clean, load_checked_prom strict.
find_program(SREC_CAT srec_cat)
if(NOT SREC_CAT)
  # The tests then fail saying so, rather than pass without checking.
  set(SREC_CAT "")
endif()

add_executable(prom_tests prom_image_test.cpp datapath_test.cpp)
target_link_libraries(prom_tests PRIVATE brdf_io Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(prom_tests PRIVATE
  BRDF_ROM_DIR="${BRDF_ROM_DIR}"
  BRDF_RTL_DIR="${BRDF_RTL_DIR}"
  BRDF_PROMGEN="$<TARGET_FILE:brdf-promgen>"
  BRDF_SREC_CAT="${SREC_CAT}"
  BRDF_PROM_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
)
add_dependencies(prom_tests brdf-promgen)
catch_discover_tests(prom_tests TEST_PREFIX "prom.")

# The same two checks through the tools alone, as CI would run them.
add_test(NAME prom.check_generated
  COMMAND ${CMAKE_COMMAND}
    -DPROMGEN=$<TARGET_FILE:brdf-promgen>
    -DROM_DIR=${BRDF_ROM_DIR}
    -DRTL_DIR=${BRDF_RTL_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/check_generated
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
set_tests_properties(prom.check_generated PROPERTIES COST 3)  # seconds (tb/CMakeLists.txt)
# The check bites on the datapath table: an rtl/ whose datapaths.cmake gives
# the block another latency is stale.
file(READ ${BRDF_RTL_DIR}/datapaths.cmake datapaths_text)
string(REPLACE "BRDF_DATAPATH_block_LATENCIES 4 " "BRDF_DATAPATH_block_LATENCIES 3 " datapaths_text
       "${datapaths_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/stale_rtl/datapaths.cmake "${datapaths_text}")
configure_file(${BRDF_RTL_DIR}/brdf_format.vh ${CMAKE_CURRENT_BINARY_DIR}/stale_rtl/brdf_format.vh
               COPYONLY)
add_test(NAME prom.check_generated_catches_a_stale_datapath_table
  COMMAND ${CMAKE_COMMAND}
    -DPROMGEN=$<TARGET_FILE:brdf-promgen>
    -DROM_DIR=${BRDF_ROM_DIR}
    -DRTL_DIR=${CMAKE_CURRENT_BINARY_DIR}/stale_rtl
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/check_generated_stale
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
set_tests_properties(prom.check_generated_catches_a_stale_datapath_table PROPERTIES
  PASS_REGULAR_EXPRESSION "stale generated files: rtl/datapaths.cmake; run scripts/update-generated"
  COST 3)
add_test(NAME prom.srec_cat_mif_to_bin
  COMMAND ${CMAKE_COMMAND}
    -DSREC_CAT=${SREC_CAT}
    -DROM_DIR=${BRDF_ROM_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/srec_bin
    -P ${CMAKE_CURRENT_SOURCE_DIR}/srec_bin.cmake)
