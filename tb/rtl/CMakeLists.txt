# The RTL alone: lint and generic synthesis, for every Squarings.
get_property(BRDF_RTL_SOURCES GLOBAL PROPERTY BRDF_RTL_SOURCES)
set(BRDF_PROM_HEX ${BRDF_ROM_DIR}/a_coeffs.hex)

# Lint: every Verilator -Wall warning is an error; no waivers. rtl_lint is
# the paper's block, rtl_lint_k<K> the block with K squaring stages; all
# through the file list, from the repository root, as a user runs it, with
# the image of that k (the "file" PROM requires one).
set(lint_no_image verilator --lint-only -Wall -f rtl/brdf_block.f --top-module brdf_block)
set(lint ${lint_no_image} -GPromFile=\"rom/a_coeffs.hex\")
foreach(k 0 1 2 3)
  set(name rtl_lint_k${k})
  set(gen -GPromFile=\"rom/a_coeffs_k${k}.hex\" -GSquarings=${k})
  if(k EQUAL 0)
    set(name rtl_lint)
    set(gen -GPromFile=\"rom/a_coeffs.hex\")
  endif()
  add_test(NAME ${name} COMMAND ${lint_no_image} ${gen} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # The pipelined block (docs/pipeline.md), and around it the stream wrapper
  # with its registered source port.
  add_test(NAME rtl_lint_p1_k${k} COMMAND ${lint_no_image} ${gen} -GPipeline=1
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  add_test(NAME rtl_stream_lint_p1_k${k}
           COMMAND verilator --lint-only -Wall -f rtl/brdf_stream.f --top-module brdf_stream ${gen}
                   -GPipeline=1 -GOutReg=1
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
# A Pipeline other than 0 and 1, or Pipeline = 1 with other than the default
# widths, stops elaboration, naming the rule.
foreach(bad "pipeline_2;-GPipeline=2;brdf_block_Pipeline_must_be_0_or_1"
            "pipeline_widths;-GPipeline=1;-GAW=20;brdf_block_Pipeline_needs_the_default_widths")
  list(POP_FRONT bad name)
  list(POP_BACK bad regex)
  add_test(NAME rtl_lint_refuses_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=${regex}"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${lint} ${bad}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()

# The stream wrapper (docs/stream.md) through its own list, every k, with
# either OutReg (rtl_stream_lint_out_reg_k<K>: the registered source port).
set(stream_lint verilator --lint-only -Wall -f rtl/brdf_stream.f --top-module brdf_stream)
foreach(k 0 1 2 3)
  set(image rom/a_coeffs_k${k}.hex)
  if(k EQUAL 0)
    set(image rom/a_coeffs.hex)
  endif()
  add_test(NAME rtl_stream_lint_k${k} COMMAND ${stream_lint} -GSquarings=${k}
           -GPromFile=\"${image}\" WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  add_test(NAME rtl_stream_lint_out_reg_k${k} COMMAND ${stream_lint} -GSquarings=${k} -GOutReg=1
           -GPromFile=\"${image}\" WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
# An OutReg other than 0 and 1 stops elaboration, naming the rule.
add_test(NAME rtl_stream_lint_refuses_bad_out_reg
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=brdf_stream_OutReg_must_be_0_or_1"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${stream_lint} -GOutReg=2
          -GPromFile=\"rom/a_coeffs.hex\"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# A "file" PROM without an image is refused, naming PromFile, by Verilator,
# Icarus (below) and Yosys (further below): it would simulate as x or 0.
set(no_image_regex "brdf_block_PromFile_must_name_a_prom_image")
add_test(NAME rtl_lint_refuses_no_prom_file
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=${no_image_regex}"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${lint_no_image}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME rtl_stream_lint_refuses_no_prom_file
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=${no_image_regex}"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${stream_lint}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# A user's own Verilator build through the file lists, with nothing added
# (no define, no C++ of the project's: the PROM's DPI import is the
# project's drivers' alone), runs and matches the golden datapath bit for
# bit (run_user_flow.cmake, user_flow_tb.sv, user_flow_stream_tb.sv). The
# check bites: the same executable run where its image has bit 13 of a(100)
# (a + 1/2) flipped. Plain build only, like the pow unit's RTL checks below.
if(NOT BRDF_SANITIZE)
  add_executable(brdf-user-flow-check user_flow_check.cpp)
  target_link_libraries(brdf-user-flow-check PRIVATE brdf_golden brdf_common)
  set(user_flow -DVERILATOR=verilator -DCHECK=$<TARGET_FILE:brdf-user-flow-check>
      -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DPROM=rom/a_coeffs.hex)
  set(user_flow_block ${user_flow} -DLIST=rtl/brdf_block.f -DTB=tb/rtl/user_flow_tb.sv
      -DTOP=user_flow_tb -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/user_flow
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_user_flow.cmake)
  add_test(NAME rtl_user_flow_verilator COMMAND ${CMAKE_COMMAND} ${user_flow_block})
  add_test(NAME rtl_user_flow_verilator_stream
    COMMAND ${CMAKE_COMMAND} ${user_flow} -DLIST=rtl/brdf_stream.f
            -DTB=tb/rtl/user_flow_stream_tb.sv -DTOP=user_flow_stream_tb
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/user_flow_stream
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_user_flow.cmake)
  # Seconds, nearly all of it Verilator's build (tb/CMakeLists.txt).
  set_tests_properties(rtl_user_flow_verilator rtl_user_flow_verilator_stream PROPERTIES COST 30)
  set_tests_properties(rtl_user_flow_verilator PROPERTIES FIXTURES_SETUP brdf_user_flow)
  add_test(NAME rtl_user_flow_check_bites
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=results_fault\\.txt: line [0-9]+: n 064 cos [0-9a-f]+: spec [0-9a-f]+ range_err 0, golden spec [0-9a-f]+ range_err 0"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} -DPROM_FAULT=100:13 ${user_flow_block})
  set_tests_properties(rtl_user_flow_check_bites PROPERTIES FIXTURES_REQUIRED brdf_user_flow)
endif()

# The log2/exp2 pow unit (docs/pow.md) through its own list, every
# configuration of rom/pow/configs.txt (its parameters from rom/pow/<id>.json).
# Its RTL-only checks (lint, Icarus, synthesis) run in the plain build only:
# they check no C++, and the sanitized build's time counts twice in CI.
get_property(pow_configs GLOBAL PROPERTY BRDF_POW_CONFIGS)
set(pow_checks ON)
if(BRDF_SANITIZE)
  set(pow_configs)
  set(pow_checks OFF)
endif()
set(pow_lint verilator --lint-only -Wall -f rtl/brdf_pow.f --top-module brdf_pow)
foreach(id IN LISTS pow_configs)
  brdf_pow_parameters(${id} params)
  add_test(NAME rtl_pow_lint_${id} COMMAND ${pow_lint} ${params} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
# An interpolation degree the unit does not have is refused, naming the fault.
if(pow_checks)
  add_test(NAME rtl_pow_lint_refuses_degree_3
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=brdf_pow_degree_must_be_1_or_2"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${pow_lint} -GDegree=3
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()

# The segmented quadratic (docs/seg.md) through its own list, with either
# PROM style, and its refusals: no PromFile with the "file" PROM, and a
# Config other than seg8, each stops elaboration naming the fault, in
# Verilator, Icarus (below) and Yosys (further below). Plain build only, as
# the pow unit's.
# brdf_refusal_case(<"name;args;regex">): name, args (a command line's
# words) and regex of one refusal test.
macro(brdf_refusal_case case)
  set(refusal "${case}")
  list(GET refusal 0 name)
  list(GET refusal 1 args)
  list(GET refusal 2 regex)
  separate_arguments(args)
endmacro()
set(seg_lint verilator --lint-only -Wall -f rtl/brdf_seg.f --top-module brdf_seg)
set(seg_image -GPromFile=\"rom/seg/seg8.hex\")
set(seg_no_image_regex "brdf_seg_PromFile_must_name_a_prom_image")
set(seg_config_regex "brdf_seg_Config_must_be_seg8")
if(NOT BRDF_SANITIZE)
  add_test(NAME rtl_seg_lint COMMAND ${seg_lint} ${seg_image} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  add_test(NAME rtl_seg_lint_case_rom COMMAND ${seg_lint} rom/seg/seg8.v -GPromStyle=\"case\"
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  foreach(bad "no_prom_file;;${seg_no_image_regex}"
              "other_config;${seg_image} -GConfig=\"seg4\";${seg_config_regex}"
              "other_prom_style;${seg_image} -GPromStyle=\"rom\";brdf_prom_style_must_be_file_or_case")
    brdf_refusal_case("${bad}")
    add_test(NAME rtl_seg_lint_refuses_${name}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=Cannot find file containing module: '${regex}'"
              -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${seg_lint} ${args}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endforeach()
endif()

# A Squarings the block does not have leaves the outputs undriven: refused.
add_test(NAME rtl_lint_refuses_k4 COMMAND ${lint} -GSquarings=4 WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(rtl_lint_refuses_k4 PROPERTIES WILL_FAIL TRUE)

# The "case" PROM (rom/a_coeffs*.v, brdf_prom_case) lints clean with the
# block of its Squarings, and no PromFile; any other PromStyle than "file"
# or "case" is refused, naming the fault.
foreach(k 0 1 2 3)
  set(rom rom/a_coeffs_k${k}.v)
  if(k EQUAL 0)
    set(rom rom/a_coeffs.v)
  endif()
  add_test(NAME rtl_lint_case_rom_k${k}
    COMMAND ${lint_no_image} ${rom} -GSquarings=${k} -GPromStyle=\"case\"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
add_test(NAME rtl_lint_refuses_other_prom_style
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=brdf_prom_style_must_be_file_or_case"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${lint} -GPromStyle=\"rom\"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The file lists name every source once: brdf_block.f every .v but the
# stream wrapper's, brdf_stream.f the wrapper's and the rest by its library,
# rtl/. The check bites on a block list without brdf_clamp.v, on one with
# brdf_stream.v and on a stream list without brdf_stream.v or without its
# library.
set(check_list -DRTL_DIR=${BRDF_RTL_DIR} -DROOT=${CMAKE_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_file_list.cmake)
# The pow unit's own files (brdf_pow*.v) and the segmented quadratic's
# (brdf_seg*.v) are in neither of the block's lists; brdf_pow.f and
# brdf_seg.f name them and the parts each shares with the block.
set(not_pow "-DEXCLUDE_REGEX=^brdf_(pow|seg).*\\.v$")
set(block_only -DEXCLUDE=brdf_stream.v ${not_pow})
add_test(NAME rtl_file_list_complete
  COMMAND ${CMAKE_COMMAND} -DFILE_LIST=${BRDF_RTL_DIR}/brdf_block.f ${block_only} ${check_list})
set(stream_only -DLISTED=brdf_stream.v)
add_test(NAME rtl_file_list_stream_complete
  COMMAND ${CMAKE_COMMAND} -DFILE_LIST=${BRDF_RTL_DIR}/brdf_stream.f ${stream_only} ${check_list})
# The block's own parts: those of the paper's datapath and of the pipelined one.
set(pow_only "-DEXCLUDE=brdf_block.v,brdf_mul1.v,brdf_add1.v,brdf_mul2.v,brdf_add2.v,brdf_clamp.v,brdf_square.v,brdf_stream.v,brdf_one_minus.v,brdf_mul_split.v,brdf_mul_join.v,brdf_join_chunks.v,brdf_join_select.v,brdf_chunk_add.v,brdf_mul2_split.v,brdf_add2_csa.v,brdf_add2_chunks.v,brdf_add2_resolve.v,brdf_spec_select.v,brdf_square_join.v,brdf_delay.v,brdf_range_flag.v")
add_test(NAME rtl_file_list_pow_complete
  COMMAND ${CMAKE_COMMAND} -DFILE_LIST=${BRDF_RTL_DIR}/brdf_pow.f ${pow_only}
          "-DEXCLUDE_REGEX=^brdf_seg.*\\.v$" ${check_list})
# The segmented quadratic: its own parts and those it shares with the block
# (the PROM); every other .v left out.
file(GLOB rtl_sources RELATIVE ${BRDF_RTL_DIR} ${BRDF_RTL_DIR}/*.v)
set(not_seg "")
foreach(name IN LISTS rtl_sources)
  if(NOT name MATCHES "^brdf_seg.*\\.v$" AND NOT name MATCHES "^brdf_prom\\.v$")
    list(APPEND not_seg ${name})
  endif()
endforeach()
string(REPLACE ";" "," not_seg "${not_seg}")
add_test(NAME rtl_file_list_seg_complete
  COMMAND ${CMAKE_COMMAND} -DFILE_LIST=${BRDF_RTL_DIR}/brdf_seg.f -DEXCLUDE=${not_seg} ${check_list})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${BRDF_RTL_DIR}/brdf_block.f ${BRDF_RTL_DIR}/brdf_stream.f ${BRDF_RTL_DIR}/brdf_pow.f
             ${BRDF_RTL_DIR}/brdf_seg.f)
# file_list_refused(<test> <short> <text> <regex> <check args>...): the
# check refuses the list <text>, written as <short>.f, saying
# "<short>.f: <regex>".
function(file_list_refused name short text regex)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${short}.f "${text}")
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=${short}\\.f: ${regex}"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} -DFILE_LIST=${CMAKE_CURRENT_BINARY_DIR}/${short}.f ${ARGN} ${check_list})
endfunction()
# file_list_check_bites(<test> <list> <file> <short> <check args>...): the
# check refuses <list> without the lines naming <file>; every other line
# stays as it is (read whole: a ';' in a comment is no list separator).
function(file_list_check_bites name list file short)
  string(REPLACE "." "\\." file_regex "${file}")
  file(READ ${BRDF_RTL_DIR}/${list} list_text)
  string(REGEX REPLACE "[^\n]*${file_regex}[^\n]*\n" "" short_list "${list_text}")
  file_list_refused(${name} ${short} "${short_list}" "does not list .*${file_regex}" ${ARGN})
endfunction()
# A pow list without its interpolator is refused, and so are a block list
# without brdf_clamp.v, a stream list without brdf_stream.v or without its
# library, and a block list with brdf_stream.v.
file_list_check_bites(rtl_file_list_check_bites_pow brdf_pow.f brdf_pow_interp.v pow_short ${pow_only})
file_list_check_bites(rtl_file_list_check_bites_seg brdf_seg.f brdf_seg_mul2.v seg_short
                      -DEXCLUDE=${not_seg})
file_list_check_bites(rtl_file_list_check_bites brdf_block.f brdf_clamp.v short_list ${block_only})
file_list_check_bites(rtl_file_list_check_bites_stream brdf_stream.f brdf_stream.v stream_short ${stream_only})
file(READ ${BRDF_RTL_DIR}/brdf_stream.f stream_list)
string(REGEX REPLACE "\n-y [^\n]*" "" stream_no_library "${stream_list}")
file_list_refused(rtl_file_list_check_bites_stream_library stream_no_library "${stream_no_library}"
                  "expected -y of .* and \\+libext\\+\\.v" ${stream_only})
file(READ ${BRDF_RTL_DIR}/brdf_block.f block_list)
file_list_refused(rtl_file_list_check_bites_block_with_stream block_with_stream
                  "${block_list}rtl/brdf_stream.v\n"
                  "lists .*brdf_stream\\.v, which it must leave out" ${block_only})

# The FuseSoC core names existing files, the RTL of the file list, and
# parameters of brdf_block; the check bites on a core without brdf_clamp.v.
# It needs PyYAML (python3-yaml, which scripts/lib/setup.sh installs).
find_program(BRDF_PYTHON3 python3)
if(BRDF_PYTHON3)
  execute_process(COMMAND ${BRDF_PYTHON3} -c "import yaml" RESULT_VARIABLE no_yaml
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(BRDF_PYTHON3 AND no_yaml EQUAL 0)
  set(check_core ${BRDF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_core.py)
  add_test(NAME rtl_core_file
    COMMAND ${check_core} ${BRDF_RTL_DIR}/brdf_block.core ${BRDF_RTL_DIR}/brdf_block.f
            ${CMAKE_SOURCE_DIR})
  file(READ ${BRDF_RTL_DIR}/brdf_block.core core_text)
  string(REPLACE "      - brdf_clamp.v\n" "" core_text "${core_text}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/short.core "${core_text}")
  add_test(NAME rtl_core_file_check_bites
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 -DEXPECT_STDERR_LINES=1
            "-DEXPECT_REGEX=short\\.core: verilogSource files differ from .*brdf_block\\.f: not listed there \\[\\], missing here \\[[^]]*brdf_clamp\\.v"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${check_core} ${CMAKE_CURRENT_BINARY_DIR}/short.core ${BRDF_RTL_DIR}/brdf_block.f
            ${CMAKE_SOURCE_DIR} ${BRDF_RTL_DIR})
else()
  message(STATUS "tb/rtl: no python3 with PyYAML: the FuseSoC core's check is left out")
endif()

# The same list compiles under Icarus with the Icarus bench.
if(BRDF_ICARUS)
  find_program(BRDF_IVERILOG iverilog REQUIRED)
  add_test(NAME rtl_file_list_icarus
    COMMAND ${BRDF_IVERILOG} -g2012 -o ${CMAKE_CURRENT_BINARY_DIR}/file_list.vvp
            -Pbrdf_block_tb.PromFile=\"rom/a_coeffs.hex\" -c rtl/brdf_block.f
            tb/icarus/brdf_block_tb.v
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # Without PromFile, elaboration stops, naming it.
  add_test(NAME rtl_icarus_refuses_no_prom_file
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=Unknown module type: ${no_image_regex}"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${BRDF_IVERILOG} -g2012 -o ${CMAKE_CURRENT_BINARY_DIR}/no_prom_file.vvp
            -c rtl/brdf_block.f tb/icarus/brdf_block_tb.v
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # The segmented quadratic's list under Icarus: icarus_seg_matches_golden_*
  # (tb/icarus) runs it; without PromFile, or with another Config, elaboration
  # stops, naming the fault.
  if(NOT BRDF_SANITIZE)
    foreach(bad "no_prom_file;;${seg_no_image_regex}"
                "other_config;-Pbrdf_seg.PromFile=\"rom/seg/seg8.hex\" -Pbrdf_seg.Config=\"seg4\";${seg_config_regex}")
      brdf_refusal_case("${bad}")
      add_test(NAME rtl_seg_icarus_refuses_${name}
        COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=Unknown module type: ${regex}"
                -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
                ${BRDF_IVERILOG} -g2012 -s brdf_seg ${args}
                -o ${CMAKE_CURRENT_BINARY_DIR}/seg_${name}.vvp -c rtl/brdf_seg.f
        WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    endforeach()
  endif()
  # The pow unit's list under Icarus: icarus_pow_matches_golden_<id>
  # (tb/icarus), which runs it against the golden model.
  # The stream wrapper's list compiles with a small bench, which runs a
  # random source and sink against a bare brdf_block, every k and OutReg
  # (rtl_stream_icarus_k<K>, rtl_stream_icarus_out_reg_k<K>).
  find_program(BRDF_VVP vvp REQUIRED)
  foreach(k 0 1 2 3)
    set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
    if(k EQUAL 0)
      set(image ${BRDF_PROM_HEX})
    endif()
    foreach(out_reg 0 1)
      set(name rtl_stream_icarus_k${k})
      if(out_reg)
        set(name rtl_stream_icarus_out_reg_k${k})
      endif()
      set(vvp ${CMAKE_CURRENT_BINARY_DIR}/${name}.vvp)
      add_test(NAME ${name}
        COMMAND sh -c "\"$0\" -g2012 -Pbrdf_stream_tb.Squarings=${k} -Pbrdf_stream_tb.OutReg=${out_reg} '-Pbrdf_stream_tb.PromFile=\"${image}\"' -o \"$1\" -c rtl/brdf_stream.f tb/rtl/brdf_stream_tb.v && \"$2\" -n \"$1\""
                ${BRDF_IVERILOG} ${vvp} ${BRDF_VVP}
        WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(${name} PROPERTIES
        PASS_REGULAR_EXPRESSION "^PASS " FAIL_REGULAR_EXPRESSION "FAIL")
    endforeach()
  endforeach()

  # Icarus and Verilator on the same stream stimulus: the lockstep's random
  # source and sink recorded edge by edge, replayed through Icarus, every
  # output bit of every edge compared (tb/icarus/run_icarus.cmake, UNIT=stream).
  set(stream_replay -DUNIT=stream -DFILE_LIST=${BRDF_DATAPATH_stream_FILE_LIST}
      -DLOCKSTEP=$<TARGET_FILE:brdf-lockstep>
      -DIVERILOG=${BRDF_IVERILOG} -DVVP=${BRDF_VVP})
  foreach(k 0 1 2 3)
    set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
    if(k EQUAL 0)
      set(image ${BRDF_PROM_HEX})
    endif()
    add_test(NAME rtl_stream_icarus_matches_verilator_k${k}
      COMMAND ${CMAKE_COMMAND} ${stream_replay} -DSQUARINGS=${k} -DPROM=${image} -DSEED=${k}
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/stream_replay_k${k}
              -P ${CMAKE_SOURCE_DIR}/tb/icarus/run_icarus.cmake)
    # The registered source port (OutReg = 1) on both sides.
    add_test(NAME rtl_stream_icarus_matches_verilator_out_reg_k${k}
      COMMAND ${CMAKE_COMMAND} ${stream_replay} -DSQUARINGS=${k} -DPROM=${image} -DSEED=${k}
              -DOUT_REG=1 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/stream_replay_out_reg_k${k}
              -P ${CMAKE_SOURCE_DIR}/tb/icarus/run_icarus.cmake)
  endforeach()
  # The comparison bites: bit 13 of a(1) (a + 1/2) flipped in Icarus' image alone.
  add_test(NAME rtl_stream_icarus_compare_bites
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=edge [0-9]+: Icarus '[01] [01] [01] [0-9a-f]+', Verilator '[01] [01] [01] [0-9a-f]+'"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} ${stream_replay} -DSQUARINGS=0 -DPROM=${BRDF_PROM_HEX}
            -DPROM_FAULT=1:13 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/stream_replay_fault
            -P ${CMAKE_SOURCE_DIR}/tb/icarus/run_icarus.cmake)
  # And the wrong OutReg: Icarus' wrapper falls through (OutReg = 0) where
  # the recording's has the output register. The first difference is edge 4,
  # out of reset with nothing valid: the fall-through port shows the block's
  # output as it comes (10000, a bubble's), the output register still its
  # reset word.
  add_test(NAME rtl_stream_icarus_compare_bites_out_reg
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=edge 4: Icarus '1 0 0 10000', Verilator '1 0 0 00000'"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} ${stream_replay} -DSQUARINGS=0 -DPROM=${BRDF_PROM_HEX}
            -DOUT_REG=1 -DICARUS_OUT_REG=0
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/stream_replay_out_reg_fault
            -P ${CMAKE_SOURCE_DIR}/tb/icarus/run_icarus.cmake)
endif()


if(NOT BRDF_SYNTH)
  return()
endif()
# Generic synthesis with the committed image: the RTL must elaborate and
# pass Yosys' design checks (no combinational loops, no multiple drivers,
# no undriven wires), for every Squarings (rtl_synth_yosys_k<K>).
foreach(k 0 1 2 3)
  set(name rtl_synth_yosys_k${k})
  set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
  if(k EQUAL 0)
    set(name rtl_synth_yosys)
    set(image ${BRDF_PROM_HEX})
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env BRDF_SYNTH=generic BRDF_SQUARINGS=${k} BRDF_PROM_FILE=${image}
            ${BRDF_YOSYS} -q -c ${BRDF_RTL_DIR}/synth.tcl
  )
  set_tests_properties(${name} PROPERTIES COST 4)  # seconds, for the order (tb/CMakeLists.txt)
endforeach()

# Without PromFile, hierarchy stops, naming it: read_verilog elaborates
# brdf_block with its defaults.
list(JOIN BRDF_RTL_SOURCES " " rtl_files)
add_test(NAME rtl_yosys_refuses_no_prom_file
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
          "-DEXPECT_REGEX=ERROR: Module `.${no_image_regex}' referenced in module `.brdf_block'"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${BRDF_YOSYS} -q -p "read_verilog -I${BRDF_RTL_DIR} ${rtl_files}"
          -p "hierarchy -check -top brdf_block")

# The two PROM styles are one circuit, proven by SAT for every Squarings
# (prom_style_equiv.tcl), and the proof fails on a case ROM with one word
# changed: a(1000) of the paper's set, zeroed.
set(equiv ${BRDF_YOSYS} -q -c ${CMAKE_CURRENT_SOURCE_DIR}/prom_style_equiv.tcl)
foreach(k 0 1 2 3)
  add_test(NAME rtl_prom_style_equiv_k${k}
    COMMAND ${CMAKE_COMMAND} -E env BRDF_SQUARINGS=${k} ${equiv})
  set_tests_properties(rtl_prom_style_equiv_k${k} PROPERTIES COST 5)
endforeach()
file(READ ${BRDF_ROM_DIR}/a_coeffs.v rom_text)
string(REGEX REPLACE "(10'h3e8: data_o = 24'h)[0-9a-f]+;" "\\1000000;" bad_rom "${rom_text}")
if(bad_rom STREQUAL rom_text)
  message(FATAL_ERROR "rom/a_coeffs.v: no word at address 10'h3e8 to plant a fault in")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/a_coeffs_bad_word.v "${bad_rom}")
add_test(NAME rtl_prom_style_equiv_bites
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=proof did fail"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${CMAKE_COMMAND} -E env BRDF_ROM_V=${CMAKE_CURRENT_BINARY_DIR}/a_coeffs_bad_word.v ${equiv})
set_tests_properties(rtl_prom_style_equiv_bites PROPERTIES COST 5)

# The segmented quadratic under Yosys: elaborated with its image and Config
# seg8 it passes hierarchy -check (rtl_seg_yosys_elaborates); without
# PromFile, or with another Config (set with chparam on the deferred RTL),
# hierarchy stops, naming the fault.
if(NOT BRDF_SANITIZE)
  get_property(seg_sources GLOBAL PROPERTY BRDF_SEG_RTL_SOURCES)
  list(JOIN seg_sources " " seg_files)
  set(seg_read "read_verilog -defer -I${BRDF_RTL_DIR} ${seg_files}")
  set(seg_hierarchy "hierarchy -check -top brdf_seg")
  add_test(NAME rtl_seg_yosys_elaborates
    COMMAND ${BRDF_YOSYS} -q -p "${seg_read}"
            -p "chparam -set PromFile \"${BRDF_ROM_DIR}/seg/seg8.hex\" -set Config \"seg8\" brdf_seg"
            -p "${seg_hierarchy}")
  add_test(NAME rtl_seg_yosys_refuses_no_prom_file
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=ERROR: Module `.${seg_no_image_regex}' referenced in module `.brdf_seg'"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${BRDF_YOSYS} -q -p "${seg_read}" -p "${seg_hierarchy}")
  add_test(NAME rtl_seg_yosys_refuses_other_config
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=ERROR: Module `.${seg_config_regex}' referenced in module `.brdf_seg'"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${BRDF_YOSYS} -q -p "${seg_read}"
            -p "chparam -set PromFile \"${BRDF_ROM_DIR}/seg/seg8.hex\" -set Config \"seg4\" brdf_seg"
            -p "${seg_hierarchy}")
endif()

# The segmented quadratic's two PROM styles are one circuit too
# (prom_style_equiv.tcl, BRDF_PROM_SET=seg8), and the proof fails on a case
# ROM with one bit changed: bit 17 of C of address 704 (0x2c0).
if(NOT BRDF_SANITIZE)
  add_test(NAME rtl_seg_prom_style_equiv COMMAND ${CMAKE_COMMAND} -E env BRDF_PROM_SET=seg8 ${equiv})
  file(READ ${BRDF_ROM_DIR}/seg/seg8.v seg_rom_text)
  string(REGEX MATCH "10'h2c0: data_o = 54'h([0-9a-f]+);" seg_word "${seg_rom_text}")
  if(NOT seg_word)
    message(FATAL_ERROR "rom/seg/seg8.v: no word at address 10'h2c0 to plant a fault in")
  endif()
  math(EXPR seg_bad "0x${CMAKE_MATCH_1} ^ (1 << 17)" OUTPUT_FORMAT HEXADECIMAL)
  string(REGEX REPLACE "^0x" "" seg_bad "${seg_bad}")
  string(TOLOWER "${seg_bad}" seg_bad)
  string(REPLACE "${seg_word}" "10'h2c0: data_o = 54'h${seg_bad};" seg_bad_rom "${seg_rom_text}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seg8_bad_word.v "${seg_bad_rom}")
  add_test(NAME rtl_seg_prom_style_equiv_bites
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=proof did fail"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${CMAKE_COMMAND} -E env BRDF_PROM_SET=seg8
            BRDF_ROM_V=${CMAKE_CURRENT_BINARY_DIR}/seg8_bad_word.v ${equiv})
  set_tests_properties(rtl_seg_prom_style_equiv rtl_seg_prom_style_equiv_bites PROPERTIES COST 10)
endif()

# The pow unit through synth_ice40 and nextpnr: cost.pnr_pow_up5k (tb/cost),
# the cost sweep's own flow, with check -assert.

# The stream wrapper through synth_ice40 and nextpnr: cost.pnr_stream_up5k
# (tb/cost), the cost sweep's own flow, with check -assert.

