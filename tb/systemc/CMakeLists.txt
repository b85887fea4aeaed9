# Unit tests of the SystemC model against the golden model; each test case
# elaborates SystemC, so each runs in its own process.
add_executable(brdf_sc_tests brdf_sc_test.cpp)
target_compile_definitions(brdf_sc_tests PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(brdf_sc_tests PRIVATE brdf_sc Catch2::Catch2)
catch_discover_tests(brdf_sc_tests TEST_PREFIX "sc_model.")
