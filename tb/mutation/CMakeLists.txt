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
  foreach(source brdf_block.cpp brdf_block_pipe.cpp)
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

# The pow unit's mutant netlist (tb/mutation/rtl_mutants.sh --config lin5, the
# sample of scripts/mutate): it is drawn, with every part's mutants, both
# tables checked word for word in it, and Verilator reads the netlist and
# its wrapper without an error. scripts/mutate runs its mutants.
if(BRDF_SYNTH)
  set(pow_mutants_dir ${CMAKE_CURRENT_BINARY_DIR}/rtl_pow_lin5)
  add_test(NAME mutation.rtl_pow_lin5_netlist
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=lin5: 20 mutants in [^ ]+/brdf_pow_mutants_lin5.v \\(.*interp:2"
            -P ${expect} -- ${CMAKE_CURRENT_SOURCE_DIR}/rtl_mutants.sh --config lin5 --count 20
            --seed 1 --out ${pow_mutants_dir})
  set_tests_properties(mutation.rtl_pow_lin5_netlist PROPERTIES FIXTURES_SETUP brdf_pow_mutants)
  add_test(NAME mutation.rtl_pow_lin5_netlist_lint
    COMMAND verilator --lint-only -Wno-fatal -Wno-lint -Wno-style --top-module brdf_pow_lin5
            ${pow_mutants_dir}/brdf_pow_lin5.v ${pow_mutants_dir}/brdf_pow_mutants_lin5.v)
  set_tests_properties(mutation.rtl_pow_lin5_netlist_lint PROPERTIES FIXTURES_REQUIRED brdf_pow_mutants)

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
