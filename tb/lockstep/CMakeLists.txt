# brdf-lockstep: the SystemC model, the Verilated RTL and the golden reference
# on one clock, compared every cycle.
# Compiled once: the planted faults of the SystemC stream model below link
# the same objects to a mutated copy of the model.
add_library(brdf_lockstep_objects OBJECT lockstep.cpp stimulus.cpp rtl_block.cpp rtl_stream.cpp
            stream_bench.cpp)
target_compile_definitions(brdf_lockstep_objects PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(brdf_lockstep_objects PUBLIC brdf_sc brdf_io brdf_wave brdf_common
                      PkgConfig::SYSTEMC)
# One Verilated class per Squarings (--squarings K picks one).
target_link_libraries(brdf_lockstep_objects PUBLIC brdf_rtl_k0 brdf_rtl_k1 brdf_rtl_k2 brdf_rtl_k3
                      brdf_rtl_p1_k0 brdf_rtl_p1_k1 brdf_rtl_p1_k2 brdf_rtl_p1_k3)
# And the segmented quadratic's (--seg).
target_link_libraries(brdf_lockstep_objects PUBLIC brdf_seg_rtl)
# And one of the stream wrapper per Squarings and OutReg (--stream, --out-reg).
foreach(k 0 1 2 3)
  target_link_libraries(brdf_lockstep_objects PUBLIC brdf_stream_rtl_k${k}
                        brdf_stream_out_reg_rtl_k${k})
endforeach()
add_executable(brdf-lockstep $<TARGET_OBJECTS:brdf_lockstep_objects>)
target_link_libraries(brdf-lockstep PRIVATE brdf_lockstep_objects)

# Each run elaborates SystemC once: one process per test.
set(lockstep $<TARGET_FILE:brdf-lockstep>)
set(expect ${CMAKE_COMMAND} -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake)
function(lockstep_test name rc regex)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}" ${ARGN})
endfunction()
set(script -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake ${lockstep})
# How a model's line of a mismatch report looks when it agrees.
set(ok "out_valid=[01] spec=0x[0-9a-f]+ range_err=[01]  ok")

# The hard cases, back to back, with bubbles and with resets of 1 and 3 cycles.
lockstep_test(lockstep_directed 0
  "mismatches 0;vectors 252, cycles 299 \\(5 in reset\\)"
  ${script} --stimulus directed --seed 1)
lockstep_test(lockstep_random 0 "mismatches 0;cycles 200004 "
  ${script} --stimulus random --seed 20240601 --cycles 200000)
# Random vectors with a reset of 1 to 4 cycles about every 16 cycles: resets
# at every fill level of the pipeline.
lockstep_test(lockstep_reset_mid_stream 0 "mismatches 0;cycles 20004 \\([0-9][0-9][0-9]+ in reset\\)"
  ${script} --stimulus resets --seed 3 --cycles 20000)
lockstep_test(lockstep_sc_only 0 "models sc,;lockstep \\(sc, golden\\): .*mismatches 0"
  ${script} --stimulus all --seed 5 --cycles 20000 --models sc)

# Faults injected by the bench: the checker stops at the right cycle and
# names the right model, the other one agreeing.
lockstep_test(lockstep_fault_sc_lsb 1 "mismatch at cycle 100 in sc[^ ];rtl: +${ok}"
  ${script} --stimulus directed --fault sc:lsb:100)
# Cycle 102 shows the result of a bubble: data are checked there too.
lockstep_test(lockstep_fault_rtl_lsb_in_bubble 1
  "mismatch at cycle 102 in rtl[^ ];in_valid=0;expected: out_valid=0;sc: +${ok}"
  ${script} --stimulus directed --fault rtl:lsb:102)
lockstep_test(lockstep_fault_sc_valid 1 "mismatch at cycle 150 in sc[^ ];rtl: +${ok}"
  ${script} --stimulus directed --fault sc:valid:150)
lockstep_test(lockstep_fault_rtl_range 1 "mismatch at cycle 60 in rtl[^ ];sc: +${ok}"
  ${script} --stimulus directed --fault rtl:range:60)
# A bit of a(500) in the RTL's image: first seen at n = 500, cos = 1 - 1 LSB.
lockstep_test(lockstep_fault_rtl_prom 1
  "mismatch at cycle 39 in rtl[^ ];stimulus: cycle 36 rst_n=1 in_valid=1 n=500 cos=0x0ffff;sc: +${ok}"
  ${script} --stimulus directed --fault rtl:prom:500:20)
# Bit 10 of a(777) in the SystemC model's image, under random stimulus
# (seed 7): n = 777 first meets a cos that shows it at cycle 11819.
lockstep_test(lockstep_fault_sc_prom_random 1
  "mismatch at cycle 11822 in sc[^ ];stimulus: cycle 11819 rst_n=1 in_valid=1 n=777 cos=0x0ff9e;rtl: +${ok}"
  ${script} --stimulus random --seed 7 --cycles 200000 --fault sc:prom:777:10)
# A model that misses the 1-cycle reset at cycle 204 of the directed set.
lockstep_test(lockstep_fault_sc_reset 1
  "mismatch at cycle 204 in sc[^ ];none since the reset sampled at cycle 204;rtl: +${ok}"
  ${script} --stimulus directed --fault sc:reset:204)
lockstep_test(lockstep_fault_rtl_reset 1
  "mismatch at cycle 204 in rtl[^ ];none since the reset sampled at cycle 204;sc: +${ok}"
  ${script} --stimulus directed --fault rtl:reset:204)

# Bad input: one line on stderr, exit 2.
set(bad_dir ${CMAKE_CURRENT_BINARY_DIR}/bad_images)
file(MAKE_DIRECTORY ${bad_dir})
add_test(NAME lockstep_bad_image_setup
  COMMAND ${CMAKE_COMMAND} -DSRC=${BRDF_ROM_DIR}/a_coeffs.hex -DOUT=${bad_dir}/short.hex
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_short_image.cmake)
set_tests_properties(lockstep_bad_image_setup PROPERTIES FIXTURES_SETUP lockstep_bad_images)
lockstep_test(lockstep_bad_image 2 "short\\.hex: 1023 lines; expected exactly 1024"
  -DEXPECT_STDERR_LINES=1 ${script} --prom ${bad_dir}/short.hex)
set_tests_properties(lockstep_bad_image PROPERTIES FIXTURES_REQUIRED lockstep_bad_images)
# An image of other widths (a in UQ10.10, 20 bits): both models are built
# for the default ones, and the message says which flow takes others (the
# RTL's parameters), not a --models that would fail in turn.
add_test(NAME lockstep_bad_widths_setup
  COMMAND $<TARGET_FILE:brdf-promgen> --word-bits 20 --frac-bits 10 --formats hex,json
          --basename a20 --out-dir ${bad_dir} --quiet)
set_tests_properties(lockstep_bad_widths_setup PROPERTIES FIXTURES_SETUP lockstep_bad_widths)
set(widths_message "a20\\.hex: word_bits 20, frac_bits 10; brdf-lockstep's RTL and SystemC model are built for 24 and 14 \\(other widths: the RTL's parameters AW and AFrac")
foreach(models both sc rtl)
  lockstep_test(lockstep_bad_widths_${models} 2 "${widths_message}"
    -DEXPECT_NO_REGEX=--models -DEXPECT_STDERR_LINES=1
    ${script} --models ${models} --prom ${bad_dir}/a20.hex)
  set_tests_properties(lockstep_bad_widths_${models} PROPERTIES FIXTURES_REQUIRED lockstep_bad_widths)
endforeach()
lockstep_test(lockstep_bad_fault 2 "--fault rtl:prom:1024:0: ADDR: expected 0\\.\\.1023"
  -DEXPECT_STDERR_LINES=1 ${script} --fault rtl:prom:1024:0)
# Waveforms (tb/wave tests them): a name that says no format, a model not
# simulated.
lockstep_test(lockstep_bad_trace_type 2 "--trace-rtl wave\\.txt: unknown waveform type"
  -DEXPECT_STDERR_LINES=1 ${script} --stimulus wave --trace-rtl wave.txt)
lockstep_test(lockstep_bad_trace_model 2 "--trace-sc: model sc is not in --models rtl"
  -DEXPECT_STDERR_LINES=1 ${script} --stimulus wave --models rtl --trace-sc wave.vcd)
lockstep_test(lockstep_bad_trace_dir 2 "--trace-sc /nonexistent/w\\.vcd: cannot create"
  -DEXPECT_STDERR_LINES=1 ${script} --stimulus wave --trace-sc /nonexistent/w.vcd)

# The blocks with squaring stages (--squarings K: the RTL Verilated with
# Squarings = K, the SystemC model and the golden reference with K stages).
foreach(k 1 2 3)
  lockstep_test(lockstep_k${k}_all 0 "prom [^ ]*a_coeffs_k${k}\\.hex;mismatches 0;cycles 200[0-9][0-9][0-9] "
    ${script} --squarings ${k} --stimulus all --seed 11 --cycles 200000)
  lockstep_test(lockstep_k${k}_reset_mid_stream 0 "mismatches 0;cycles 2000[0-9] \\([0-9][0-9][0-9]+ in reset\\)"
    ${script} --squarings ${k} --stimulus resets --seed 3 --cycles 20000)
endforeach()
# The pipelined block (--pipeline 1, docs/pipeline.md), every k: latency
# 9 + 2k, the same results; the RTL, the SystemC model and the golden
# reference, each with Pipeline = 1.
foreach(k 0 1 2 3)
  lockstep_test(lockstep_p1_k${k}_all 0 "models both,;mismatches 0;cycles 200[0-9][0-9][0-9] "
    ${script} --pipeline 1 --squarings ${k} --stimulus all --seed 11 --cycles 200000)
  lockstep_test(lockstep_p1_k${k}_reset_mid_stream 0
    "models both,;mismatches 0;cycles 200[0-9][0-9] \\([0-9][0-9][0-9]+ in reset\\)"
    ${script} --pipeline 1 --squarings ${k} --stimulus resets --seed 3 --cycles 20000)
endforeach()
# The checker bites on the pipelined block, in either model with the other
# agreeing: an output LSB, a valid and a range flag as the checker sees
# them, a bit of a(500) (seen at cycle 36 + 9 - 1), and a reset missed (k =
# 2: first seen at cycle 206 + 13 - 1, the inputs of the reset's cycle taken
# as a sample).
# (name | the fault | the cycle of the mismatch | the model | the other |
# the stimulus line expected, if any | further arguments); k = 2 for the
# resets.
set(p1_faults
  "rtl_lsb|rtl:lsb:100|100|rtl|sc||"
  "sc_lsb|sc:lsb:100|100|sc|rtl||"
  "sc_valid|sc:valid:150|150|sc|rtl||"
  "sc_range|sc:range:60|60|sc|rtl||"
  "sc_prom|sc:prom:500:20|44|sc|rtl|stimulus: cycle 36 rst_n=1 in_valid=1 n=500 cos=0x0ffff|"
  "k2_rtl_reset|rtl:reset:206|218|rtl|sc|none since the reset sampled at cycle 206|--squarings 2"
  "k2_sc_reset|sc:reset:206|218|sc|rtl|none since the reset sampled at cycle 206|--squarings 2")
# Each entry of `faults` (the fields above): lockstep_<prefix>_fault_<name>
# runs brdf-lockstep with the further arguments, ARGN and --fault, and
# expects the mismatch at that cycle in that model, the other agreeing.
function(lockstep_fault_tests prefix faults)
  foreach(fault IN LISTS faults)
    string(REPLACE "|" ";" f "${fault}")
    list(GET f 0 name)
    list(GET f 1 what)
    list(GET f 2 cycle)
    list(GET f 3 model)
    list(GET f 4 other)
    list(GET f 5 line)
    list(GET f 6 extra)
    separate_arguments(extra UNIX_COMMAND "${extra}")
    set(regex "mismatch at cycle ${cycle} in ${model}[^ ];${other}: +${ok}")
    if(line)
      set(regex "mismatch at cycle ${cycle} in ${model}[^ ];${line};${other}: +${ok}")
    endif()
    lockstep_test(lockstep_${prefix}_fault_${name} 1 "${regex}"
      ${script} ${ARGN} ${extra} --fault ${what})
  endforeach()
endfunction()
lockstep_fault_tests(p1 "${p1_faults}" --pipeline 1 --stimulus directed)
lockstep_test(lockstep_bad_pipeline 2 "--pipeline: expected 0\\.\\.1, got 2"
  -DEXPECT_STDERR_LINES=1 ${script} --pipeline 2)

# The checker bites with squarings too. The j field's high bit of n = 1000
# (j 2 -> 0: no squaring) in the RTL's image: seen at cycle 50.
lockstep_test(lockstep_k2_fault_rtl_prom_j 1
  "mismatch at cycle 50 in rtl[^ ];stimulus: cycle 45 rst_n=1 in_valid=1 n=1000 cos=0x0ffff;sc: +${ok}"
  ${script} --squarings 2 --stimulus directed --fault rtl:prom:1000:25)
# j's low bit of n = 1000 in the SystemC model's image: j 2 -> 3, which a
# 2-stage block treats as 2 (every stage squares), so nothing may differ.
lockstep_test(lockstep_k2_fault_sc_prom_j_beyond_k 0 "mismatches 0"
  ${script} --squarings 2 --stimulus directed --fault sc:prom:1000:24)
# Latency 4 + k: a valid flag flipped, and a missed reset, are caught at their cycle.
lockstep_test(lockstep_k2_fault_sc_valid 1 "mismatch at cycle 150 in sc[^ ];rtl: +${ok}"
  ${script} --squarings 2 --stimulus directed --fault sc:valid:150)
lockstep_test(lockstep_k3_fault_rtl_lsb 1 "mismatch at cycle 100 in rtl[^ ];sc: +${ok}"
  ${script} --squarings 3 --stimulus directed --fault rtl:lsb:100)
lockstep_test(lockstep_k2_fault_rtl_reset 1
  "mismatch at cycle 204 in rtl[^ ];none since the reset sampled at cycle 204;sc: +${ok}"
  ${script} --squarings 2 --stimulus directed --fault rtl:reset:204)
lockstep_test(lockstep_bad_squarings_image 2
  "a_coeffs_k2\\.hex: an image for 2 squarings \\(its manifest\\); expected 0 \\(--squarings\\)"
  -DEXPECT_STDERR_LINES=1 ${script} --prom ${BRDF_ROM_DIR}/a_coeffs_k2.hex)
lockstep_test(lockstep_bad_squarings 2 "--squarings: expected 0\\.\\.3, got 4"
  -DEXPECT_STDERR_LINES=1 ${script} --squarings 4)

# The segmented quadratic (--seg, docs/seg.md): the Verilated brdf_seg,
# BrdfSeg and seg::seg_unit, latency 4, on the block's directed set (and
# the segment boundaries of seven n), its random set and its reset-laden one.
lockstep_test(lockstep_seg_directed 0
  "segmented quadratic, stimulus directed \\(433 directed;mismatches 0;vectors 390, cycles 437 \\(5 in reset\\)"
  ${script} --seg --stimulus directed --seed 1)
lockstep_test(lockstep_seg_random 0 "segmented quadratic;mismatches 0;cycles 200004 "
  ${script} --seg --stimulus random --seed 20240601 --cycles 200000)
lockstep_test(lockstep_seg_reset_mid_stream 0
  "segmented quadratic;mismatches 0;cycles 20004 \\([0-9][0-9][0-9]+ in reset\\)"
  ${script} --seg --stimulus resets --seed 3 --cycles 20000)
# The checker bites on it, in either model with the other agreeing: an
# output LSB (in a bubble's result at cycle 102), a valid and a range flag
# as the checker sees them, a missed reset, the LSB of C of set 87's
# segment 0 (n = 500, first shown by cos = 1 - 1 LSB at cycle 36 + 3), and
# bit 45 (in A) of set 92's segment 3 (n = 768..831) under random stimulus
# (seed 7: n = 807 at cycle 1210), in each model's copy of the image.
# (the fields of p1_faults above)
set(directed "--stimulus directed")
set(random "--stimulus random --seed 7 --cycles 200000")
set(seg_faults
  "sc_lsb|sc:lsb:100|100|sc|rtl||${directed}"
  "rtl_lsb_in_bubble|rtl:lsb:102|102|rtl|sc|stimulus: cycle 99 rst_n=1 in_valid=0|${directed}"
  "sc_valid|sc:valid:150|150|sc|rtl||${directed}"
  "rtl_range|rtl:range:60|60|rtl|sc||${directed}"
  "sc_reset|sc:reset:204|204|sc|rtl|none since the reset sampled at cycle 204|${directed}"
  "rtl_reset|rtl:reset:204|204|rtl|sc|none since the reset sampled at cycle 204|${directed}"
  "sc_prom|sc:prom:696:0|39|sc|rtl|stimulus: cycle 36 rst_n=1 in_valid=1 n=500 cos=0x0ffff|${directed}"
  "rtl_prom|rtl:prom:696:0|39|rtl|sc|stimulus: cycle 36 rst_n=1 in_valid=1 n=500 cos=0x0ffff|${directed}"
  "sc_prom_random|sc:prom:739:45|1213|sc|rtl|stimulus: cycle 1210 rst_n=1 in_valid=1 n=807 |${random}"
  "rtl_prom_random|rtl:prom:739:45|1213|rtl|sc|stimulus: cycle 1210 rst_n=1 in_valid=1 n=807 |${random}")
lockstep_fault_tests(seg "${seg_faults}" --seg)
lockstep_test(lockstep_seg_bad_fault 2 "--fault rtl:prom:696:54: BIT: expected 0\\.\\.53"
  -DEXPECT_STDERR_LINES=1 ${script} --seg --fault rtl:prom:696:54)
lockstep_test(lockstep_seg_bad_options 2 "--seg: no --squarings, --pipeline, --stream or --manifest"
  -DEXPECT_STDERR_LINES=1 ${script} --seg --squarings 1)
lockstep_test(lockstep_seg_bad_image 2 "nonexistent/seg8\\.json: cannot read"
  -DEXPECT_STDERR_LINES=1 ${script} --seg --prom ${CMAKE_CURRENT_BINARY_DIR}/nonexistent)

# The stream wrapper (--stream, docs/stream.md): the Verilated brdf_stream,
# the SystemC BrdfStream and the golden queue model under a random source and
# sink, half a million cycles for each k, then drained; for each OutReg
# (lockstep_stream_out_reg_k<K>: the registered source port, one clock and
# one credit more).
foreach(k 0 1 2 3)
  math(EXPR latency "4 + ${k}")
  math(EXPR depth "${latency} + 1")
  lockstep_test(lockstep_stream_k${k} 0
    "latency ${latency}, out_reg 0, depth ${depth}, models both;cycles 500[0-9][0-9][0-9] .*delivered [0-9]+ .*mismatches 0"
    ${script} --stream --squarings ${k} --seed 11 --cycles 500000)
  math(EXPR depth "${latency} + 2")
  lockstep_test(lockstep_stream_out_reg_k${k} 0
    "latency ${latency}, out_reg 1, depth ${depth}, models both;cycles 500[0-9][0-9][0-9] .*delivered [0-9]+ .*mismatches 0"
    ${script} --stream --out-reg 1 --squarings ${k} --seed 11 --cycles 500000)
endforeach()
lockstep_test(lockstep_stream_sc_only 0 "models sc,;mismatches 0"
  ${script} --stream --models sc --seed 5 --cycles 100000)

# The stream checker bites (seed 20261216 unless said). A sample the SystemC
# model never sees (its s_valid hidden on the edge that takes sample 20000,
# at cycle 107636, the sink ready): its result is missing Latency - 1 = 3
# cycles later.
set(seed --seed 20261216 --cycles 500000)
lockstep_test(lockstep_stream_fault_sc_drop 1
  "mismatch at cycle 107639 in sc[^ ];on the source port: sample 20000, taken at cycle 107636;rtl: .*  ok;sc: +s_ready=1 m_valid=0 .*MISMATCH"
  ${script} --stream ${seed} --fault sc:drop:20000)
# The same while the sink stalls (seed 1, k = 2): sample 20000 is taken
# behind a queue of results, so the SystemC model's missing credit shows
# first, as an s_ready high where it must be low.
lockstep_test(lockstep_stream_k2_fault_sc_drop_in_stall 1
  "mismatch at cycle 98161 in sc[^ ];samples taken 20000, delivered 19972;expected: s_ready=0 m_valid=1;sc: +s_ready=1 m_valid=1 .*MISMATCH"
  ${script} --stream --squarings 2 --seed 1 --cycles 500000 --fault sc:drop:20000)
# The RTL's m_ready forced high on the first edge from cycle 100000 on where
# the sink stalls a valid result (k = 1): the RTL hands over a result the
# sink did not take, and shows the next one (here: none) at once.
lockstep_test(lockstep_stream_k1_fault_rtl_ready 1
  "mismatch at cycle 102110 in rtl[^ ];rtl: +s_ready=1 m_valid=0 .*MISMATCH;sc: .*  ok"
  ${script} --stream --squarings 1 ${seed} --fault rtl:ready:100000)
# Bit 0 of the SystemC model's result of sample 50000, as the checker sees
# it (k = 3): the transfer-level data compare.
lockstep_test(lockstep_stream_k3_fault_sc_lsb 1
  "mismatch at cycle 237018 in sc[^ ];on the source port: sample 50000;sc: +s_ready=1 m_valid=1 m_spec=0x08e46 .*MISMATCH"
  ${script} --stream --squarings 3 ${seed} --fault sc:lsb:50000)
# The RTL's data while m_valid is low (a bubble's, the block's output), bit 0
# flipped as the checker sees it at cycle 300000: no golden prediction
# there, the two implementations disagree.
lockstep_test(lockstep_stream_fault_rtl_idle 1
  "mismatch at cycle 300000 between rtl and sc \\(data while m_valid is low\\)"
  ${script} --stream ${seed} --fault rtl:idle:300000)
# The source withdraws a sample before its transfer (k = 2): the bench's
# check of the sink port's rule stops the run.
lockstep_test(lockstep_stream_k2_fault_source_hold 1
  "the source broke the AXI rule at cycle 46053: dropped s_valid before the transfer of the sample offered at cycle 46052"
  ${script} --stream --squarings 2 ${seed} --fault source:hold:7000)
# The registered source port: the SystemC model never sees sample 20000
# (k = 0, seed 20261216; the extra credit changes the run, and it is taken
# at cycle 105767): its result is missing Latency = 4 cycles later, one
# later than without the output register.
lockstep_test(lockstep_stream_out_reg_fault_sc_drop 1
  "mismatch at cycle 105771 in sc[^ ];on the source port: sample 20000, taken at cycle 105767;rtl: .*  ok;sc: +s_ready=1 m_valid=0 .*MISMATCH"
  ${script} --stream --out-reg 1 ${seed} --fault sc:drop:20000)
lockstep_test(lockstep_stream_bad_out_reg 2 "--out-reg: expected 0 or 1, with --stream; got 2"
  -DEXPECT_STDERR_LINES=1 ${script} --stream --out-reg 2)
lockstep_test(lockstep_stream_out_reg_needs_stream 2
  "--out-reg: expected 0 or 1, with --stream; got 1 without --stream"
  -DEXPECT_STDERR_LINES=1 ${script} --out-reg 1)
lockstep_test(lockstep_stream_bad_fault 2 "--fault sink:ready:3: MODEL: expected sc, rtl or source"
  -DEXPECT_STDERR_LINES=1 ${script} --stream --fault sink:ready:3)
lockstep_test(lockstep_stream_bad_trace 2 "--stream: no --bench, --trace-rtl or --trace-sc"
  -DEXPECT_STDERR_LINES=1 ${script} --stream --trace-sc w.vcd)

# Planted faults in the SystemC BrdfStream itself: a copy of brdf_stream.cpp
# with one text changed (it must occur exactly once), linked with the
# bench's objects into a brdf-lockstep of its own; the stream lockstep must
# fail on it at the stated cycle. Not in a mutation run (scripts/mutate),
# which edits the sources and turns BRDF_MUTATION_TESTS off.
if(DEFINED BRDF_MUTATION_TESTS AND NOT BRDF_MUTATION_TESTS)
  return()
endif()
include(${CMAKE_SOURCE_DIR}/tb/cmake/mutated_copy.cmake)
function(stream_sc_mutant name from to)
  set(mutated ${CMAKE_CURRENT_BINARY_DIR}/stream_mutants/${name}/brdf_stream.cpp)
  brdf_mutated_copy(${CMAKE_SOURCE_DIR}/model/systemc/brdf_sc/brdf_stream.cpp "${from}" "${to}"
                    ${mutated})
  # The mutated object comes first: the library's own brdf_stream.cpp.o,
  # defining nothing else, is then never pulled from libbrdf_sc.a.
  add_executable(lockstep-stream-${name} ${mutated} $<TARGET_OBJECTS:brdf_lockstep_objects>)
  target_link_libraries(lockstep-stream-${name} PRIVATE brdf_lockstep_objects)
  set(${name}_exe $<TARGET_FILE:lockstep-stream-${name}> PARENT_SCOPE)
endfunction()

# The model takes Latency credits, not Latency + 1: s_ready low with
# Latency samples outstanding (at cycle 44, 12 taken, 8 delivered).
stream_sc_mutant(depth_off_by_one "ring_size_(block_.latency() + 1)" "ring_size_(block_.latency())")
lockstep_test(lockstep_stream_sc_mutant_depth_off_by_one 1
  "mismatch at cycle 44 in sc[^ ];samples taken 12, delivered 8;expected: s_ready=1;sc: +s_ready=0 .*MISMATCH"
  -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake ${depth_off_by_one_exe} --stream ${seed})
# A result that the sink does not take as it comes is not kept in the empty
# ring: it is lost, and the next result, if any, takes its place (here
# sample 5's, equal to it; at cycle 26 m_valid is low with sample 4 still
# undelivered).
stream_sc_mutant(result_not_held "from_block && !(ring_empty && moves)"
                 "from_block && !ring_empty")
lockstep_test(lockstep_stream_sc_mutant_result_not_held 1
  "mismatch at cycle 26 in sc[^ ];on the source port: sample 4, taken at cycle 21;sc: +s_ready=1 m_valid=0 .*MISMATCH"
  -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake ${result_not_held_exe} --stream ${seed})
# The ring's write slot wraps one early (a slot skipped, another overwritten):
# sample 10 comes out with another's result (0 for 0x06e6e).
stream_sc_mutant(skipped_slot "ring_[(oldest_ + held_) % ring_size_]"
                 "ring_[(oldest_ + held_) % (ring_size_ - 1)]")
lockstep_test(lockstep_stream_sc_mutant_skipped_slot 1
  "mismatch at cycle 48 in sc[^ ];on the source port: sample 10;sc: +s_ready=1 m_valid=1 m_spec=0x00000 .*MISMATCH"
  -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake ${skipped_slot_exe} --stream ${seed})

# The registered source port (--out-reg 1), planted in the model too. The
# output stage loads while the sink stalls it: at cycle 10 sample 2, held
# there, is overwritten by a bubble, and m_valid drops without a transfer.
# (Without --out-reg the mutant is the model unchanged.)
stream_sc_mutant(stage_not_held "stage_free = !stage_valid_ || m_ready.read()" "stage_free = true")
lockstep_test(lockstep_stream_sc_mutant_stage_not_held 1
  "mismatch at cycle 10 in sc[^ ];on the source port: sample 2, taken at cycle 5;inputs: .* m_ready=0;sc: +s_ready=1 m_valid=0 .*MISMATCH"
  -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake ${stage_not_held_exe} --stream --out-reg 1 ${seed})
# The stage's credit left out (Latency + 1 credits with the output stage):
# s_ready low with Latency + 1 samples outstanding (cycle 296, 62 taken, 57
# delivered).
stream_sc_mutant(out_reg_depth_off_by_one "depth_(ring_size_ + (out_reg ? 1 : 0))" "depth_(ring_size_)")
lockstep_test(lockstep_stream_sc_mutant_out_reg_depth_off_by_one 1
  "mismatch at cycle 296 in sc[^ ];samples taken 62, delivered 57;expected: s_ready=1;sc: +s_ready=0 .*MISMATCH"
  -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake ${out_reg_depth_off_by_one_exe} --stream --out-reg 1 ${seed})
