# scripts/compare-sweep, the check that two runs of the cost sweep (a local
# one and one under Slurm) give the same figures, on planted differences in
# the local quick run's sweep.csv. Labels slurm and cost.
if(NOT BRDF_COST)
  return()
endif()
set(first_config ${BRDF_COST_FIRST_CONFIG})
set(expect ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake)
set(work ${CMAKE_CURRENT_BINARY_DIR}/out)
set(local_csv ${CMAKE_BINARY_DIR}/tb/cost/out/quick/report/sweep.csv)
set(compare ${CMAKE_SOURCE_DIR}/scripts/compare-sweep)

# The checker: timing columns changed are still the same figures; one
# figure changed is a difference; malformed input is one line and exit 2.
add_test(NAME slurm.compare_plant
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plant_csv.sh ${local_csv} ${work}/planted)
set_tests_properties(slurm.compare_plant PROPERTIES FIXTURES_REQUIRED brdf_cost_quick
                     FIXTURES_SETUP brdf_slurm_planted)
# compare_test(<name> <rc> <regex> <file>): the local quick run's sweep.csv
# against a planted copy; bad input (exit 2) is one line on stderr.
function(compare_test name rc regex file)
  set(lines)
  if(rc EQUAL 2)
    set(lines -DEXPECT_STDERR_LINES=1)
  endif()
  add_test(NAME slurm.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}" ${lines} -P ${expect} --
            ${compare} ${local_csv} ${file})
  set_tests_properties(slurm.${name} PROPERTIES FIXTURES_REQUIRED brdf_slurm_planted)
endfunction()
compare_test(compare_ignores_timings 0 "the same figures: [0-9]+ rows, [0-9]+ columns compared, 5 timing columns ignored"
  ${work}/planted/timings.csv)
compare_test(compare_catches_figure 1
  "row ${first_config}, up5k_fmax_mhz: [0-9.]+ in .*sweep\\.csv, [0-9.]+ in .*figure\\.csv;1 figure differs"
  ${work}/planted/figure.csv)
compare_test(compare_refuses_short_row 2 "short\\.csv: line 2: expected [0-9]+ fields as in the header, got [0-9]+"
  ${work}/planted/short.csv)
compare_test(compare_refuses_other_csv 2 "not_csv\\.csv: line 1: expected the header of a sweep\\.csv"
  ${work}/planted/not_csv.csv)
compare_test(compare_refuses_missing_file 2 "nosuch\\.csv: cannot read the file" ${work}/planted/nosuch.csv)
foreach(name plant ignores_timings catches_figure refuses_short_row refuses_other_csv refuses_missing_file)
  set_tests_properties(slurm.compare_${name} PROPERTIES LABELS "slurm;cost")
endforeach()
