# The SystemC model of the block: the parts of the paper's Fig. 1 as modules,
# joined by member-function calls from one SC_METHOD in the top.
add_library(brdf_sc
  brdf_sc/brdf_block.cpp
)
target_include_directories(brdf_sc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_sc PUBLIC PkgConfig::SYSTEMC brdf_golden)

# Unit tests; each test case elaborates SystemC, so each runs in its own process.
add_executable(brdf_sc_tests test/brdf_sc_test.cpp)
target_compile_definitions(brdf_sc_tests PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(brdf_sc_tests PRIVATE brdf_sc Catch2::Catch2)
catch_discover_tests(brdf_sc_tests TEST_PREFIX "sc_model.")
