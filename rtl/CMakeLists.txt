# The RTL: the Verilated block for the testbenches, and the lint and
# synthesis checks.

# One module per file; brdf_block.v is the top.
set(BRDF_RTL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_block.v
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_rg1.v
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_rg2.v
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_prom.v
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_mul1.v
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_add1.v
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_mul2.v
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_add2.v
  ${CMAKE_CURRENT_SOURCE_DIR}/brdf_clamp.v
)
# Global, so that brdf_verilate_block() sees them from any directory
# (Verilator itself tracks the included brdf_format.vh).
set_property(GLOBAL PROPERTY BRDF_RTL_SOURCES ${BRDF_RTL_SOURCES})

set(BRDF_PROM_HEX ${BRDF_ROM_DIR}/a_coeffs.hex)

# brdf_verilate_block(<target>
#                     [PREFIX <class>]            default Vbrdf_block
#                     [PROM_FILE <path> | NO_PROM_FILE]
#                     [TRACE_FST]
#                     [SOURCES <file>...]         extra .v/.vlt files
#                     [VERILATOR_ARGS <arg>...])
#
# Adds the Verilated brdf_block (--cc, C++ compiled with -O3) to <target>.
# PROM_FILE (default: the committed rom/a_coeffs.hex) becomes the PromFile
# parameter, made absolute; NO_PROM_FILE leaves it "" (contents loaded by
# the testbench). Verilator reads the image at run time and reads zeros,
# with only a warning, when it is missing: the testbench should check it
# first with brdf::load_checked_prom(BRDF_VERILATED_PROM_FILE), the path
# baked in, which is defined for <target> ("" with NO_PROM_FILE).
function(brdf_verilate_block target)
  cmake_parse_arguments(ARG "NO_PROM_FILE;TRACE_FST" "PREFIX;PROM_FILE" "SOURCES;VERILATOR_ARGS"
                        ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "brdf_verilate_block: unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_PREFIX)
    set(ARG_PREFIX Vbrdf_block)
  endif()
  if(ARG_NO_PROM_FILE AND ARG_PROM_FILE)
    message(FATAL_ERROR "brdf_verilate_block: PROM_FILE and NO_PROM_FILE exclude each other")
  endif()
  set(prom "")
  if(NOT ARG_NO_PROM_FILE)
    if(ARG_PROM_FILE)
      get_filename_component(prom "${ARG_PROM_FILE}" ABSOLUTE)
    else()
      set(prom "${BRDF_ROM_DIR}/a_coeffs.hex")
    endif()
  endif()
  set(trace)
  if(ARG_TRACE_FST)
    set(trace TRACE_FST)
  endif()
  get_property(sources GLOBAL PROPERTY BRDF_RTL_SOURCES)
  verilate(${target} ${trace}
    PREFIX ${ARG_PREFIX}
    TOP_MODULE brdf_block
    SOURCES ${ARG_SOURCES} ${sources}
    INCLUDE_DIRS ${BRDF_RTL_DIR}
    # Verilator's own -Os would override -O3 given any other way.
    OPT_FAST -O3
    OPT_GLOBAL -O3
    VERILATOR_ARGS -I${BRDF_RTL_DIR} "-GPromFile=\"${prom}\"" ${ARG_VERILATOR_ARGS}
  )
  target_compile_definitions(${target} PRIVATE BRDF_VERILATED_PROM_FILE="${prom}")
  # Verilator's runtime as system code: its warnings under the project's
  # -Wall -Wextra are not ours to fix.
  target_include_directories(${target} SYSTEM PRIVATE ${VERILATOR_ROOT}/include
                             ${VERILATOR_ROOT}/include/vltstd)
  file(GLOB runtime ${VERILATOR_ROOT}/include/*.cpp)
  set_source_files_properties(${runtime} PROPERTIES COMPILE_OPTIONS -Wno-unused-parameter)
  if(BRDF_SANITIZE)
    # Verilator's FST tracing breaks UBSan's rules, and it is not ours to fix:
    # verilated_fst_c.cpp includes gtkwave's fstapi.c (unaligned stores,
    # shifts of negative values), and GCC 12's null check misfires there on
    # the runtime's thread_local context; the generated trace code reads
    # 64-bit values from 32-bit slots. ASan still covers them.
    set_source_files_properties(${VERILATOR_ROOT}/include/verilated_fst_c.cpp PROPERTIES
                                COMPILE_OPTIONS "-Wno-unused-parameter;-fno-sanitize=undefined")
    get_target_property(generated ${target} SOURCES)
    foreach(src IN LISTS generated)
      if(src MATCHES "__Trace")
        set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
      endif()
    endforeach()
  endif()
endfunction()

# Lint: every Verilator -Wall warning is an error; no waivers.
add_test(NAME rtl_lint
  COMMAND verilator --lint-only -Wall -I${BRDF_RTL_DIR} --top-module brdf_block ${BRDF_RTL_SOURCES}
)

# Generic synthesis with the committed image: the RTL must elaborate and
# pass Yosys' design checks (no combinational loops, no multiple drivers,
# no undriven wires).
find_program(BRDF_YOSYS yosys REQUIRED)
add_test(NAME rtl_synth_yosys
  COMMAND ${CMAKE_COMMAND} -E env BRDF_SYNTH=generic BRDF_PROM_FILE=${BRDF_PROM_HEX}
          ${BRDF_YOSYS} -q -c ${CMAKE_CURRENT_SOURCE_DIR}/synth.tcl
)

# The resource figures for an iCE40 (not a test): cmake --build <dir> --target rtl_synth_ice40
add_custom_target(rtl_synth_ice40
  COMMAND ${CMAKE_COMMAND} -E env BRDF_SYNTH=ice40 BRDF_PROM_FILE=${BRDF_PROM_HEX}
          BRDF_SYNTH_JSON=${CMAKE_CURRENT_BINARY_DIR}/brdf_block_ice40.json
          ${BRDF_YOSYS} -q -l ${CMAKE_CURRENT_BINARY_DIR}/synth_ice40.log -c ${CMAKE_CURRENT_SOURCE_DIR}/synth.tcl
  COMMAND grep -E "Number of cells|SB_" ${CMAKE_CURRENT_BINARY_DIR}/synth_ice40.log
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL
  VERBATIM
)
