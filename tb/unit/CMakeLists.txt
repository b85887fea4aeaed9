# Catch2 unit tests of the golden reference.
add_executable(golden_tests
  coeff_test.cpp
  shading_test.cpp
  fixed_test.cpp
  squarings_test.cpp
  pow_unit_test.cpp
  seg_unit_test.cpp
)
target_link_libraries(golden_tests PRIVATE brdf_golden Catch2::Catch2WithMain brdf_quadmath)
# The pow unit's whole-unit test takes 3 n instead of 11 under the sanitizers,
# and the segmented quadratic's every 37th n instead of every n
# (the same code paths; its time counts twice in CI).
target_compile_definitions(golden_tests PRIVATE BRDF_POW_QUICK=$<BOOL:${BRDF_SANITIZE}>
                                                 BRDF_SEG_QUICK=$<BOOL:${BRDF_SANITIZE}>)
catch_discover_tests(golden_tests TEST_PREFIX "golden.")

# brdf-accuracy --pow (docs/pow.md) refuses a configuration it does not
# have, in one line; the figures themselves take 35 s of CPU and are not run here.
add_test(NAME golden.pow_accuracy_refuses_unknown_config
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 -DEXPECT_STDERR_LINES=1
          "-DEXPECT_REGEX=^brdf-accuracy: --pow: no configuration 'nosuch'; expected all or( [A-Za-z0-9_]+)+"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- $<TARGET_FILE:brdf-accuracy> --pow nosuch)
