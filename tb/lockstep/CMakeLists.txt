# brdf-lockstep: the SystemC model, the Verilated RTL and the golden reference
# on one clock, compared every cycle.
add_executable(brdf-lockstep lockstep.cpp stimulus.cpp rtl_block.cpp rtl_stream.cpp stream_bench.cpp)
target_compile_definitions(brdf-lockstep PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(brdf-lockstep PRIVATE brdf_sc brdf_io brdf_wave brdf_common
                      PkgConfig::SYSTEMC)
# One Verilated class per Squarings (--squarings K picks one).
target_link_libraries(brdf-lockstep PRIVATE brdf_rtl_k0 brdf_rtl_k1 brdf_rtl_k2 brdf_rtl_k3)
# And one of the stream wrapper per Squarings (--stream).
target_link_libraries(brdf-lockstep PRIVATE brdf_stream_rtl_k0 brdf_stream_rtl_k1
                      brdf_stream_rtl_k2 brdf_stream_rtl_k3)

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
add_test(NAME lockstep_bad_image_setup
  COMMAND ${CMAKE_COMMAND} -DSRC=${BRDF_ROM_DIR}/a_coeffs.hex -DOUT=${bad_dir}/short.hex
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_short_image.cmake)
set_tests_properties(lockstep_bad_image_setup PROPERTIES FIXTURES_SETUP lockstep_bad_images)
lockstep_test(lockstep_bad_image 2 "short\\.hex: 1023 lines; expected exactly 1024"
  -DEXPECT_STDERR_LINES=1 ${script} --prom ${bad_dir}/short.hex)
set_tests_properties(lockstep_bad_image PROPERTIES FIXTURES_REQUIRED lockstep_bad_images)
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
