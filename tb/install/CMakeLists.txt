# The installed package (cmake/install.cmake) in a user's project: install
# into a temporary prefix, build tb/install/consumer against it, run it. Not
# in the sanitized tree, whose libraries need the sanitizers' runtime.
if(BRDF_SANITIZE)
  return()
endif()
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=consumer: 6 samples through brdf::sc::BrdfBlock, equal to brdf::fixed::spec"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES COST 10 FIXTURES_SETUP brdf_consumer)
# Its check bites: the block of one squaring stage (its image) is not the
# paper's datapath that the consumer compares with.
add_test(NAME install_consumer_check_bites
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=n=[0-9]+ cos=0x[0-9a-f]+: spec 0x[0-9a-f]+, golden 0x"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${CMAKE_CURRENT_BINARY_DIR}/work/build/consumer ${BRDF_ROM_DIR}/a_coeffs_k1.hex)
set_tests_properties(install_consumer_check_bites PROPERTIES FIXTURES_REQUIRED brdf_consumer)
