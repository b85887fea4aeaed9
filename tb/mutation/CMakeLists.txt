# Mutation testing (docs/mutation.md). scripts/mutate runs every mutant of
# cpp_mutants.tsv and of Yosys's mutate pass against the whole suite; here
# ctest keeps a fixed handful, each of which must be killed, so that the
# machinery cannot rot: a mutant whose text no longer occurs in its file
# stops the configure.

# scripts/mutate edits the mutated files in its copy, where these would stop
# the configure: it turns them off.
option(BRDF_MUTATION_TESTS "The handful of mutants that ctest requires killed" ON)
if(NOT BRDF_MUTATION_TESTS)
  return()
endif()

set(mutants_tsv ${CMAKE_CURRENT_SOURCE_DIR}/cpp_mutants.tsv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${mutants_tsv})
file(STRINGS ${mutants_tsv} mutant_lines REGEX "^[^#]")

# Writes the mutated copy of mutant <id>'s file under mutants/<id>/, at the
# same path as in the source tree, and sets <out_root> to mutants/<id>.
include(${CMAKE_SOURCE_DIR}/tb/cmake/mutated_copy.cmake)
function(brdf_cpp_mutant id out_root)
  set(found OFF)
  foreach(line IN LISTS mutant_lines)
    if(line MATCHES "^([^\t]+)\t([^\t]+)\t([^\t]+)\t([^\t]+)\t([^\t]+)\t([^\t]+)\t([^\t]+)$"
       AND CMAKE_MATCH_1 STREQUAL id)
      set(found ON)
      set(file ${CMAKE_MATCH_4})
      set(text "${CMAKE_MATCH_5}")
      set(mutated "${CMAKE_MATCH_6}")
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "${mutants_tsv}: no mutant '${id}'")
  endif()
  set(root ${CMAKE_BINARY_DIR}/mutants/${id})
  brdf_mutated_copy(${CMAKE_SOURCE_DIR}/${file} "${text}" "${mutated}" ${root}/${file})
  set(${out_root} ${root} PARENT_SCOPE)
endfunction()

set(expect ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake)

# A golden mutant: ADD2 without its rounding half, in the golden header
# alone. The SystemC model, which shares none of that arithmetic, catches it.
brdf_cpp_mutant(golden_add2_half root)
add_executable(mutant-golden_add2_half ${CMAKE_SOURCE_DIR}/tb/exhaustive/sc_exhaustive.cpp)
target_include_directories(mutant-golden_add2_half BEFORE PRIVATE ${root}/model/golden)
target_compile_definitions(mutant-golden_add2_half PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(mutant-golden_add2_half PRIVATE brdf_sc brdf_io brdf_common)
add_test(NAME mutation.golden_add2_half
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=mismatch at k=0 n=[0-9]+ cos=0x"
          -P ${expect} -- $<TARGET_FILE:mutant-golden_add2_half> --n-lo 1 --n-hi 64
          ${BRDF_ROM_DIR}/a_coeffs.hex)

# A golden mutant of the pow unit: RND with a quarter of Q's LSB instead of
# the half, in the golden header alone. brdf-pow-exhaustive's RTL, which
# shares none of that arithmetic, differs from the first codes on.
if(TARGET brdf_pow_lanes)
  brdf_cpp_mutant(golden_pow_rnd_half root)
  add_executable(mutant-golden_pow_rnd_half ${CMAKE_SOURCE_DIR}/tb/exhaustive/pow_exhaustive.cpp)
  target_include_directories(mutant-golden_pow_rnd_half BEFORE PRIVATE ${root}/model/golden)
  target_include_directories(mutant-golden_pow_rnd_half PRIVATE
                             ${CMAKE_BINARY_DIR}/tb/exhaustive/pow_models)
  target_compile_definitions(mutant-golden_pow_rnd_half PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}"
                             BRDF_POW_LANES=${BRDF_POW_LANES})
  target_link_libraries(mutant-golden_pow_rnd_half PRIVATE brdf_io brdf_common brdf_pow_lanes)
  add_test(NAME mutation.golden_pow_rnd_half
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=lin5: mismatch at n=[0-9]+ cos=0x"
            -P ${expect} -- $<TARGET_FILE:mutant-golden_pow_rnd_half> --threads 1 --n-range 1:8)
endif()

# A SystemC model built from mutated sources: its library, then the check
# that must kill it.
function(brdf_sc_mutant_library id)
  brdf_cpp_mutant(${id} root)
  # The block's sources, the mutated one in place of its original.
  set(block)
  foreach(source brdf_block.cpp brdf_block_pipe.cpp brdf_seg.cpp)
    if(EXISTS ${root}/model/systemc/brdf_sc/${source})
      list(APPEND block ${root}/model/systemc/brdf_sc/${source})
    else()
      list(APPEND block ${CMAKE_SOURCE_DIR}/model/systemc/brdf_sc/${source})
    endif()
  endforeach()
  add_library(brdf_sc_${id} ${block})
  # A mutated header comes first; brdf_block.cpp's own headers after it.
  target_include_directories(brdf_sc_${id} BEFORE PUBLIC ${root}/model/systemc)
  target_include_directories(brdf_sc_${id} PUBLIC ${CMAKE_SOURCE_DIR}/model/systemc)
  target_link_libraries(brdf_sc_${id} PUBLIC brdf_systemc brdf_io)
endfunction()

# A SystemC mutant that the exhaustive SystemC check must kill, on the
# image and n codes of its further arguments.
function(sc_exhaustive_mutant id regex)
  brdf_sc_mutant_library(${id})
  add_executable(mutant-${id} ${CMAKE_SOURCE_DIR}/tb/exhaustive/sc_exhaustive.cpp)
  target_compile_definitions(mutant-${id} PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
  target_link_libraries(mutant-${id} PRIVATE brdf_sc_${id} brdf_common)
  add_test(NAME mutation.${id}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=${regex}"
            -P ${expect} -- $<TARGET_FILE:mutant-${id}> ${ARGN})
endfunction()

# A SystemC mutant that one test case of the model's unit tests must kill,
# failing `failed` assertions (Catch2's exit code). The tests' objects are
# those of brdf_sc_tests: a mutation in brdf_block*.cpp, which they do not
# include, reaches them through the library.
function(sc_unit_mutant id test_case failed regex)
  brdf_sc_mutant_library(${id})
  add_executable(mutant-${id} $<TARGET_OBJECTS:brdf_sc_test_objects>)
  target_link_libraries(mutant-${id} PRIVATE brdf_sc_${id} Catch2::Catch2WithMain)
  add_test(NAME mutation.${id}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=${failed} "-DEXPECT_REGEX=${regex}"
            -P ${expect} -- $<TARGET_FILE:mutant-${id}> "${test_case}")
endfunction()

# CLAMP without its clamp: the exhaustive SystemC check.
sc_exhaustive_mutant(sc_clamp_removed "mismatch at k=0 n=[0-9]+ cos=0x"
                     --n-lo 1000 --n-hi 1000 ${BRDF_ROM_DIR}/a_coeffs.hex)

# out_valid one cycle early: the model's unit test of the pipeline stages
# fails both checks of out_valid.
sc_unit_mutant(sc_valid_delay "one sample moves one stage per rising edge" 2
  "CHECK_FALSE\\( h.out_valid.read\\(\\) \\);test cases: +1 \\| +0 passed \\| +1 failed")

# The pipelined block's ADD2 chunks without their carry in of 1: the
# exhaustive check of the pipelined block, at n = 1000.
sc_exhaustive_mutant(sc_p1_chunk_carry_in "mismatch at k=0 pipeline=1 n=1000 cos=0x"
                     --pipeline 1 --n-lo 1000 --n-hi 1000 ${BRDF_ROM_DIR}/a_coeffs.hex)

# The pipelined block's range flag of n without n_loaded: the flag of RG1's
# reset value, n = 0, comes out after a reset, in each of the four k, where
# the unit test of the latency has every n in range. The datapath alone, and
# so the exhaustive check, cannot show it.
sc_unit_mutant(sc_p1_n_loaded "the pipelined block puts a sample out after 9 + 2k edges for every k" 4
  "CHECK\\( range_errs\\[k\\] == 0 \\);test cases: +1 \\| +0 passed \\| +1 failed")

# A mutant of the segmented quadratic's SystemC model (seg_parts.h or
# brdf_seg.cpp, which no other part of the model includes): brdf_seg.cpp
# compiled with it in an executable of its own, ahead of brdf_sc, whose own
# brdf_seg.cpp.o, defining nothing else, is then never pulled; one file
# compiled per mutant. `sources`: the rest of the executable.
function(sc_seg_mutant id sources)
  brdf_cpp_mutant(${id} root)
  set(seg ${CMAKE_SOURCE_DIR}/model/systemc/brdf_sc/brdf_seg.cpp)
  if(EXISTS ${root}/model/systemc/brdf_sc/brdf_seg.cpp)
    set(seg ${root}/model/systemc/brdf_sc/brdf_seg.cpp)
  endif()
  add_executable(mutant-${id} ${seg} ${sources})
  target_include_directories(mutant-${id} BEFORE PRIVATE ${root}/model/systemc)
  target_compile_definitions(mutant-${id} PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
  target_link_libraries(mutant-${id} PRIVATE brdf_sc brdf_io brdf_common)
endfunction()
# Killed by brdf-sc-exhaustive --seg, on the n codes of the further arguments.
function(sc_seg_exhaustive_mutant id regex)
  sc_seg_mutant(${id} ${CMAKE_SOURCE_DIR}/tb/exhaustive/sc_exhaustive.cpp)
  add_test(NAME mutation.${id}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=${regex}"
            -P ${expect} -- $<TARGET_FILE:mutant-${id}> --seg ${ARGN})
endfunction()
# Killed by one test case of the model's unit tests, failing `failed` assertions.
function(sc_seg_unit_mutant id test_case failed regex)
  sc_seg_mutant(${id} $<TARGET_OBJECTS:brdf_sc_test_objects>)
  target_link_libraries(mutant-${id} PRIVATE Catch2::Catch2WithMain)
  add_test(NAME mutation.${id}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=${failed} "-DEXPECT_REGEX=${regex}"
            -P ${expect} -- $<TARGET_FILE:mutant-${id}> "${test_case}")
endfunction()
# The segmented quadratic's segment compare with > for >=: u exactly at a
# boundary stays below it; the exhaustive check, at n = 3.
sc_seg_exhaustive_mutant(sc_seg_compare "mismatch at seg=seg8 n=3 cos=0x00aab: systemc spec=0x0002e"
                         --threads 1 --n-lo 1 --n-hi 8)
# No one flag: with the committed image, whose C of every first segment is
# 1.0, the datapath gives 1.0 at c = 1.0 all the same, and the exhaustive
# check passes; the unit test of the flags, whose second model's PROM is
# all zeros, fails both its checks at cos = 1.0 and above (4 assertions).
sc_seg_unit_mutant(sc_seg_one_flag "the segmented quadratic's flags ride with their sample and force 0 and 1.0" 4
  "all zeros;CHECK\\( m->evaluate\\(c\\.n, c\\.cos\\)\\.spec == c\\.spec \\);test cases: +1 \\| +0 passed \\| +1 failed")
# c0_q3 kept through a reset: no output shows it before the next sample
# (spec_q resets), the unit test of the reset does (2 assertions).
sc_seg_unit_mutant(sc_seg_c0_reset "reset clears every register of the segmented quadratic at once\\, without a clock edge" 2
  "CHECK\\( all_zero\\(h\\.dut\\.stages\\(\\)\\) \\);test cases: +1 \\| +0 passed \\| +1 failed")

# The pow unit's mutant netlist (tb/mutation/rtl_mutants.sh --config lin5, the
# sample of scripts/mutate): it is drawn, with every part's mutants, both
# tables checked word for word in it, and Verilator reads the netlist and
# its wrapper without an error. scripts/mutate runs its mutants.
# rtl_netlist_tests(<id> <unit> <count> <regex>): mutation.rtl_<unit>_<id>_netlist
# draws <count> mutants of configuration <id> (rtl_mutants.sh --config, seed
# 1) into rtl_<unit>_<id>/, its output matching <regex> (fixture
# brdf_<unit>_mutants), and mutation.rtl_<unit>_<id>_netlist_lint has
# Verilator read the netlist and its wrapper brdf_<unit>_<id>.
function(rtl_netlist_tests id unit count regex)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/rtl_${unit}_${id})
  set(name mutation.rtl_${unit}_${id}_netlist)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=${id}: ${count} mutants in [^ ]+/brdf_${unit}_mutants_${id}.v \\(${regex}"
            -P ${expect} -- ${CMAKE_CURRENT_SOURCE_DIR}/rtl_mutants.sh --config ${id} --count ${count}
            --seed 1 --out ${dir})
  set_tests_properties(${name} PROPERTIES FIXTURES_SETUP brdf_${unit}_mutants)
  add_test(NAME ${name}_lint
    COMMAND verilator --lint-only -Wno-fatal -Wno-lint -Wno-style --top-module brdf_${unit}_${id}
            ${dir}/brdf_${unit}_${id}.v ${dir}/brdf_${unit}_mutants_${id}.v)
  set_tests_properties(${name}_lint PROPERTIES FIXTURES_REQUIRED brdf_${unit}_mutants)
endfunction()
if(BRDF_SYNTH)
  rtl_netlist_tests(lin5 pow 20 ".*interp:2")

  # The same of the pipelined block (--pipeline 1 --squarings 0, the sample
  # of scripts/mutate): every part of its path drawn, the image checked,
  # and Verilator reads the netlist and its wrapper as brdf_rtl_p1_k0 does.
  set(p1_mutants_dir ${CMAKE_CURRENT_BINARY_DIR}/rtl_p1_k0)
  add_test(NAME mutation.rtl_p1_k0_netlist
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=Pipeline=1 Squarings=0: 32 mutants in [^ ]+/brdf_block_mutants_p1_k0.v \\(.*range_flag:2.*join_select:2.*join_chunks:2.*add2_resolve:2.*chunk_add:2"
            -P ${expect} -- ${CMAKE_CURRENT_SOURCE_DIR}/rtl_mutants.sh --squarings 0 --pipeline 1
            --count 20 --seed 1 --out ${p1_mutants_dir})
  set_tests_properties(mutation.rtl_p1_k0_netlist PROPERTIES FIXTURES_SETUP brdf_p1_mutants)
  add_test(NAME mutation.rtl_p1_k0_netlist_lint
    COMMAND verilator --lint-only -Wno-fatal -Wno-lint -Wno-style --top-module brdf_block
            -GPipeline=1 ${p1_mutants_dir}/brdf_block_p1_k0.v
            ${p1_mutants_dir}/brdf_block_mutants_p1_k0.v)
  set_tests_properties(mutation.rtl_p1_k0_netlist_lint PROPERTIES FIXTURES_REQUIRED brdf_p1_mutants)
endif()

# The RTL mutants need Yosys (for the netlists) and Icarus.
if(NOT (BRDF_SYNTH AND BRDF_ICARUS))
  return()
endif()

# Three RTL mutants of Yosys's mutate pass (the paper's block, seed 1), in
# three parts, run under Icarus against the Verilated RTL on the stimulus of
# icarus_matches_verilator: each must differ. Mutant 0, the netlist without
# a mutation, must match it. The sample follows the RTL's structure
# (docs/mutation.md), so mutation.rtl_k0_sample checks that each number is
# still the mutant its test names.
set(rtl_mutants_dir ${CMAKE_CURRENT_BINARY_DIR}/rtl_k0)
set(rtl_mutants_netlist ${rtl_mutants_dir}/brdf_block_k0.v ${rtl_mutants_dir}/brdf_block_mutants_k0.v)
get_property(rtl_sources GLOBAL PROPERTY BRDF_RTL_SOURCES)
add_custom_command(OUTPUT ${rtl_mutants_netlist}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rtl_mutants.sh --squarings 0 --count 20 --seed 1
          --out ${rtl_mutants_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rtl_mutants.sh ${rtl_sources} ${BRDF_ROM_DIR}/a_coeffs.hex
  COMMENT "Yosys mutate: 20 mutants of brdf_block, Squarings = 0"
  VERBATIM)
add_custom_target(rtl_mutants_k0 ALL DEPENDS ${rtl_mutants_netlist})
string(REPLACE ";" "|" netlist_arg "${rtl_mutants_netlist}")
set(sample_regex)
# rtl_mutant_test(<name> <mutant> [<part,kind>]): part and kind as the CSV has them.
function(rtl_mutant_test name mutant)
  set(run -DVECTORS=$<TARGET_FILE:brdf-vectors> -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP}
      -DROM_DIR=${BRDF_ROM_DIR} -DRTL_DIR=${BRDF_RTL_DIR}
      -DTB=${CMAKE_SOURCE_DIR}/tb/icarus/brdf_block_tb.v -DRTL_SOURCES=${netlist_arg}
      -DFILE_LIST=${BRDF_DATAPATH_block_FILE_LIST}
      -DPLUSARGS=+brdf_mutant=${mutant} -DRANDOM=2000
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}
      -P ${CMAKE_SOURCE_DIR}/tb/icarus/run_icarus.cmake)
  if(mutant EQUAL 0)
    add_test(NAME mutation.${name} COMMAND ${CMAKE_COMMAND} ${run})
  else()
    add_test(NAME mutation.${name}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=Icarus '[^']+', Verilator '[^']+'"
              -P ${expect} -- ${CMAKE_COMMAND} ${run})
    string(REGEX REPLACE "^(.)$" "0\\1" number ${mutant})
    set(sample_regex ${sample_regex} "rtl_k0_${number},${ARGV2}," PARENT_SCOPE)
  endif()
endfunction()
rtl_mutant_test(rtl_k0_none 0)
rtl_mutant_test(rtl_k0_01_rg2_inverted_bit 1 rg2,inv)
rtl_mutant_test(rtl_k0_10_rg1_range_flag_inverted 10 rg1,inv)
rtl_mutant_test(rtl_k0_18_clamp_bits_xored 18 clamp,cnot1)
add_test(NAME mutation.rtl_k0_sample
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=${sample_regex}"
          -P ${expect} -- ${CMAKE_COMMAND} -E cat ${rtl_mutants_dir}/mutants_k0.csv)

# The same of the segmented quadratic (tb/mutation/rtl_mutants.sh --config
# seg8, the sample of scripts/mutate: 24 mutants, every part): its netlist
# is drawn with its image checked word for word and lints as the exhaustive
# run's lanes read it, and three of its mutants, in three parts, run under
# Icarus against the golden model (run_icarus.cmake, UNIT=seg; 2000 edges):
# each must fail the check, mutant 0 must pass it, and
# mutation.rtl_seg_seg8_sample checks that each number is still the mutant
# its test names.
if(TARGET brdf-seg-exhaustive)
  rtl_netlist_tests(seg8 seg 24 ".*mul1:2")
  set(seg_mutants_dir ${CMAKE_CURRENT_BINARY_DIR}/rtl_seg_seg8)
  set(seg_netlist ${seg_mutants_dir}/brdf_seg_seg8.v ${seg_mutants_dir}/brdf_seg_mutants_seg8.v)
  string(REPLACE ";" "|" seg_netlist_arg "${seg_netlist}")
  set(seg_sample_regex)
  set(seg_mutant_tests mutation.rtl_seg_seg8_netlist_lint)
  foreach(case "none;0" "08_rg_bit_stuck;8;rg,const1" "21_addr_bit_inverted;21;addr,inv"
               "05_mul2_bit_inverted;5;mul2,inv")
    list(GET case 0 name)
    list(GET case 1 mutant)
    set(run -DUNIT=seg -DFILE_LIST=${BRDF_DATAPATH_seg_FILE_LIST}
        -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP} -DCHECK=$<TARGET_FILE:brdf-seg-exhaustive>
        -DPROM=${BRDF_ROM_DIR}/seg/seg8.hex -DRTL_SOURCES=${seg_netlist_arg}
        -DPLUSARGS=+brdf_mutant=${mutant} -DEDGES=2000
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rtl_seg_seg8_${name}
        -P ${CMAKE_SOURCE_DIR}/tb/icarus/run_icarus.cmake)
    if(mutant EQUAL 0)
      add_test(NAME mutation.rtl_seg_seg8_${name} COMMAND ${CMAKE_COMMAND} ${run})
    else()
      add_test(NAME mutation.rtl_seg_seg8_${name}
        COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
                "-DEXPECT_REGEX=brdf-seg-exhaustive: seg8: [^ ]+icarus\\.trace:[0-9]+: expected spec="
                -P ${expect} -- ${CMAKE_COMMAND} ${run})
      list(GET case 2 part_kind)
      string(SUBSTRING "${name}" 0 2 number)
      list(APPEND seg_sample_regex "rtl_seg_seg8_${number},${part_kind},")
    endif()
    list(APPEND seg_mutant_tests mutation.rtl_seg_seg8_${name})
  endforeach()
  add_test(NAME mutation.rtl_seg_seg8_sample
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0 "-DEXPECT_REGEX=${seg_sample_regex}"
            -P ${expect} -- ${CMAKE_COMMAND} -E cat ${seg_mutants_dir}/seg_mutants_seg8.csv)
  list(APPEND seg_mutant_tests mutation.rtl_seg_seg8_sample)
  set_tests_properties(${seg_mutant_tests} PROPERTIES FIXTURES_REQUIRED brdf_seg_mutants)
endif()
