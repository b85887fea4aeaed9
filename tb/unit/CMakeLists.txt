# Catch2 unit tests of the golden reference.
add_executable(golden_tests
  coeff_test.cpp
  shading_test.cpp
  fixed_test.cpp
  squarings_test.cpp
  pow_unit_test.cpp
)
target_link_libraries(golden_tests PRIVATE brdf_golden Catch2::Catch2WithMain brdf_quadmath)
# The pow unit's whole-unit test takes 3 n instead of 11 under the sanitizers
# (the same code paths; its time counts twice in CI).
target_compile_definitions(golden_tests PRIVATE BRDF_POW_QUICK=$<BOOL:${BRDF_SANITIZE}>)
catch_discover_tests(golden_tests TEST_PREFIX "golden.")
