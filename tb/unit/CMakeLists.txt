# Catch2 unit tests of the golden reference.
add_executable(golden_tests
  coeff_test.cpp
  shading_test.cpp
  fixed_test.cpp
  squarings_test.cpp
  pow_unit_test.cpp
)
target_link_libraries(golden_tests PRIVATE brdf_golden Catch2::Catch2WithMain brdf_quadmath)
catch_discover_tests(golden_tests TEST_PREFIX "golden.")
