# The waveform checks: the VCD library's tests and the regression against
# the goldens in golden/ (docs/waveforms.md).
add_executable(brdf_wave_tests test/vcd_test.cpp)
target_link_libraries(brdf_wave_tests PRIVATE brdf_wave Catch2::Catch2WithMain)
catch_discover_tests(brdf_wave_tests TEST_PREFIX "wave.")

# ---------------------------------------------------------------- regression
# brdf-lockstep's short directed set ("wave": n = 1, 2, 1000, 1001 at the
# hard cos codes, bubbles, two resets) writes both models' waveforms; each
# must equal its golden, and the two models must agree on every signal they
# share. scripts/update-waveforms rewrites the goldens from the same run.
set(golden ${CMAKE_CURRENT_SOURCE_DIR}/golden)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${out})
set(vcddiff $<TARGET_FILE:brdf-vcddiff>)
# The two models' scopes: Verilator's top is TOP, SystemC's SystemC.
set(models --scope-a TOP.brdf_block --scope-b SystemC.brdf_block --only-shared)
function(wave_test name rc regex)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}" ${ARGN})
endfunction()
set(run -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --)

# One configuration of the block (brdf-lockstep's further arguments): its
# run of that stimulus writes both waveforms (wave_generate<suffix>); the
# whole waveform, every signal of each model, equals its golden
# (golden/rtl<suffix>.vcd, sc<suffix>.vcd), and the two models agree on the
# `shared` signals the SystemC model shows, all of its own, the RTL having
# `only_rtl` more. With --seg among the arguments, the segmented
# quadratic's top scope, brdf_seg.
function(wave_configuration suffix cycles shared only_rtl)
  if("--seg" IN_LIST ARGN)
    set(models --scope-a TOP.brdf_seg --scope-b SystemC.brdf_seg --only-shared)
  endif()
  wave_test(wave_generate${suffix} 0 "mismatches 0;waveform of rtl: ;waveform of sc: "
    ${run} $<TARGET_FILE:brdf-lockstep> ${ARGN} --stimulus wave --seed 1
    --trace-rtl ${out}/rtl${suffix}.vcd --trace-sc ${out}/sc${suffix}.vcd)
  set_tests_properties(wave_generate${suffix} PROPERTIES FIXTURES_SETUP wave_out${suffix})
  foreach(model rtl sc)
    wave_test(wave_${model}_matches_golden${suffix} 0 "same: [0-9]+ signals equal over ${cycles} cycles"
      ${run} ${vcddiff} ${golden}/${model}${suffix}.vcd ${out}/${model}${suffix}.vcd)
  endforeach()
  wave_test(wave_rtl_matches_sc${suffix} 0
    "same: ${shared} signals equal over ${cycles} cycles; ${only_rtl} only in A, 0 only in B"
    ${run} ${vcddiff} ${out}/rtl${suffix}.vcd ${out}/sc${suffix}.vcd ${models})
  set_tests_properties(wave_rtl_matches_golden${suffix} wave_sc_matches_golden${suffix}
                       wave_rtl_matches_sc${suffix} PROPERTIES FIXTURES_REQUIRED wave_out${suffix})
endfunction()

# The paper's block: 100 cycles, the SystemC model's 60 signals.
wave_configuration("" 100 60 59)
# Per squarings count K = 1..3: both models with the squaring stages
# sq1 .. sq<K>, same names as the RTL, one cycle more each.
wave_configuration(_k1 101 74 69 --squarings 1)
wave_configuration(_k2 102 87 79 --squarings 2)
wave_configuration(_k3 103 100 89 --squarings 3)
# The pipelined block (Pipeline = 1, k = 0, latency 9): the SystemC model
# also traces g_pipe's registers and wires under the RTL's names.
wave_configuration(_p1 105 222 296 --pipeline 1)
# The segmented quadratic (--seg, latency 4): BrdfSeg traces its ports,
# every register and the wires of ADDR and MUL2 under brdf_seg's names.
wave_configuration(_seg 100 74 66 --seg)
# The k = 2 golden against the k = 3 run: the extra stage is caught.
wave_test(wave_bites_squarings 1
  "sq3\\.square\\.j_i: cycle 0: only in [^ ]*rtl_k3\\.vcd;different: [0-9]+ of [0-9]+ signals differ"
  ${run} ${vcddiff} ${golden}/rtl_k2.vcd ${out}/rtl_k3.vcd)
set_tests_properties(wave_bites_squarings PROPERTIES FIXTURES_REQUIRED "wave_out_k3")

# Each model's pipelined golden against its run of the paper's block: the
# pipelined path is caught, and the five cycles more.
wave_test(wave_bites_pipeline 1
  "a_line: cycle 0: only in [^ ]*rtl_p1\\.vcd;cycles: 105 in [^ ]*rtl_p1\\.vcd, 100 in [^ ]*rtl\\.vcd;different: [0-9]+ of [0-9]+ signals differ"
  ${run} ${vcddiff} ${golden}/rtl_p1.vcd ${out}/rtl.vcd)
wave_test(wave_bites_pipeline_sc 1
  "add1\\.e_o: cycle 0: only in [^ ]*sc_p1\\.vcd;cycles: 105 in [^ ]*sc_p1\\.vcd, 100 in [^ ]*sc\\.vcd;different: [0-9]+ of [0-9]+ signals differ"
  ${run} ${vcddiff} ${golden}/sc_p1.vcd ${out}/sc.vcd)
set_tests_properties(wave_bites_pipeline wave_bites_pipeline_sc PROPERTIES FIXTURES_REQUIRED wave_out)

# FST, Verilator's own format (the VCD above is converted from it).
wave_test(wave_generate_fst 0 "mismatches 0;waveform of rtl: "
  ${run} $<TARGET_FILE:brdf-lockstep> --stimulus wave --seed 1 --models rtl
  --trace-rtl ${out}/rtl_native.wave --trace-format fst)
set_tests_properties(wave_generate_fst PROPERTIES FIXTURES_SETUP wave_fst)
add_test(NAME wave_fst_rename COMMAND ${CMAKE_COMMAND} -E copy ${out}/rtl_native.wave ${out}/rtl_native.fst)
set_tests_properties(wave_fst_rename PROPERTIES FIXTURES_REQUIRED wave_fst FIXTURES_SETUP wave_fst_named)
wave_test(wave_rtl_fst_matches_golden 0 "same: [0-9]+ signals equal over 100 cycles"
  ${run} ${vcddiff} ${golden}/rtl.vcd ${out}/rtl_native.fst)
set_tests_properties(wave_rtl_fst_matches_golden PROPERTIES FIXTURES_REQUIRED wave_fst_named)

# A failing run keeps its waveforms, complete up to the failing cycle: with
# bit 20 of a(1000) flipped in the RTL's PROM, prom_a reads the wrong word
# from cycle 19 on and spec_o differs at cycle 25, where the lockstep stops;
# both waveforms (one of them FST) read, hold cycles 0..25, and differ where
# the models do.
wave_test(wave_fault_run 1 "mismatch at cycle 25 in rtl;waveform of rtl: ;waveform of sc: "
  ${run} $<TARGET_FILE:brdf-lockstep> --stimulus wave --seed 1 --fault rtl:prom:1000:20
  --trace-rtl ${out}/fault_rtl.vcd --trace-sc ${out}/fault_sc.fst)
set_tests_properties(wave_fault_run PROPERTIES FIXTURES_SETUP wave_fault)
wave_test(wave_fault_run_waveforms 1
  "60 signals over 26 cycles;  a_q: cycle 20, time 200 ns: expected 0xc49c12, got 0xd49c12;different: 16 of 60 signals differ \\(first at cycle 19\\)"
  ${run} ${vcddiff} ${out}/fault_sc.fst ${out}/fault_rtl.vcd
  --scope-a SystemC.brdf_block --scope-b TOP.brdf_block --only-shared)
set_tests_properties(wave_fault_run_waveforms PROPERTIES FIXTURES_REQUIRED wave_fault)

# The same for the segmented quadratic: with bit 2 of C of set 95's
# segment 0 (n = 1000, cos just below 1.0) flipped in the SystemC model's
# image, the PROM reads the wrong word from cycle 19 on and spec_o differs
# at cycle 25, where the lockstep stops; the SystemC model's waveform holds
# cycles 0..25 and differs from its golden where the word does.
wave_test(wave_fault_run_seg 1 "mismatch at cycle 25 in sc;waveform of sc: "
  ${run} $<TARGET_FILE:brdf-lockstep> --seg --stimulus wave --seed 1 --fault sc:prom:760:2
  --trace-sc ${out}/fault_sc_seg.vcd)
set_tests_properties(wave_fault_run_seg PROPERTIES FIXTURES_SETUP wave_fault_seg)
wave_test(wave_fault_run_waveforms_seg 1
  "74 signals over 26 cycles;prom\\.data_d: cycle 19, time 190 ns: expected 0x1ad75fb38c0000, got 0x1ad75fb38c0004;different: 12 of 74 signals differ \\(first at cycle 19\\)"
  ${run} ${vcddiff} ${golden}/sc_seg.vcd ${out}/fault_sc_seg.vcd)
set_tests_properties(wave_fault_run_waveforms_seg PROPERTIES FIXTURES_REQUIRED wave_fault_seg)

# What the regression catches, and what it ignores: edits of the RTL golden
# by brdf-vcdedit (make_edits.cmake), and bad files. The edits fix the
# signals and the cycles; the values and line numbers are the golden's, so
# they are left open here (scripts/update-waveforms may change them).
set(edits ${CMAKE_CURRENT_BINARY_DIR}/edits)
add_test(NAME wave_edits_setup
  COMMAND ${CMAKE_COMMAND} -DGOLDEN=${golden}/rtl.vcd -DVCDEDIT=$<TARGET_FILE:brdf-vcdedit>
          -DVCD2FST=${BRDF_VCD2FST} -DOUT_DIR=${edits}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_edits.cmake)
set_tests_properties(wave_edits_setup PROPERTIES FIXTURES_SETUP wave_edits)
set(g ${golden}/rtl.vcd)
set(top "TOP\\.brdf_block")
# vcddiff of the RTL golden against ${edits}/<edit>, once the edits are made.
function(wave_edit_test name rc edit regex)
  wave_test(${name} ${rc} "${regex}" ${run} ${vcddiff} ${g} ${edits}/${edit} ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED wave_edits)
endfunction()
wave_edit_test(wave_bites_latency 1 latency.vcd
  "${top}\\.out_valid_o: cycle [0-9]+, time [0-9]+ ns: expected 1, got 0;${top}\\.spec_o: cycle [0-9]+, time [0-9]+ ns: expected 0x[0-9a-f]+, got 0x[0-9a-f]+;different: 6 of [0-9]+ signals")
wave_edit_test(wave_bites_one_lsb 1 lsb.vcd
  "${top}\\.spec_o: cycle 25, time 250 ns: expected 0x[0-9a-f]+, got 0x[0-9a-f]+ \\(differs in [0-9]+ cycles?\\);different: 2 of [0-9]+ signals")
wave_edit_test(wave_bites_renamed 1 renamed.vcd
  "${top}\\.mul1\\.sq_o: cycle 0: only in [^ ]*rtl\\.vcd, missing from [^ ]*renamed\\.vcd;${top}\\.mul1\\.square_o: cycle 0: only in [^ ]*renamed\\.vcd")
wave_edit_test(wave_bites_missing 1 missing.vcd
  "${top}\\.valid_q3: cycle 0: only in [^ ]*rtl\\.vcd, missing from [^ ]*missing\\.vcd")
# --only-shared is what lets a missing signal pass: never in the goldens' tests.
wave_edit_test(wave_only_shared_ignores_missing 0 missing.vcd
  "same: [0-9]+ signals .* 1 only in A, 0 only in B \\(ignored\\)" --only-shared)
foreach(same dated reordered recoded)
  wave_edit_test(wave_ignores_${same} 0 ${same}.vcd
    "same: [0-9]+ signals equal over 100 cycles; 0 only in A, 0 only in B")
endforeach()
wave_edit_test(wave_reads_fst 0 golden.fst "same: [0-9]+ signals equal over 100 cycles")
# By period instead of a clock: the same 100 rising edges, at 0, 10, ... ns.
wave_edit_test(wave_by_period 1 lsb.vcd "sampled every 10ns;${top}\\.spec_o: cycle 25, time 250 ns"
  --period 10ns)

# Bad input: exit 2, one line on stderr naming the file (and the line).
function(wave_bad name regex)
  wave_test(${name} 2 "${regex}" -DEXPECT_STDERR_LINES=1 ${run} ${vcddiff} ${ARGN})
endfunction()
wave_bad(wave_bad_empty "empty\\.vcd: empty file" ${g} ${edits}/empty.vcd)
wave_bad(wave_bad_truncated "truncated\\.vcd:[0-9]+: value 'b[01]+' without an identifier code \\(truncated\\?\\)"
  ${g} ${edits}/truncated.vcd)
wave_bad(wave_bad_truncated_header "truncated_header\\.vcd:[0-9]+: .*\\(truncated\\?\\)"
  ${edits}/truncated_header.vcd ${g})
wave_bad(wave_bad_malformed "malformed\\.vcd:[0-9]+: \\$var: width 'one': expected 1\\.\\.65536"
  ${edits}/malformed.vcd ${g})
wave_bad(wave_bad_unknown_type "golden\\.txt: unknown file type; expected a name ending in \\.vcd or \\.fst"
  ${g} ${edits}/golden.txt)
wave_bad(wave_bad_missing_file "no_such\\.vcd: cannot open: No such file or directory"
  ${g} ${edits}/no_such.vcd)
wave_bad(wave_bad_fst_garbage "garbage\\.fst: not an FST file \\(block type 110 at byte 0\\)"
  ${g} ${edits}/garbage.fst)
wave_bad(wave_bad_fst_truncated "truncated\\.fst: truncated FST file \\(block at byte [0-9]+ claims"
  ${g} ${edits}/truncated.fst)
wave_bad(wave_bad_no_clock "rtl\\.vcd: no clock signal 'nope'" ${g} ${g} --clock nope)
wave_bad(wave_bad_scope "rtl\\.vcd: no signals under scope 'TOP\\.nowhere'" ${g} ${g} --scope-b TOP.nowhere)
wave_bad(wave_bad_usage "brdf-vcddiff: .*--period" ${g} ${g} --period)
set_tests_properties(wave_bad_empty wave_bad_truncated wave_bad_truncated_header wave_bad_malformed
                     wave_bad_unknown_type wave_bad_missing_file wave_bad_fst_garbage
                     wave_bad_fst_truncated
                     PROPERTIES FIXTURES_REQUIRED wave_edits)

# ---------------------------------------------------------------- GTKWave layouts
# Every signal of each model's save file (model/wave/gtkw/, scripts/waves)
# is in a fresh waveform of that model; the check bites on the SystemC
# layout against the RTL's waveform, whose top scope is TOP.
find_program(BRDF_PYTHON3 python3)
if(BRDF_PYTHON3)
  set(check_gtkw ${BRDF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_gtkw.py)
  set(gtkw ${CMAKE_SOURCE_DIR}/model/wave/gtkw)
  foreach(model rtl sc)
    wave_test(wave_gtkw_${model} 0 "brdf_block_${model}\\.gtkw: 29 signals, every one in"
      ${run} ${check_gtkw} ${gtkw}/brdf_block_${model}.gtkw ${out}/${model}.vcd)
    wave_test(wave_gtkw_seg_${model} 0 "brdf_seg_${model}\\.gtkw: 42 signals, every one in"
      ${run} ${check_gtkw} ${gtkw}/brdf_seg_${model}.gtkw ${out}/${model}_seg.vcd)
    set_tests_properties(wave_gtkw_seg_${model} PROPERTIES FIXTURES_REQUIRED wave_out_seg)
  endforeach()
  # The segmented quadratic's layout names no signal of the block's.
  wave_test(wave_gtkw_seg_check_bites 1 "brdf_seg_rtl\\.gtkw: TOP\\.brdf_seg\\.clk_i: not in .*rtl\\.vcd"
    -DEXPECT_STDERR_LINES=1 ${run} ${check_gtkw} ${gtkw}/brdf_seg_rtl.gtkw ${out}/rtl.vcd)
  set_tests_properties(wave_gtkw_seg_check_bites PROPERTIES FIXTURES_REQUIRED wave_out)
  wave_test(wave_gtkw_check_bites 1 "brdf_block_sc\\.gtkw: SystemC\\.brdf_block\\.clk_i: not in .*rtl\\.vcd"
    -DEXPECT_STDERR_LINES=1 ${run} ${check_gtkw} ${gtkw}/brdf_block_sc.gtkw ${out}/rtl.vcd)
  set_tests_properties(wave_gtkw_rtl wave_gtkw_sc wave_gtkw_check_bites
                       PROPERTIES FIXTURES_REQUIRED wave_out)
endif()
# scripts/waves refuses a bad argument before it builds anything.
wave_test(wave_script_bad_model 2 "^waves: --model: expected rtl or sc, got 'x'"
  -DEXPECT_STDERR_LINES=1 ${run} ${CMAKE_SOURCE_DIR}/scripts/waves --model x)
wave_test(wave_script_seg_refuses_squarings 2 "^waves: --seg: no --squarings"
  -DEXPECT_STDERR_LINES=1 ${run} ${CMAKE_SOURCE_DIR}/scripts/waves --seg --squarings 1)
# Where scripts/waves cannot open GTKWave (no display, or a gtkwave that
# fails to start: fake_gtkwave/ prints a usage text and an error, exit 1),
# it prints the waveform's path and the gtkwave command, and nothing of
# gtkwave's, exit 0. Its last step (scripts/lib/waves_open.sh) runs here on
# the golden waveform, since scripts/waves builds first.
set(waves_open ${CMAKE_SOURCE_DIR}/scripts/lib/waves_open.sh ${golden}/rtl.vcd
    ${CMAKE_SOURCE_DIR}/model/wave/gtkw/brdf_block_rtl.gtkw)
set(later "waves: waveform written to [^\n]*/golden/rtl\\.vcd\n"
          "\n  gtkwave [^ \n]*/golden/rtl\\.vcd [^ \n]*/model/wave/gtkw/brdf_block_rtl\\.gtkw\n")
set(fake_output "GTKWave Analyzer" "Could not initialize GTK")
wave_test(wave_script_no_display 0 "${later};waves: no display \\(\\$DISPLAY and \\$WAYLAND_DISPLAY unset\\)"
  "-DEXPECT_NO_REGEX=${fake_output}" -DEXPECT_STDERR_LINES=0 ${run} ${waves_open})
wave_test(wave_script_gtkwave_fails 0 "${later};waves: gtkwave could not start \\(exit 1\\)"
  "-DEXPECT_NO_REGEX=${fake_output}" -DEXPECT_STDERR_LINES=0 ${run} ${waves_open})
wave_test(wave_script_no_open 0 "${later};waves: --no-open"
  "-DEXPECT_NO_REGEX=${fake_output}" -DEXPECT_STDERR_LINES=0 ${run} ${waves_open} --no-open)
set(fake_path "PATH=path_list_prepend:${CMAKE_CURRENT_SOURCE_DIR}/fake_gtkwave")
set_tests_properties(wave_script_no_display wave_script_no_open PROPERTIES ENVIRONMENT_MODIFICATION
  "${fake_path};DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
set_tests_properties(wave_script_gtkwave_fails PROPERTIES ENVIRONMENT_MODIFICATION
  "${fake_path};DISPLAY=set::99;WAYLAND_DISPLAY=unset:")
# The README's two commands that compare the models' waveforms, run as the
# README writes them.
add_test(NAME wave_readme_vcddiff
  COMMAND ${CMAKE_COMMAND} -DREADME=${CMAKE_SOURCE_DIR}/README.md -DBIN=${CMAKE_BINARY_DIR}/bin
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/readme -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.cmake)
