add_subdirectory(unit)
add_subdirectory(rtl)
add_subdirectory(formal)
add_subdirectory(wave)
add_subdirectory(prom)
add_subdirectory(exhaustive)
add_subdirectory(icarus)
add_subdirectory(lockstep)
add_subdirectory(bench)
add_subdirectory(render)
add_subdirectory(figures)
add_subdirectory(stability)
add_subdirectory(cost)
add_subdirectory(slurm)
add_subdirectory(fuzz)
add_subdirectory(systemc)
add_subdirectory(mutation)
add_subdirectory(install)


# The longest tests carry a COST, in the folder that defines them: ctest
# orders a run by the times of the last one in the same tree, and a fresh
# tree (CI's) has none, so it ran the tests in the order above and left the
# long fuzz replays to the end, on one core.

# The README names no test count that ctest contradicts; the check fails on
# a README that names a stale one.
set(readme_count ${CMAKE_CURRENT_SOURCE_DIR}/cmake/readme_test_count.cmake)
add_test(NAME readme.test_count
  COMMAND ${CMAKE_COMMAND} -DREADME=${CMAKE_SOURCE_DIR}/README.md -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -P ${readme_count})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/stale_readme.md "scripts/test runs 1 ctest tests\n")
add_test(NAME readme.test_count_catches_a_stale_count
  COMMAND ${CMAKE_COMMAND} -DREADME=${CMAKE_CURRENT_BINARY_DIR}/stale_readme.md
          -DBUILD_DIR=${CMAKE_BINARY_DIR} -P ${readme_count})
set_tests_properties(readme.test_count_catches_a_stale_count PROPERTIES
  PASS_REGULAR_EXPRESSION "says '1 ctest tests'; ctest -N gives [0-9]+")
