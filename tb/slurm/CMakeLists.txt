# The cost sweep under Slurm (scripts/cost --slurm, docs/slurm.md): a
# single-node cluster on localhost (cluster.sh) runs the quick sweep, whose
# sweep.csv must hold the local quick run's figures (cost.sweep_quick), and a
# sweep whose task fails, which must name the task and write no report. Then
# the checker of that comparison, scripts/compare-sweep, on planted
# differences. Label slurm; the checker's tests also cost.
#
# The cluster needs root and Debian's slurm-wlm and munge: without them every
# test that needs it is skipped (exit 77) and says why.
if(NOT BRDF_COST)
  return()
endif()
set(first_config ${BRDF_COST_FIRST_CONFIG})
set(expect ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake)
set(absent ${CMAKE_SOURCE_DIR}/tb/cost/expect_absent.cmake)
set(cluster_sh ${CMAKE_CURRENT_SOURCE_DIR}/cluster.sh)
set(cluster ${CMAKE_CURRENT_BINARY_DIR}/cluster)
set(work ${CMAKE_CURRENT_BINARY_DIR}/out)
set(local_csv ${CMAKE_BINARY_DIR}/tb/cost/out/quick/report/sweep.csv)
set(sweep ${CMAKE_SOURCE_DIR}/scripts/cost --quick --no-build --build ${CMAKE_BINARY_DIR})
set(compare ${CMAKE_SOURCE_DIR}/scripts/compare-sweep)
# Every task gets five minutes: a hung one is ended by Slurm, not by ctest.
set(sbatch --slurm --time=5)

# The cluster: started once, stopped after the last test that needs it, also
# when one fails or times out (ctest runs a fixture's cleanup regardless).
add_test(NAME slurm.cluster_start COMMAND ${cluster_sh} start ${cluster})
add_test(NAME slurm.cluster_stop COMMAND ${cluster_sh} stop ${cluster})
set_tests_properties(slurm.cluster_start PROPERTIES FIXTURES_SETUP brdf_slurm_cluster)
set_tests_properties(slurm.cluster_stop PROPERTIES FIXTURES_CLEANUP brdf_slurm_cluster)
add_test(NAME slurm.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${work})
set_tests_properties(slurm.clean PROPERTIES FIXTURES_SETUP brdf_slurm_clean)

# A test in the cluster: its command runs with SLURM_CONF set, through
# "${in_cluster}", which skips it when the cluster could not start.
# (add_test itself, not a function: a function's arguments would split the
# regex lists of expect.cmake at their ';'.)
set(in_cluster ${cluster_sh} exec ${cluster} --)
function(cluster_test name)
  set_tests_properties(slurm.${name} PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 180
                       FIXTURES_REQUIRED "brdf_slurm_cluster;brdf_slurm_clean")
endfunction()

# The quick sweep as a one-task job array, then its figures against the
# local quick run's.
add_test(NAME slurm.sweep_quick COMMAND ${in_cluster} ${CMAKE_COMMAND} -DEXPECT_RC=0
  "-DEXPECT_REGEX=submitted Slurm job [0-9]+: 1 array task;sweep task: ${first_config}: RTL, Slurm job [0-9]+ on ;brdf-cost-rtl-${first_config}: the RTL equals the golden datapath at every code of 5 n;brdf-cost pnr: ${first_config} on up5k: fmax [0-9.]+ MHz;all 1 task\\(s\\) completed with their files;brdf-cost report: wrote .*report\\.md, sweep\\.csv;quick run done"
  -P ${expect} -- ${sweep} --work ${work}/quick --out ${work}/quick/report ${sbatch})
cluster_test(sweep_quick)
set_tests_properties(slurm.sweep_quick PROPERTIES FIXTURES_SETUP brdf_slurm_quick COST 10)
add_test(NAME slurm.sweep_matches_local COMMAND ${in_cluster} ${CMAKE_COMMAND} -DEXPECT_RC=0
  "-DEXPECT_REGEX=the same figures: [0-9]+ rows"
  -P ${expect} -- ${compare} ${local_csv} ${work}/quick/report/sweep.csv)
cluster_test(sweep_matches_local)
set_property(TEST slurm.sweep_matches_local APPEND PROPERTY FIXTURES_REQUIRED
             brdf_cost_quick brdf_slurm_quick)

# A task that fails for real: Yosys is not where --yosys says. The task is
# named by its array index and configuration, the sweep exits 2 and writes
# no report.
add_test(NAME slurm.failed_task_reported COMMAND ${in_cluster} ${CMAKE_COMMAND} -DEXPECT_RC=2
  "-DEXPECT_REGEX=array task 0 of job [0-9]+ \\(configuration ${first_config}\\): FAILED, exit 2:0;brdf-cost: /nonexistent/yosys: cannot run;1 of 1 array task\\(s\\) of job [0-9]+ failed; no report written"
  -P ${expect} -- ${sweep} --yosys /nonexistent/yosys --work ${work}/fail
  --out ${work}/fail/report ${sbatch})
cluster_test(failed_task_reported)
set_tests_properties(slurm.failed_task_reported PROPERTIES FIXTURES_SETUP brdf_slurm_failed COST 8)
add_test(NAME slurm.failed_task_left_no_report
  COMMAND ${in_cluster} ${CMAKE_COMMAND} -DPATH=${work}/fail/report -P ${absent})
cluster_test(failed_task_left_no_report)
set_property(TEST slurm.failed_task_left_no_report APPEND PROPERTY FIXTURES_REQUIRED
             brdf_slurm_failed)

# The checker: timing columns changed are still the same figures; one
# figure changed is a difference; malformed input is one line and exit 2.
add_test(NAME slurm.compare_plant
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plant_csv.sh ${local_csv} ${work}/planted)
set_tests_properties(slurm.compare_plant PROPERTIES FIXTURES_REQUIRED "brdf_cost_quick;brdf_slurm_clean"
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
set_tests_properties(slurm.cluster_start slurm.cluster_stop slurm.clean PROPERTIES LABELS slurm
                     SKIP_RETURN_CODE 77)
