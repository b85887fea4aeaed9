# The RTL under Icarus Verilog against the Verilated RTL, on one stimulus.
# brdf-vectors is the paper's block (Squarings = 0); brdf-vectors-k<K> the
# same tool with K squaring stages and the image rom/a_coeffs_k<K>.hex.
# vectors.cpp is compiled once and links the block of every Squarings
# (Verilated once each, model/verilated); each executable's main names its
# k, and the committed image of that k is loaded at run time.
add_library(brdf_vectors STATIC vectors.cpp)
target_include_directories(brdf_vectors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_vectors PUBLIC brdf_io brdf_wave brdf_common
                      brdf_rtl_k0 brdf_rtl_k1 brdf_rtl_k2 brdf_rtl_k3)
foreach(k 0 1 2 3)
  if(k EQUAL 0)
    set(tool brdf-vectors)
    set(image a_coeffs.hex)
  else()
    set(tool brdf-vectors-k${k})
    set(image a_coeffs_k${k}.hex)
  endif()
  add_executable(${tool} vectors_main.cpp)
  target_link_libraries(${tool} PRIVATE brdf_vectors)
  target_compile_definitions(${tool} PRIVATE BRDF_VECTORS_SQUARINGS=${k} BRDF_VECTORS_TOOL="${tool}"
                             BRDF_VECTORS_PROM="${BRDF_ROM_DIR}/${image}")
endforeach()

# brdf-vectors itself needs no Icarus (the fuzzing runs it); the checks do.
if(NOT BRDF_ICARUS)
  return()
endif()
find_program(BRDF_IVERILOG iverilog REQUIRED)
find_program(BRDF_VVP vvp REQUIRED)

set(run_icarus_common
  -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP} -DROM_DIR=${BRDF_ROM_DIR}
  -DRTL_DIR=${BRDF_RTL_DIR} -DTB=${CMAKE_CURRENT_SOURCE_DIR}/brdf_block_tb.v
  -DFILE_LIST=${BRDF_DATAPATH_block_FILE_LIST}
)
set(run_icarus -DVECTORS=$<TARGET_FILE:brdf-vectors> ${run_icarus_common})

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
# icarus_waveform_test(<suffix> <regex> <run_icarus args>...): the traced
# run, then the two waveforms compared.
function(icarus_waveform_test suffix regex)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/waveform${suffix})
  add_test(NAME icarus_waveform_setup${suffix}
    COMMAND ${CMAKE_COMMAND} ${ARGN} -DWORK_DIR=${dir} -DRANDOM=100 -DTRACE=${dir}/w
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake)
  set_tests_properties(icarus_waveform_setup${suffix} PROPERTIES FIXTURES_SETUP icarus_waveform${suffix})
  add_test(NAME icarus_waveform_matches_verilator${suffix}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=${regex}"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            $<TARGET_FILE:brdf-vcddiff> ${dir}/w.verilator.fst ${dir}/w.icarus.vcd
            --scope-a TOP.brdf_block --scope-b brdf_block_tb.brdf_block --only-shared)
  set_tests_properties(icarus_waveform_matches_verilator${suffix} PROPERTIES
                       FIXTURES_REQUIRED icarus_waveform${suffix})
endfunction()
icarus_waveform_test("" "same: 73 signals equal over 296 cycles"
  ${run_icarus} -DPROM=${BRDF_ROM_DIR}/a_coeffs.hex)

# The blocks with K squaring stages (Squarings = K in both simulators, the
# image rom/a_coeffs_k<K>.hex, latency 4 + K), each against brdf-vectors-k<K>.
# 20000 random cycles: the directed cases and both resets are there anyway.
foreach(k 1 2 3)
  set(run_icarus_k -DVECTORS=$<TARGET_FILE:brdf-vectors-k${k}> -DSQUARINGS=${k}
                   ${run_icarus_common})
  add_test(NAME icarus_matches_verilator_k${k}
    COMMAND ${CMAKE_COMMAND} ${run_icarus_k} -DRANDOM=20000
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/match_k${k}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake
  )
  # No image: the a and j fields are x, and so are the squared outputs.
  add_test(NAME icarus_xz_check_bites_k${k}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=cycle [0-9]+: x/z in the outputs after the reset"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} ${run_icarus_k} -DPROM=${CMAKE_CURRENT_BINARY_DIR}/no_such_image.hex
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/no_image_k${k} -DRANDOM=100
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake
  )
endforeach()

# The comparison bites with squarings: the high bit of j of n = 1000 (j 2 ->
# 0: no squaring) flipped in Icarus' 2-stage image; Verilator's is intact.
add_test(NAME icarus_compare_bites_k2
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=Icarus '[^']+', Verilator '[^']+' \\(stimulus of cycle [0-9]+, '1 1 3e8 "
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${CMAKE_COMMAND} -DVECTORS=$<TARGET_FILE:brdf-vectors-k2> -DSQUARINGS=2 ${run_icarus_common}
          -DPROM_FAULT=1000:25 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fault_k2 -DRANDOM=100
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake
)

# Waveforms of the 3-stage block: the paper's signals and those of g_sq[1..3].
icarus_waveform_test(_k3 "same: 116 signals equal over 297 cycles"
  -DVECTORS=$<TARGET_FILE:brdf-vectors-k3> -DSQUARINGS=3 ${run_icarus_common})

# The log2/exp2 pow unit under Icarus against its golden model, every
# configuration: 20000 edges of random inputs with resets in mid-stream
# (tb/icarus/brdf_pow_tb.v), each checked by brdf-pow-exhaustive
# --check-trace at the model's latency (run_icarus.cmake, UNIT=pow).
if(TARGET brdf-pow-exhaustive)
  get_property(pow_configs GLOBAL PROPERTY BRDF_POW_CONFIGS)
  set(run_pow_icarus -DUNIT=pow -DFILE_LIST=${BRDF_DATAPATH_pow_FILE_LIST}
      -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP}
      -DCHECK=$<TARGET_FILE:brdf-pow-exhaustive> -DROM_DIR=${BRDF_ROM_DIR}/pow)
  # PARAMS with commas: the list passes through expect.cmake's command line.
  foreach(id IN LISTS pow_configs)
    brdf_pow_parameters(${id} params)
    string(REPLACE ";" "," params "${params}")
    add_test(NAME icarus_pow_matches_golden_${id}
      COMMAND ${CMAKE_COMMAND} ${run_pow_icarus} -DCONFIG=${id} "-DPARAMS=${params}"
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pow_${id}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake)
    set_tests_properties(icarus_pow_matches_golden_${id} PROPERTIES COST 3)
  endforeach()
  # The check bites: bit 10 of c0 (2^-8) of lin5's last log2 segment (cos
  # just below 1.0) flipped in Icarus' copy of the table.
  brdf_pow_parameters(lin5 params)
  string(REPLACE ";" "," params "${params}")
  add_test(NAME icarus_pow_check_bites
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=brdf-pow-exhaustive: lin5: [^ ]+icarus\\.trace:[0-9]+: expected spec=0x[0-9a-f]+ range_err=. out_valid=. \\(of line [0-9]+'s inputs\\), got spec="
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} ${run_pow_icarus} -DCONFIG=lin5 "-DPARAMS=${params}"
            -DTABLE_FAULT=log2:31:10 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pow_fault
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake)
  # A trace line that is not 0/1 bits and hex (an x from Icarus) is refused
  # in one line.
  set(bad_trace ${CMAKE_CURRENT_BINARY_DIR}/pow_bad.trace)
  file(WRITE ${bad_trace} "0 0 000 00000 | 0 0 00000\n1 1 3e8 00400 | 0 0 0x0x0\n")
  add_test(NAME icarus_pow_check_refuses_x
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=pow_bad\\.trace:2: expected 'rst_n in_valid n cos \\| out_valid range_err spec'"
            -DEXPECT_STDERR_LINES=1 -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            $<TARGET_FILE:brdf-pow-exhaustive> --check-trace lin5:${bad_trace})
endif()

# The segmented quadratic under Icarus against its golden model, with either
# PROM style: 20000 edges of tb/icarus/brdf_seg_tb.v (the stimulus of
# unit_trace.vh, as the pow unit's), each checked by brdf-seg-exhaustive
# --check-trace at the latency (run_icarus.cmake, UNIT=seg).
if(TARGET brdf-seg-exhaustive)
  set(run_seg_icarus -DUNIT=seg -DFILE_LIST=${BRDF_DATAPATH_seg_FILE_LIST}
      -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP} -DCHECK=$<TARGET_FILE:brdf-seg-exhaustive>
      -DPROM=${BRDF_ROM_DIR}/seg/seg8.hex -DCASE_ROM=${BRDF_ROM_DIR}/seg/seg8.v)
  foreach(style file case)
    add_test(NAME icarus_seg_matches_golden_${style}
      COMMAND ${CMAKE_COMMAND} ${run_seg_icarus} -DPROM_STYLE=${style}
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/seg_${style}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake)
    set_tests_properties(icarus_seg_matches_golden_${style} PROPERTIES COST 3)
  endforeach()
  # The check bites: bit 17 of C (0.5) of segment 0 of the set of n =
  # 512..575 (address 704; cos = 0x0ffff there) flipped in Icarus' image.
  add_test(NAME icarus_seg_check_bites
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=brdf-seg-exhaustive: seg8: [^ ]+icarus\\.trace:[0-9]+: expected spec=0x[0-9a-f]+ range_err=. out_valid=. \\(of line [0-9]+'s inputs\\), got spec="
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} ${run_seg_icarus} -DPROM_FAULT=704:17
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/seg_fault
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_icarus.cmake)
endif()
