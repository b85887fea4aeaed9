# The RTL alone: lint and generic synthesis, for every Squarings.
get_property(BRDF_RTL_SOURCES GLOBAL PROPERTY BRDF_RTL_SOURCES)
set(BRDF_PROM_HEX ${BRDF_ROM_DIR}/a_coeffs.hex)

# Lint: every Verilator -Wall warning is an error; no waivers. rtl_lint is
# the paper's block, rtl_lint_k<K> the block with K squaring stages; all
# through the file list, from the repository root, as a user runs it.
set(lint verilator --lint-only -Wall -f rtl/brdf_block.f --top-module brdf_block)
foreach(k 0 1 2 3)
  set(name rtl_lint_k${k})
  set(gen -GSquarings=${k})
  if(k EQUAL 0)
    set(name rtl_lint)
    set(gen)
  endif()
  add_test(NAME ${name} COMMAND ${lint} ${gen} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()

# A Squarings the block does not have leaves the outputs undriven: refused.
add_test(NAME rtl_lint_refuses_k4 COMMAND ${lint} -GSquarings=4 WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(rtl_lint_refuses_k4 PROPERTIES WILL_FAIL TRUE)

# The "case" PROM (rom/a_coeffs*.v, brdf_prom_case) lints clean with the
# block of its Squarings; any other PromStyle than "file" or "case" is
# refused, naming the fault.
foreach(k 0 1 2 3)
  set(rom rom/a_coeffs_k${k}.v)
  if(k EQUAL 0)
    set(rom rom/a_coeffs.v)
  endif()
  add_test(NAME rtl_lint_case_rom_k${k}
    COMMAND ${lint} ${rom} -GSquarings=${k} -GPromStyle=\"case\"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
add_test(NAME rtl_lint_refuses_other_prom_style
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=brdf_prom_style_must_be_file_or_case"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake -- ${lint} -GPromStyle=\"rom\"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The file list names every source once, and the check bites on a list
# without brdf_clamp.v.
set(check_list -DRTL_DIR=${BRDF_RTL_DIR} -DROOT=${CMAKE_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_file_list.cmake)
add_test(NAME rtl_file_list_complete
  COMMAND ${CMAKE_COMMAND} -DFILE_LIST=${BRDF_RTL_DIR}/brdf_block.f ${check_list})
file(STRINGS ${BRDF_RTL_DIR}/brdf_block.f list_lines)
list(FILTER list_lines EXCLUDE REGEX "brdf_clamp\\.v")
list(JOIN list_lines "\n" short_list)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/short_list.f "${short_list}\n")
add_test(NAME rtl_file_list_check_bites
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=short_list\\.f: does not list .*brdf_clamp\\.v"
          -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
          ${CMAKE_COMMAND} -DFILE_LIST=${CMAKE_CURRENT_BINARY_DIR}/short_list.f ${check_list})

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
            -c rtl/brdf_block.f tb/icarus/brdf_block_tb.v
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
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
