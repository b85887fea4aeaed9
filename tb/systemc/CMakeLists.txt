# Unit tests of the SystemC model against the golden model; each test case
# elaborates SystemC, so each runs in its own process.
# Compiled once: tb/mutation links the same objects to a
# model built from mutated sources.
add_library(brdf_sc_test_objects OBJECT brdf_sc_test.cpp brdf_seg_test.cpp)
target_compile_definitions(brdf_sc_test_objects PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(brdf_sc_test_objects PRIVATE brdf_sc Catch2::Catch2)
add_executable(brdf_sc_tests $<TARGET_OBJECTS:brdf_sc_test_objects>)
target_link_libraries(brdf_sc_tests PRIVATE brdf_sc Catch2::Catch2WithMain)
catch_discover_tests(brdf_sc_tests TEST_PREFIX "sc_model.")


# A second implementation: the model reaches only the golden formats and the
# PROM image loader, and never its arithmetic; and the check bites on a
# planted include of the golden datapath.
set(independent "-DHEADER_DIRS=${CMAKE_SOURCE_DIR}/model/golden;${CMAKE_SOURCE_DIR}/model/io"
    -P ${CMAKE_SOURCE_DIR}/tb/cmake/check_sc_independent.cmake)
add_test(NAME sc_model.independent_of_golden_arithmetic
  COMMAND ${CMAKE_COMMAND} -DSC_DIR=${CMAKE_SOURCE_DIR}/model/systemc/brdf_sc ${independent})
set(planted ${CMAKE_CURRENT_BINARY_DIR}/planted_dependency)
file(WRITE ${planted}/parts.h "#include \"brdf/format.h\"\n#include \"brdf/squarings.h\"\n")
add_test(NAME sc_model.independence_check_bites
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=parts\\.h: includes brdf/squarings\\.h"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${CMAKE_COMMAND} -DSC_DIR=${planted} ${independent})
# The segmented quadratic's formats header may be included, its functions
# never called: a planted call of the golden ADDR, qualified, and one made
# visible by a using-declaration, are caught.
function(independence_bites name file text regex)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/planted_${name})
  file(WRITE ${dir}/${file} "#include \"brdf/seg_unit.h\"\n${text}\n")
  add_test(NAME sc_model.independence_check_bites_on_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=${regex}"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} -DSC_DIR=${dir} ${independent})
endfunction()
independence_bites(seg seg_parts.h "inline auto f() { return brdf::seg::address_stage(1, 2); }"
  "seg_parts\\.h: uses the golden arithmetic \\(seg::address_stage")
independence_bites(seg_using brdf_seg.cpp "using brdf::seg::mul2_stage;"
  "brdf_seg\\.cpp: uses the golden arithmetic \\(using brdf::seg::")
