# The RTL: its sources, for the Verilated libraries (model/verilated), the
# checks (tb/rtl) and the synthesis targets below.

# brdf_rtl_sources(<list> <var>): <var> = the .v files that the file list
# <list> (from the repository root) names, set here
# and as a global property of that name, so that brdf_verilate_block() sees
# them from any directory (Verilator itself tracks the included
# brdf_format.vh). A change of the list configures anew.
function(brdf_rtl_sources list var)
  set(file_list ${CMAKE_SOURCE_DIR}/${list})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file_list})
  file(STRINGS ${file_list} listed REGEX "^rtl/[A-Za-z0-9_]+\\.v$")
  set(sources)
  foreach(f IN LISTS listed)
    list(APPEND sources ${CMAKE_SOURCE_DIR}/${f})
  endforeach()
  set_property(GLOBAL PROPERTY ${var} ${sources})
  set(${var} ${sources} PARENT_SCOPE)
endfunction()

# One module per file, brdf_block.v the top. The sources are those of the
# file list brdf_block.f, which other flows and simulators read too.
brdf_rtl_sources(${BRDF_DATAPATH_block_FILE_LIST} BRDF_RTL_SOURCES)

set(BRDF_PROM_HEX ${BRDF_ROM_DIR}/a_coeffs.hex)

# The log2/exp2 pow unit (docs/pow.md): its sources from its own list,
# brdf_pow.f, and its configurations from the committed manifests
# rom/pow/<id>.json, which brdf-promgen writes from
# model/golden/brdf/pow_unit.h (ctest checks them fresh): BRDF_POW_CONFIGS
# lists the ids, brdf_pow_parameters(<id> <var>) gives the RTL's parameters.
brdf_rtl_sources(${BRDF_DATAPATH_pow_FILE_LIST} BRDF_POW_RTL_SOURCES)
set(BRDF_POW_DIR ${BRDF_ROM_DIR}/pow)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BRDF_POW_DIR}/configs.txt)
file(STRINGS ${BRDF_POW_DIR}/configs.txt BRDF_POW_CONFIGS REGEX "^[A-Za-z0-9_]+$")
set_property(GLOBAL PROPERTY BRDF_POW_CONFIGS ${BRDF_POW_CONFIGS})
foreach(id IN LISTS BRDF_POW_CONFIGS)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BRDF_POW_DIR}/${id}.json)
endforeach()

# brdf_pow_parameters(<id> <var>): <var> = the -G arguments of configuration
# <id>, from rom/pow/<id>.json (Degree, Log2Index, ...), as a list.
function(brdf_pow_parameters id var)
  set(manifest ${BRDF_ROM_DIR}/pow/${id}.json)
  if(NOT EXISTS ${manifest})
    message(FATAL_ERROR "brdf_pow_parameters: ${manifest}: no such file (scripts/update-generated)")
  endif()
  file(READ ${manifest} text)
  string(JSON count LENGTH "${text}" rtl_parameters)
  math(EXPR last "${count} - 1")
  set(args)
  foreach(i RANGE ${last})
    string(JSON name MEMBER "${text}" rtl_parameters ${i})
    string(JSON value GET "${text}" rtl_parameters ${name})
    list(APPEND args -G${name}=${value})
  endforeach()
  set(${var} ${args} PARENT_SCOPE)
endfunction()

# The segmented quadratic (docs/seg.md): its sources from its own list,
# brdf_seg.f, its one configuration's image and case ROM from rom/seg/.
brdf_rtl_sources(${BRDF_DATAPATH_seg_FILE_LIST} BRDF_SEG_RTL_SOURCES)
set(BRDF_SEG_HEX ${BRDF_ROM_DIR}/seg/seg8.hex)
set(BRDF_SEG_CASE_ROM ${BRDF_ROM_DIR}/seg/seg8.v)
set_property(GLOBAL PROPERTY BRDF_SEG_CASE_ROM ${BRDF_SEG_CASE_ROM})

if(NOT BRDF_SYNTH)
  return()
endif()
find_program(BRDF_YOSYS yosys REQUIRED)

# The resource figures for an iCE40 (not a test): cmake --build <dir> --target rtl_synth_ice40
# (the paper's block), rtl_synth_ice40_k<K> (K squaring stages).
foreach(k 0 1 2 3)
  set(name rtl_synth_ice40_k${k})
  set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
  set(out brdf_block_ice40_k${k})
  set(log synth_ice40_k${k})
  if(k EQUAL 0)
    set(name rtl_synth_ice40)
    set(image ${BRDF_PROM_HEX})
    set(out brdf_block_ice40)
    set(log synth_ice40)
  endif()
  add_custom_target(${name}
    COMMAND ${CMAKE_COMMAND} -E env BRDF_SYNTH=ice40 BRDF_SQUARINGS=${k} BRDF_PROM_FILE=${image}
            BRDF_SYNTH_JSON=${CMAKE_CURRENT_BINARY_DIR}/${out}.json
            ${BRDF_YOSYS} -q -l ${CMAKE_CURRENT_BINARY_DIR}/${log}.log -c ${CMAKE_CURRENT_SOURCE_DIR}/synth.tcl
    COMMAND grep -E "Number of cells|SB_" ${CMAKE_CURRENT_BINARY_DIR}/${log}.log
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    USES_TERMINAL
    VERBATIM
  )
endforeach()
