# The checks of the cost sweep (model/cost): its unit tests, the quick run
# through the whole pipeline, and each stage's failures.
if(NOT BRDF_COST)
  return()
endif()
set_property(DIRECTORY PROPERTY LABELS cost)
set(configs ${BRDF_COST_CONFIGS})
set(harness ${BRDF_COST_HARNESS})
set(first_config ${BRDF_COST_FIRST_CONFIG})
add_executable(cost_tests cost_test.cpp)
target_link_libraries(cost_tests PRIVATE brdf_cost Catch2::Catch2WithMain)
target_compile_definitions(cost_tests PRIVATE BRDF_COST_CONFIGS="${configs}"
                           BRDF_COST_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
                           BRDF_COST_SEG_HEX="${BRDF_ROM_DIR}/seg/seg8.hex"
                           BRDF_COST_PLOT_DIR="${BRDF_COST_PLOT_DIR}"
                           BRDF_COST_GNUPLOT="${BRDF_COST_GNUPLOT}"
                           BRDF_COST_TEST_WORK="${CMAKE_CURRENT_BINARY_DIR}/out/unit")
catch_discover_tests(cost_tests TEST_PREFIX "cost.")

set(expect ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake)
set(work ${CMAKE_CURRENT_BINARY_DIR}/out)
set(cost $<TARGET_FILE:brdf-cost>)

# The whole pipeline on its quick subset: the first configuration through the
# RTL on a few n and through Yosys and nextpnr on the UP5K, the golden
# methods on the same n, a few benchmarks, the report and its plots.
add_test(NAME cost.sweep_quick
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=brdf-cost-rtl-${first_config}: the RTL equals the golden datapath at every code of 5 n;brdf-cost pnr: ${first_config} on up5k: fmax [0-9.]+ MHz;brdf-cost report: wrote .*report\\.md, sweep\\.csv, precision\\.csv and the plots;quick run done"
          "-DEXPECT_NO_REGEX=[Ww]arning;\\.gp\" line [0-9]+"
          -P ${expect} -- ${CMAKE_SOURCE_DIR}/scripts/cost --quick --no-build
          --build ${CMAKE_BINARY_DIR} --work ${work}/quick --out ${work}/quick/report)
set_tests_properties(cost.sweep_quick PROPERTIES FIXTURES_SETUP brdf_cost_quick COST 8)
# The report's plotting step says nothing on stderr: gnuplot meets no empty
# series and no empty range, though the quick run has one point per plot
# and no HX8K or pow unit rows.
add_test(NAME cost.report_plots_without_warnings
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=brdf-cost report: wrote .* and the plots"
          -DEXPECT_STDERR_LINES=0
          -P ${expect} -- ${cost} report --work ${work}/quick --out ${work}/quiet
          --machine test --command test --seconds 0)
set_tests_properties(cost.report_plots_without_warnings PROPERTIES FIXTURES_REQUIRED brdf_cost_quick)

# scripts/cost on a bad command line: one line named after the script, exit
# 2, before it builds or runs anything.
function(cost_script_bad_usage name regex)
  add_test(NAME cost.script_bad_usage_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=${regex}" -DEXPECT_STDERR_LINES=1
            -P ${expect} -- ${CMAKE_SOURCE_DIR}/scripts/cost ${ARGN})
endfunction()
cost_script_bad_usage(unknown "^cost: unknown option '--bogus'. see --help" --bogus)
cost_script_bad_usage(missing_value "^cost: --out: expected a folder. see --help" --out)
# (A last, unknown argument: a script that took --quick for the folder stops
# there rather than running a sweep.)
cost_script_bad_usage(option_as_value "^cost: --work: expected a folder. see --help" --work --quick --bogus)
cost_script_bad_usage(seeds_missing "^cost: --seeds: expected seeds, e.g. 1,2,3. see --help" --seeds)
# A bad --seeds: brdf-cost's own line, before any stage runs.
add_test(NAME cost.script_refuses_bad_seeds
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
          "-DEXPECT_REGEX=^brdf-cost: --seeds: expected increasing seeds in 1\\.\\.2147483647 separated by commas, got 'x'"
          "-DEXPECT_NO_REGEX=1/5 golden" -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${CMAKE_SOURCE_DIR}/scripts/cost --quick --no-build
          --build ${CMAKE_BINARY_DIR} --work ${work}/bad_seeds --out ${work}/bad_seeds/report
          --seeds 1,x)

# cost_pnr_first_row(<what> <row regex> <report regex> <cost>): the first
# row of configs.txt that <row regex> matches through the same flow
# (synth_ice40 -dsp, check -assert, nextpnr) on the UP5K, cost.pnr_<what>_up5k;
# the report's line must go on with <report regex>.
function(cost_pnr_first_row what row_regex report_regex test_cost)
  file(STRINGS ${configs} lines REGEX "${row_regex}")
  list(GET lines 0 first)
  string(REGEX MATCH "^[A-Za-z0-9_]+" first "${first}")
  add_test(NAME cost.pnr_${what}_up5k
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=brdf-cost pnr: ${first} on up5k: fmax [0-9.]+ MHz${report_regex}"
            -P ${expect} -- ${cost} pnr --config ${first} --device up5k --work ${work}/${what}
            --out ${work}/${what}/pnr.json --seeds 1)
  set_tests_properties(cost.pnr_${what}_up5k PROPERTIES COST ${test_cost})
endfunction()
# The stream wrapper's row, and the pow unit's (its latency too).
cost_pnr_first_row(stream "^[A-Za-z0-9_]+[ \t].*[ \t]stream[ \t]*$" "" 20)
cost_pnr_first_row(pow "^[A-Za-z0-9_]+[ \t]+pow[ \t]" ", 10 cycles" 12)
cost_pnr_first_row(seg "^[A-Za-z0-9_]+[ \t]+seg[ \t]*(#.*)?$" ", 4 cycles" 12)

# A failed tool, a missing report, a malformed report: one line, exit 2.
add_test(NAME cost.pnr_reports_failed_yosys
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
          "-DEXPECT_REGEX=^brdf-cost: yosys failed \\(exit 1\\) for ${first_config} on up5k: .*\\(log .*yosys\\.log\\)"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${cost} pnr --config ${first_config} --device up5k --work ${work}/fail1 --yosys false)
add_test(NAME cost.pnr_reports_failed_nextpnr
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
          "-DEXPECT_REGEX=^brdf-cost: nextpnr-ice40 failed \\(exit [0-9]+\\) for ${first_config} on hx8k, seed 1: ERROR: .*\\(log .*seed1\\.nextpnr\\.log\\)"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${cost} pnr --config ${first_config} --device hx8k --work ${work}/fail2 --yosys true)
add_test(NAME cost.pnr_reports_missing_report
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
          "-DEXPECT_REGEX=report\\.json: nextpnr-ice40 exited 0 but wrote no report for ${first_config} on up5k"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${cost} pnr --config ${first_config} --device up5k --work ${work}/fail3
          --yosys true --nextpnr true)
# The best of the seeds, with a stand-in nextpnr whose Fmax is known per
# seed (fake_nextpnr.sh: 50, 60, 55, then 40 MHz); one synthesis.
set(fake_nextpnr ${CMAKE_CURRENT_SOURCE_DIR}/fake_nextpnr.sh)
add_test(NAME cost.pnr_best_of_seeds
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=brdf-cost pnr: ${first_config} on up5k: fmax 60\\.00 MHz, 4 cycles = 66\\.7 ns; 300 LC of 5280, 5 DSP, 6 RAM; best of seeds 1/2/3: 50\\.00/60\\.00/55\\.00 MHz \\(seed 2\\)"
          -P ${expect} -- ${cost} pnr --config ${first_config} --device up5k --work ${work}/seeds
          --out ${work}/seeds/pnr.json --seeds 1,2,3 --yosys true --nextpnr ${fake_nextpnr})
add_test(NAME cost.pnr_best_of_other_seeds
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=fmax 55\\.00 MHz, 4 cycles = 72\\.7 ns; .* best of seeds 3/4: 55\\.00/40\\.00 MHz \\(seed 3\\)"
          -P ${expect} -- ${cost} pnr --config ${first_config} --device up5k --work ${work}/seeds2
          --seeds 3,4 --yosys true --nextpnr ${fake_nextpnr})
add_test(NAME cost.pnr_refuses_bad_seeds
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
          "-DEXPECT_REGEX=^brdf-cost: --seeds: expected increasing seeds in 1\\.\\.2147483647 separated by commas, got '1'"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${cost} pnr --config ${first_config} --device up5k --work ${work}/seeds3
          --seeds 2,1)
add_test(NAME cost.seeds_default
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=^1 2 3\n$"
          -P ${expect} -- ${cost} seeds)
add_test(NAME cost.pnr_refuses_unknown_config
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--config: no configuration 'nosuch' in .*configs\\.txt"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${cost} pnr --config nosuch --device up5k --work ${work}/fail4)
add_test(NAME cost.pnr_refuses_unknown_device
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--device: expected hx8k or up5k, got 'ecp5'"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${cost} pnr --config ${first_config} --device ecp5 --work ${work}/fail5)
add_test(NAME cost.parse_report_good
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=clock clk_i\\$SB_IO_IN_\\$glb_clk, fmax 56\\.74 MHz, 285 LC of 5280, 5 DSP, 6 RAM"
          -P ${expect} -- ${cost} parse-report ${CMAKE_CURRENT_SOURCE_DIR}/testdata/up5k_report.json)
foreach(bad not_json no_clock no_lc bad_fmax)
  set(regex_not_json "not_json\\.json: expected nextpnr's JSON report \\(an object\\), got no valid JSON")
  set(regex_no_clock "no_clock\\.json: fmax: expected one clock named clk_i\\.\\.\\., found 0")
  set(regex_no_lc "no_lc\\.json: utilization\\.ICESTORM_LC\\.used: expected a count")
  set(regex_bad_fmax "bad_fmax\\.json: fmax\\.clk_i\\$SB_IO_IN_\\$glb_clk\\.achieved: expected a frequency in MHz above 0")
  add_test(NAME cost.parse_report_refuses_${bad}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=${regex_${bad}}" -DEXPECT_STDERR_LINES=1
            -P ${expect} -- ${cost} parse-report ${CMAKE_CURRENT_SOURCE_DIR}/testdata/${bad}.json)
endforeach()

# The RTL stage catches a planted PROM fault against the golden datapath.
add_test(NAME cost.rtl_catches_prom_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=brdf-cost-rtl-${first_config}: at n=300, cos code [0-9]+ the RTL gives [0-9]+, the golden datapath [0-9]+"
          -P ${expect} -- $<TARGET_FILE:brdf-cost-rtl-${first_config}> --n-list 300
          --bench-seconds 0 --fault-prom 300:12)

# The segmented quadratic's RTL stage catches a planted PROM fault against
# seg::seg_unit (its Verilated build exists with BRDF_COST_ALL_CONFIGS),
# and refuses a bad one in one line.
file(STRINGS ${configs} seg_rows REGEX "^[A-Za-z0-9_]+[ \t]+seg[ \t]*(#.*)?$")
set(seg_row none)
if(seg_rows)
  list(GET seg_rows 0 seg_row)
  string(REGEX MATCH "^[A-Za-z0-9_]+" seg_row "${seg_row}")
endif()
if(TARGET brdf-cost-rtl-${seg_row})
  # Word 648 is set 81 (n = 288..319), segment 0; bit 17 is half of its C.
  add_test(NAME cost.rtl_seg_catches_prom_fault
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=brdf-cost-rtl-${seg_row}: at n=300, cos code [0-9]+ the RTL gives [0-9]+, the golden seg::seg_unit [0-9]+"
            -P ${expect} -- $<TARGET_FILE:brdf-cost-rtl-${seg_row}> --n-list 300
            --bench-seconds 0 --fault-prom 648:17)
  add_test(NAME cost.rtl_seg_refuses_bad_fault
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
            "-DEXPECT_REGEX=^brdf-cost-rtl-${seg_row}: --fault-prom: expected ADDR:BIT, ADDR 0\\.\\.1023, BIT 0\\.\\.53, got '1:54'"
            -DEXPECT_STDERR_LINES=1
            -P ${expect} -- $<TARGET_FILE:brdf-cost-rtl-${seg_row}> --fault-prom 1:54)
endif()

# The report: doctored stage files from the quick run.
add_test(NAME cost.report_bad_work_setup
  COMMAND ${CMAKE_COMMAND} -DSRC=${work}/quick -DOUT=${work}/bad -DFIRST=${first_config}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_bad_work.cmake)
set_tests_properties(cost.report_bad_work_setup PROPERTIES FIXTURES_REQUIRED brdf_cost_quick
                     FIXTURES_SETUP brdf_cost_bad)
# cost_report_test(<name> <rc> <regex> <work> <out>): brdf-cost report on a
# doctored work folder, one line on stderr.
function(cost_report_test name rc regex work_dir out_dir)
  add_test(NAME cost.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}" -DEXPECT_STDERR_LINES=1
            -P ${expect} -- ${cost} report --work ${work_dir} --out ${out_dir} --no-png)
endfunction()
cost_report_test(report_catches_rtl_golden_difference 1
  "rtl/${first_config}\\.json: ${first_config} differs from the golden model: rel_1000: RTL 0\\.5 "
  ${work}/bad/differs ${work}/bad/out1)
cost_report_test(report_refuses_stale_config 2
  "pnr/${first_config}-up5k\\.json: config: expected ${first_config} as .*configs\\.txt defines it"
  ${work}/bad/stale ${work}/bad/out2)
cost_report_test(report_refuses_malformed_rtl 2
  "rtl/${first_config}\\.json: accuracy\\.rel_1000: expected an object, missing"
  ${work}/bad/malformed ${work}/bad/out3)
# A failed plot writes nothing: not the report, not the CSV.
add_test(NAME cost.report_failed_plot_writes_nothing
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=gnuplot failed \\(exit 1\\), no pareto_latency\\.png"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${cost} report --work ${work}/quick --out ${work}/bad/out4
          --gnuplot false)
add_test(NAME cost.report_failed_plot_left_no_file
  COMMAND ${CMAKE_COMMAND} -DPATH=${work}/bad/out4/report.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_absent.cmake)
set_tests_properties(cost.report_failed_plot_left_no_file PROPERTIES
                     DEPENDS cost.report_failed_plot_writes_nothing)
set_tests_properties(cost.report_catches_rtl_golden_difference cost.report_refuses_stale_config
                     cost.report_refuses_malformed_rtl cost.report_failed_plot_writes_nothing
                     cost.report_failed_plot_left_no_file
                     PROPERTIES FIXTURES_REQUIRED brdf_cost_bad)
# The harness is lint-clean like the RTL for each design, the block and the
# stream wrapper with and without squarings, each read with its own files
# alone (brdf_timing_shell.v beside it; a design not picked needs none).
get_property(rtl_sources GLOBAL PROPERTY BRDF_RTL_SOURCES)
get_property(pow_rtl_sources GLOBAL PROPERTY BRDF_POW_RTL_SOURCES)
set(harness_lint verilator --lint-only -Wall -I${BRDF_RTL_DIR} --top-module brdf_timing_harness
    ${harness} ${BRDF_COST_HARNESS_SHELL})
set(block_sources ${rtl_sources})
set(stream_sources ${rtl_sources} ${BRDF_RTL_DIR}/brdf_stream.v)
# The same with Pipeline and OutReg set: each branch of the harness that
# hands them on (the stream wrapper hands its Pipeline to its block).
set(block_variants "" _pipeline)
set(stream_variants "" _pipeline _out_reg _pipeline_out_reg)
set(variant_ "")
set(variant_pipeline -GPipeline=1)
set(variant_out_reg -GOutReg=1)
set(variant_pipeline_out_reg -GPipeline=1 -GOutReg=1)
foreach(k 0 3)
  set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
  if(k EQUAL 0)
    set(image ${BRDF_ROM_DIR}/a_coeffs.hex)
  endif()
  foreach(design block stream)
    foreach(variant IN LISTS ${design}_variants)
      add_test(NAME cost.harness_lint_${design}${variant}_k${k}
        COMMAND ${harness_lint} -GDesign=\"${design}\" -GSquarings=${k} -GPromFile=\"${image}\"
                ${variant${variant}} ${${design}_sources})
    endforeach()
  endforeach()
endforeach()
add_test(NAME cost.harness_lint_pow COMMAND ${harness_lint} -GDesign=\"pow\" ${pow_rtl_sources})
# The segmented quadratic, with its PROM image.
get_property(seg_rtl_sources GLOBAL PROPERTY BRDF_SEG_RTL_SOURCES)
add_test(NAME cost.harness_lint_seg
  COMMAND ${harness_lint} -GDesign=\"seg\" -GPromFile=\"${BRDF_ROM_DIR}/seg/seg8.hex\"
          ${seg_rtl_sources})
# What the harness refuses stops elaboration by a missing module named after
# the rule: a design it does not know, a stream wrapper of other widths.
add_test(NAME cost.harness_refuses_unknown_design
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=module: 'brdf_timing_harness_Design_must_be_block_stream_pow_or_seg'"
          -P ${expect} -- ${harness_lint} -GDesign=\"bogus\" ${block_sources})
add_test(NAME cost.harness_refuses_stream_widths
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=module: 'brdf_timing_harness_stream_has_the_default_widths_only'"
          -P ${expect} -- ${harness_lint} -GDesign=\"stream\" -GAFrac=8
          -GPromFile=\"${BRDF_ROM_DIR}/a_coeffs.hex\" ${stream_sources})
# The harness hands Pipeline and OutReg on: a value the RTL refuses stops
# elaboration by the RTL's own rule, the block's for Pipeline (through the
# stream wrapper too), the wrapper's for OutReg; a value not handed on
# would lint clean. Each branch of the harness that sets them, and each of
# the two in the branch that sets both.
# cost_harness_passes(<name> <design> <rule> -G...): stops naming <rule>.
function(cost_harness_passes name design rule)
  add_test(NAME cost.harness_passes_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=module: '${rule}'"
            -P ${expect} -- ${harness_lint} -GDesign=\"${design}\"
            -GPromFile=\"${BRDF_ROM_DIR}/a_coeffs.hex\" ${ARGN} ${${design}_sources})
endfunction()
set(pipeline_rule brdf_block_Pipeline_must_be_0_or_1)
set(out_reg_rule brdf_stream_OutReg_must_be_0_or_1)
cost_harness_passes(block_pipeline block ${pipeline_rule} -GPipeline=2)
cost_harness_passes(stream_pipeline stream ${pipeline_rule} -GPipeline=2)
cost_harness_passes(stream_out_reg stream ${out_reg_rule} -GOutReg=2)
cost_harness_passes(stream_both_pipeline stream ${pipeline_rule} -GPipeline=2 -GOutReg=1)
cost_harness_passes(stream_both_out_reg stream ${out_reg_rule} -GPipeline=1 -GOutReg=2)
# The same through brdf-cost pnr and Yosys, from the keys of a
# configurations file (testdata/param_configs.txt) to the RTL: the stream
# row with both keys, with a stand-in nextpnr; Yosys' log must show the
# wrapper elaborated with OutReg 1 and its block with Pipeline 1 (the rows'
# chparam arguments themselves are checked by cost_tests).
add_test(NAME cost.pnr_passes_parameters
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=brdf-cost pnr: stream1 on up5k: fmax 50\\.00 MHz, 10 cycles"
          -P ${expect} -- ${cost} pnr --configs ${CMAKE_CURRENT_SOURCE_DIR}/testdata/param_configs.txt
          --config stream1 --device up5k --work ${work}/param --seeds 1 --nextpnr ${fake_nextpnr})
set_tests_properties(cost.pnr_passes_parameters PROPERTIES FIXTURES_SETUP brdf_cost_param COST 6)
# (Yosys lists a derived module's parameters below the line naming it, one
# a line: the regexes cannot match another module's.)
add_test(NAME cost.pnr_passes_parameters_to_yosys
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=module `\\\\brdf_stream'\\. (Parameter [^ ]+ = [^ ]+ )*Parameter \\\\OutReg = 1 ;module `\\\\brdf_block'\\. (Parameter [^ ]+ = [^ ]+ )*Parameter \\\\Pipeline = 1 "
          -P ${expect} -- ${CMAKE_COMMAND} -E cat ${work}/param/stream1-up5k.yosys.log)
set_tests_properties(cost.pnr_passes_parameters_to_yosys PROPERTIES
                     FIXTURES_REQUIRED brdf_cost_param)
add_test(NAME cost.help
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=parse-report" -P ${expect} -- ${cost} --help)
add_test(NAME cost.software_refuses_bad_n
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--n-list: expected increasing n in 1\\.\\.1000"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- ${cost} software --out ${work}/x.json --n-list 5,1001)
