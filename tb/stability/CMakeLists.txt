# The numerical-stability suite (docs/stability.md): the golden model's hard
# cases, static bounds and exhaustive ranges (stability_tests), and the
# SystemC model and the Verilated RTL on the hard-case codes against it
# (brdf-stability), with the RTL's range checks shown to bite.
add_executable(stability_tests stability_test.cpp)
target_compile_definitions(stability_tests PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(stability_tests PRIVATE brdf_io Catch2::Catch2WithMain brdf_quadmath
                      Threads::Threads)
if(BRDF_SANITIZE)
  target_compile_definitions(stability_tests PRIVATE BRDF_SANITIZED_SUBSET)
endif()
catch_discover_tests(stability_tests TEST_PREFIX "stability.")

# brdf-stability: the hard-case codes, every n_i code, every k, through the
# SystemC model and the RTL (one Verilated class per k) against the golden.
add_executable(brdf-stability harness.cpp)
target_compile_definitions(brdf-stability PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(brdf-stability PRIVATE brdf_sc brdf_io brdf_common PkgConfig::SYSTEMC)
# The Verilated block of every Squarings, with range_plant.vlt's registers public.
target_link_libraries(brdf-stability PRIVATE brdf_rtl_k0 brdf_rtl_k1 brdf_rtl_k2 brdf_rtl_k3)

set(expect -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --)
set(stability $<TARGET_FILE:brdf-stability>)
add_test(NAME stability.rtl_sc_hard_cases
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=: [0-9]+ vectors \\(n 0\\.\\.1023 x the hard-case cos codes\\) for each k of 0\\.\\.3: rtl and sc equal to the golden"
          ${expect} ${stability})
# The comparison bites, in either model and any k: one PROM bit of one n in
# one model's copy (n = 1000: the largest a; n = 1: a = 0; n = 700 at k = 1:
# j 1 -> 0). The a field's lowest bits move the output by less than the
# rounding at these few codes: the exhaustive tests cover those.
foreach(plant "rtl_fault|rtl, k=2: n=1000|rtl:2:1000:10" "rtl_j_fault|rtl, k=1: n=700|rtl:1:700:24"
              "sc_fault|sc, k=0: n=1|sc:0:1:13" "sc_fault_k3|sc, k=3: n=700|sc:3:700:5")
  string(REPLACE "|" ";" plant "${plant}")
  list(GET plant 0 name)
  list(GET plant 1 where)
  list(GET plant 2 fault)
  add_test(NAME stability.rtl_sc_catches_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=mismatch in ${where} "
            ${expect} ${stability} --fault ${fault})
endforeach()
add_test(NAME stability.rtl_sc_bad_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--fault rtl:4:1:0: K: expected 0\\.\\.3"
          -DEXPECT_STDERR_LINES=1 ${expect} ${stability} --fault rtl:4:1:0)
# The RTL's range checks (rtl/brdf_block.v) are active in the Verilated
# block and stop it on a planted out-of-range register, naming it.
add_test(NAME stability.rtl_range_check_bites_sq_q
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=Assertion failed in TOP\\.brdf_block: MUL1 sq_q = 0x200000001 above 1\\.0;rtl, k=0: a range check of the RTL failed"
          ${expect} ${stability} --plant-range sq_q)
add_test(NAME stability.rtl_range_check_bites_prod_q_k3
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=Assertion failed in TOP\\.brdf_block: MUL2 prod_q = 0x0+1 outside \\[-2\\^54, 0\\];rtl, k=3: a range check of the RTL failed"
          ${expect} ${stability} --plant-range prod_q --plant-k 3)
# The output register above 1.0 feeds the first squarer of a k = 1 block.
add_test(NAME stability.rtl_range_check_bites_squarer_k1
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=Assertion failed in TOP\\.brdf_block: CLAMP spec_q = 0x1ffff above 1\\.0;Assertion failed in TOP\\.brdf_block\\.g_sq\\[1\\]: sq1 square\\.sq_half = 0x[0-9a-f]+, top bit set;rtl, k=1: a range check of the RTL failed"
          ${expect} ${stability} --plant-range spec_q --plant-k 1)

# The segmented quadratic's certified bound (docs/seg.md, "The certified
# bound"): the committed docs/seg/bound.csv holds Sollya's bound of the real
# model for every n (scripts/certify, a minute); here Sollya runs live on a
# few n and the CSV's rows agree, every n's bound is at least the real
# model's error sampled densely in double and the datapath's exhaustive
# error lies within bound + gap, and a bound lowered below the sampled error
# fails the check.
find_program(BRDF_SOLLYA sollya)
set(seg_bound $<TARGET_FILE:brdf-seg-bound>)
set(seg_csv ${CMAKE_SOURCE_DIR}/docs/seg/bound.csv)
add_test(NAME stability.seg_bound_sollya_live
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=every n 1\\.\\.1000: certified >= the real model's sampled error.*, 6 n agree with Sollya"
          ${expect} ${CMAKE_COMMAND} -DTOOL=${seg_bound} -DSOLLYA=${BRDF_SOLLYA}
          -DN_LIST=1,2,3,63,64,1000 -DCSV=${seg_csv} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/seg_bound
          -P ${CMAKE_CURRENT_SOURCE_DIR}/seg_bound_live.cmake)
add_test(NAME stability.seg_bound_csv_consistent
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=every n 1\\.\\.1000: certified >= the real model's sampled error \\(by at most [0-9.e-]+ %\\), the datapath's error within certified \\+ gap"
          ${expect} ${seg_bound} check --csv ${seg_csv})
# n = 1000's certified_abs (the tail's f(7.5), 5.3767e-4) lowered below it.
set(seg_planted ${CMAKE_CURRENT_BINARY_DIR}/seg_bound_planted.csv)
add_test(NAME stability.seg_bound_plant_lowered
  COMMAND ${CMAKE_COMMAND} -DCSV=${seg_csv} -DOUT=${seg_planted} -DN=1000 -DABS=5.3e-04
          -P ${CMAKE_CURRENT_SOURCE_DIR}/seg_bound_plant.cmake)
set_tests_properties(stability.seg_bound_plant_lowered PROPERTIES
  FIXTURES_SETUP brdf_seg_bound_planted)
add_test(NAME stability.seg_bound_catches_a_lowered_bound
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=n 1000: certified_abs 5\\.300000e-04 below the real model's sampled error 5\\.37[0-9]*e-04;check failed at 1 n"
          ${expect} ${seg_bound} check --csv ${seg_planted})
set_tests_properties(stability.seg_bound_catches_a_lowered_bound PROPERTIES
  FIXTURES_REQUIRED brdf_seg_bound_planted)
add_test(NAME stability.seg_bound_bad_csv
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2
          "-DEXPECT_REGEX=brdf-seg-bound: [^ ]*README\\.md:1: expected the header 'n,certified_abs,"
          -DEXPECT_STDERR_LINES=1 ${expect} ${seg_bound} check --csv ${CMAKE_SOURCE_DIR}/README.md)

# The same checks under Icarus: forced registers raise their $error by name;
# the clean cycles before raise none.
if(NOT BRDF_ICARUS)
  return()
endif()
find_program(BRDF_IVERILOG iverilog REQUIRED)
find_program(BRDF_VVP vvp REQUIRED)
add_test(NAME stability.icarus_range_check_bites
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=clean cycles done[\r\n]+ERROR: [^ ]*brdf_block\\.v:[0-9]+: MUL2 prod_q = 0x0+1 outside;ERROR: [^ ]*brdf_block\\.v:[0-9]+: RG2 c_q = 0x1ffff above 1\\.0;range_check_tb: done"
          ${expect} ${CMAKE_COMMAND} -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP}
          -DRTL_DIR=${BRDF_RTL_DIR} -DTB=${CMAKE_CURRENT_SOURCE_DIR}/range_check_tb.v
          -DPROM=${BRDF_ROM_DIR}/a_coeffs.hex -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/icarus
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake)
