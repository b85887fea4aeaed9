# The RTL under Icarus Verilog against the Verilated RTL, on one stimulus.
add_executable(brdf-vectors vectors.cpp)
target_link_libraries(brdf-vectors PRIVATE brdf_golden brdf_wave CLI11::CLI11)
brdf_verilate_block(brdf-vectors TRACE_FST)

find_program(BRDF_IVERILOG iverilog REQUIRED)
find_program(BRDF_VVP vvp REQUIRED)

set(run_icarus
  -DVECTORS=$<TARGET_FILE:brdf-vectors> -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP}
  -DRTL_DIR=${BRDF_RTL_DIR} -DTB=${CMAKE_CURRENT_SOURCE_DIR}/brdf_block_tb.v
)

add_test(NAME icarus_matches_verilator
  COMMAND ${CMAKE_COMMAND} ${run_icarus} -DPROM=${BRDF_ROM_DIR}/a_coeffs.hex
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/match
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake
)

# The x/z check bites: with no image, Icarus' PROM holds x and so do the
# outputs once data reaches them.
add_test(NAME icarus_xz_check_bites
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=cycle [0-9]+: x/z in the outputs after the reset"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${CMAKE_COMMAND} ${run_icarus} -DPROM=${CMAKE_CURRENT_BINARY_DIR}/no_such_image.hex
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/no_image -DRANDOM=100
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake
)

# The comparison bites: Icarus with an image whose word 3 is off by a
# few LSBs (from exhaustive_bad_images_setup) disagrees with Verilator.
add_test(NAME icarus_compare_bites
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=Icarus '[^']+', Verilator '[^']+' \\(stimulus of cycle [0-9]+, '1 1 003 "
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${CMAKE_COMMAND} ${run_icarus} -DPROM=${CMAKE_BINARY_DIR}/tb/exhaustive/bad_images/wrong.hex
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/wrong_image -DRANDOM=100
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake
)
set_tests_properties(icarus_compare_bites PROPERTIES FIXTURES_REQUIRED brdf_bad_images)

# Waveforms on request (TRACE): Icarus' VCD and the Verilated block's FST of
# the same stimulus show the same values on every signal the two share,
# under brdf_block_tb.brdf_block and TOP.brdf_block.
add_test(NAME icarus_waveform_setup
  COMMAND ${CMAKE_COMMAND} ${run_icarus} -DPROM=${BRDF_ROM_DIR}/a_coeffs.hex
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/waveform -DRANDOM=100
          -DTRACE=${CMAKE_CURRENT_BINARY_DIR}/waveform/w
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake
)
set_tests_properties(icarus_waveform_setup PROPERTIES FIXTURES_SETUP icarus_waveform)
add_test(NAME icarus_waveform_matches_verilator
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=same: 73 signals equal over 296 cycles"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          $<TARGET_FILE:brdf-vcddiff> ${CMAKE_CURRENT_BINARY_DIR}/waveform/w.verilator.fst
          ${CMAKE_CURRENT_BINARY_DIR}/waveform/w.icarus.vcd
          --scope-a TOP.brdf_block --scope-b brdf_block_tb.brdf_block --only-shared
)
set_tests_properties(icarus_waveform_matches_verilator PROPERTIES FIXTURES_REQUIRED icarus_waveform)
