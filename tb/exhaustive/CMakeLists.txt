# brdf-exhaustive: all 2^28 (n, cos) codes through the Verilated RTL against
# the golden datapath, and the tests that show it catches faults.
add_executable(brdf-exhaustive exhaustive.cpp)
target_link_libraries(brdf-exhaustive PRIVATE brdf_io brdf_wave brdf_common)
target_compile_definitions(brdf-exhaustive PRIVATE BRDF_DEFAULT_PROM="${BRDF_ROM_DIR}/a_coeffs.hex")
# One Verilated class per Squarings (model/verilated: the driver names the
# image at run time; TRACE_FST for --trace, which untraced costs nothing
# measurable): the image's manifest picks one.
target_link_libraries(brdf-exhaustive PRIVATE brdf_rtl_k0 brdf_rtl_k1 brdf_rtl_k2 brdf_rtl_k3)

set(expect ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake)
set(bad_dir ${CMAKE_CURRENT_BINARY_DIR}/bad_images)

# Every code, 2^10 x 2^18 = 268435456 vectors: a few seconds on two threads.
# Under the sanitizers (ten times slower) the runs take the n at the edge of
# the range (996..1000 and three out-of-range ones) instead of every n: ASan
# and UBSan see the same code paths, and the plain build keeps the proof.
if(BRDF_SANITIZE)
  set(all_n_args --n-range 996:1003)
  set(all_n_regex "2097152 vectors \\(n 996\\.\\.1003 x")
else()
  set(all_n_args)
  set(all_n_regex "268435456 vectors \\(n 0\\.\\.1023 x")
endif()
add_test(NAME exhaustive_all_codes
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=: ${all_n_regex} 262144 cos codes\\), all equal"
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --threads 2 ${all_n_args}
)
set_tests_properties(exhaustive_all_codes PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
# The blocks with squaring stages, with their images: every code too, 4-7 s
# each on two threads. The sanitized build keeps its subset (above).
foreach(k 1 2 3)
  add_test(NAME exhaustive_all_codes_k${k}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=${k} squarings, equal to prom_table_squarings\\(\\);: ${all_n_regex} 262144 cos codes\\), all equal"
            -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --threads 2 ${all_n_args}
            --prom ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex
  )
  set_tests_properties(exhaustive_all_codes_k${k} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endforeach()

# The SystemC model's datapath against the golden one at every code of
# every k (BrdfBlock::evaluate: the parts' own arithmetic, no kernel).
add_executable(brdf-sc-exhaustive sc_exhaustive.cpp)
target_compile_definitions(brdf-sc-exhaustive PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(brdf-sc-exhaustive PRIVATE brdf_sc brdf_io brdf_common)
if(BRDF_SANITIZE)
  # SystemC's datatypes under ASan and UBSan run about 100 times slower:
  # the n at the edge of the range, n = 1000 and three above it.
  set(sc_n_args --n-lo 996 --n-hi 1003)
  set(sc_n_regex "2097152 vectors \\(n 996\\.\\.1003 x")
else()
  set(sc_n_args)
  set(sc_n_regex "268435456 vectors \\(n 0\\.\\.1023 x")
endif()
foreach(k 0 1 2 3)
  if(k EQUAL 0)
    set(image ${BRDF_ROM_DIR}/a_coeffs.hex)
  else()
    set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
  endif()
  add_test(NAME sc_exhaustive_k${k}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=k=${k} [^ ]+: ${sc_n_regex} 262144 cos codes\\), all equal"
            -P ${expect} -- $<TARGET_FILE:brdf-sc-exhaustive> --threads 2 ${sc_n_args} ${image}
  )
  set_tests_properties(sc_exhaustive_k${k} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endforeach()
add_test(NAME sc_exhaustive_bad_image
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=missing\\.(json|hex): cannot read"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-sc-exhaustive> ${BRDF_ROM_DIR}/missing.hex
)

# A flipped j bit (n = 700: j 2 -> 0) in the 2-stage RTL's PROM is caught.
add_test(NAME exhaustive_k2_catches_prom_j_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=mismatch at n=700 "
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 690:710 --fault-prom 700:25
          --prom ${BRDF_ROM_DIR}/a_coeffs_k2.hex
)

# One flipped bit, even the LSB, in one PROM word of the RTL is caught and
# the message names that n.
add_test(NAME exhaustive_catches_prom_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=mismatch at n=517 "
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 500:540 --fault-prom 517:0
)
# Address 1023 stands for n = 1023 (out of range, reads a(1000)).
add_test(NAME exhaustive_catches_prom_fault_out_of_range
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=mismatch at n=1023 .*range_err=1"
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 1020:1023 --fault-prom 1023:23
)

# Bad images: written by make_bad_images.cmake from the committed one, each
# with a manifest whose SHA-256 matches, so that the intended check fires.
add_test(NAME exhaustive_bad_images_setup
  COMMAND ${CMAKE_COMMAND} -DSRC=${BRDF_ROM_DIR}/a_coeffs.hex -DOUT_DIR=${bad_dir}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_bad_images.cmake
)
set_tests_properties(exhaustive_bad_images_setup PROPERTIES FIXTURES_SETUP brdf_bad_images)

add_test(NAME exhaustive_refuses_missing_image
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=missing\\.(json|hex): cannot read"
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --prom ${bad_dir}/missing.hex
)
add_test(NAME exhaustive_refuses_short_image
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=short\\.hex: 1023 lines; expected exactly 1024"
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --prom ${bad_dir}/short.hex
)
# Well-formed, matching its manifest, but one word differs from prom_table().
add_test(NAME exhaustive_refuses_wrong_image
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=wrong\\.hex: word at address 3 "
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --prom ${bad_dir}/wrong.hex
)
set_tests_properties(exhaustive_refuses_missing_image exhaustive_refuses_short_image
                     exhaustive_refuses_wrong_image PROPERTIES FIXTURES_REQUIRED brdf_bad_images)

# A failing run keeps its waveform (--trace), complete up to the mismatch
# and readable by brdf-vcddiff: a(1) = 0.5 instead of 0 shows at cos = 2
# LSB, output cycle 6, so the waveform holds 7 rising edges (the reset's
# included).
set(trace_dir ${CMAKE_CURRENT_BINARY_DIR}/trace)
file(MAKE_DIRECTORY ${trace_dir})
add_test(NAME exhaustive_trace_of_failing_run
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=waveform .*fault\\.fst;mismatch at n=1 cos=0x00002 \\(output cycle 6 "
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 1:1 --in-range-only
          --fault-prom 1:13 --trace ${trace_dir}/fault.fst
)
set_tests_properties(exhaustive_trace_of_failing_run PROPERTIES FIXTURES_SETUP exhaustive_trace)
add_test(NAME exhaustive_trace_readable
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=same: 127 signals equal over 7 cycles"
          -P ${expect} -- $<TARGET_FILE:brdf-vcddiff> ${trace_dir}/fault.fst ${trace_dir}/fault.fst
)
set_tests_properties(exhaustive_trace_readable PROPERTIES FIXTURES_REQUIRED exhaustive_trace)
add_test(NAME exhaustive_trace_needs_one_thread
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--trace: one waveform, one thread; expected --threads 1"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --threads 2 --trace ${trace_dir}/x.fst
)
