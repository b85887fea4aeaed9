# The block through Verilator: one runtime for the whole build, the
# function that Verilates a configuration, and the block of each Squarings k
# Verilated once, as a library every harness and tool links.

# One Verilator runtime for the whole build (verilated.cpp and the rest,
# compiled once, not once per Verilated executable): every brdf_verilate_block
# target links it instead of compiling its own copy. Its switches are the
# union of what the benches use: FST tracing and DPI, no SystemC, no
# coverage; none of the runtime's headers depends on them.
set(runtime_dir ${VERILATOR_ROOT}/include)
add_library(brdf_verilator_runtime STATIC
  ${runtime_dir}/verilated.cpp
  ${runtime_dir}/verilated_dpi.cpp
  ${runtime_dir}/verilated_fst_c.cpp
  ${runtime_dir}/verilated_threads.cpp
)
# System headers: their warnings under -Wall -Wextra are not ours to fix.
target_include_directories(brdf_verilator_runtime SYSTEM PUBLIC ${runtime_dir} ${runtime_dir}/vltstd)
target_compile_definitions(brdf_verilator_runtime PRIVATE
  VM_COVERAGE=0 VM_SC=0 VM_TRACE=1 VM_TRACE_VCD=0 VM_TRACE_FST=1)
target_compile_options(brdf_verilator_runtime PRIVATE -Wno-unused-parameter)
target_link_libraries(brdf_verilator_runtime PUBLIC Threads::Threads z)
if(BRDF_SANITIZE)
  # The sanitizers check the project's own C++. Verilator's runtime is not
  # ours (its FST tracing, gtkwave's fstapi.c, breaks UBSan's rules anyway),
  # and instrumented it took a tenth of the sanitized tree's compile time:
  # it is compiled plain, and our code that calls it stays instrumented.
  target_compile_options(brdf_verilator_runtime PRIVATE -fno-sanitize=all)
endif()

# Verilator's headers, precompiled once for every model of the build: a
# generated file is a few lines of the design behind them, and parsing them
# took nine tenths of its compile time. Every model is compiled with the
# runtime's switches (brdf_verilate_with_runtime), so that one header fits
# all; of them, only VM_TRACE reaches the headers, and it changes nothing
# they declare.
add_library(brdf_verilated_pch OBJECT verilated_pch.cpp)
target_include_directories(brdf_verilated_pch SYSTEM PRIVATE ${runtime_dir} ${runtime_dir}/vltstd)
target_compile_definitions(brdf_verilated_pch PRIVATE
  VM_COVERAGE=0 VM_SC=0 VM_TRACE=1 VM_TRACE_VCD=0 VM_TRACE_FST=1)
target_precompile_headers(brdf_verilated_pch PRIVATE
  <verilated.h> <verilated_dpi.h> <verilated_fst_c.h>)
if(BRDF_SANITIZE)
  # As the generated code it is included into (below).
  target_compile_options(brdf_verilated_pch PRIVATE -fno-sanitize=all)
endif()

# The driver of every Verilated block (brdf/verilated_block.h): its own
# context, the PROM image named at run time through the RTL's DPI import,
# reset, clock, waveform and planted faults.
add_library(brdf_verilated_block STATIC brdf/verilated_block.cpp)
target_include_directories(brdf_verilated_block PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_verilated_block PUBLIC brdf_verilator_runtime)

set(BRDF_RTL_MUTANTS "" CACHE PATH
    "Directory of Yosys mutant netlists (scripts/mutate); empty: the RTL as it is")
if(BRDF_RTL_MUTANTS)
  add_library(brdf_mutant_select STATIC ${CMAKE_SOURCE_DIR}/tb/mutation/mutant_select.cpp)
  target_link_libraries(brdf_mutant_select PRIVATE brdf_verilator_runtime)
endif()

# brdf_verilate_with_runtime(<target> [TRACE_FST] PREFIX <class> TOP <module>
#                            SOURCES <file>... VERILATOR_ARGS <arg>...)
# What every Verilated model of the build shares (brdf_verilate_block,
# brdf_verilate_pow, brdf_verilate_seg): verilate() at -O3 (-O1
# sanitized), the one runtime in place of the copy verilate() adds, the
# generated C++'s flags, and BRDF_PROM_RUN_TIME_IMAGE: every PROM then
# takes the image its driver names at run time through brdf_prom's DPI
# import (brdf/verilated_block.cpp defines the function), and brdf_block
# needs no PromFile. A user's own Verilator build leaves the macro out, so
# it needs no such function and names its image with PromFile.
function(brdf_verilate_with_runtime target)
  cmake_parse_arguments(ARG "TRACE_FST" "PREFIX;TOP" "SOURCES;VERILATOR_ARGS" ${ARGN})
  set(trace)
  if(ARG_TRACE_FST)
    set(trace TRACE_FST)
  endif()
  # The unit of generated code (below) at -O3. The sanitized build takes
  # -O1: its compile time counts twice in CI, but every check runs it.
  set(opt -O3)
  if(BRDF_SANITIZE)
    set(opt -O1)
  endif()
  verilate(${target} ${trace}
    PREFIX ${ARG_PREFIX}
    TOP_MODULE ${ARG_TOP}
    SOURCES ${ARG_SOURCES}
    INCLUDE_DIRS ${BRDF_RTL_DIR}
    VERILATOR_ARGS -DBRDF_PROM_RUN_TIME_IMAGE ${ARG_VERILATOR_ARGS}
  )
  # The runtime's switches and the one precompiled header (above).
  set_target_properties(${target} PROPERTIES VERILATOR_TRACE ON VERILATOR_TRACE_FST ON)
  target_precompile_headers(${target} REUSE_FROM brdf_verilated_pch)
  # The one runtime of the build in place of the copy verilate() adds.
  get_target_property(target_sources ${target} SOURCES)
  list(FILTER target_sources EXCLUDE REGEX "^${VERILATOR_ROOT}/include/verilated[a-z_]*\\.cpp$")
  set_property(TARGET ${target} PROPERTY SOURCES ${target_sources})
  target_link_libraries(${target} PUBLIC brdf_verilated_block brdf_verilator_runtime)
  # The generated files of a model compiled as one translation unit, as
  # Verilator's own makefile does without parallel builds (its __ALL.cpp):
  # a dozen files of a few lines each cost a compiler start each. They stay
  # sources of the target, so that Verilator runs before the unit compiles.
  set(generated ${target_sources})
  list(FILTER generated INCLUDE REGEX "/${ARG_PREFIX}\\.dir/[^/]*\\.cpp$")
  set(unit_text "// Generated by model/verilated/CMakeLists.txt: ${ARG_PREFIX}'s C++ in one unit.\n")
  foreach(src IN LISTS generated)
    string(APPEND unit_text "#include \"${src}\"\n")
  endforeach()
  # Named after the target: targets of one folder may share a prefix (the
  # cost sweep's Vbrdf_block of every configuration), and one unit file for
  # them all would compile one configuration's model into every target.
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/${target}_${ARG_PREFIX}__ALL.cpp)
  file(CONFIGURE OUTPUT ${unit} CONTENT "${unit_text}" @ONLY)
  set_source_files_properties(${generated} PROPERTIES HEADER_FILE_ONLY ON)
  target_sources(${target} PRIVATE ${unit})
  set(unit_options)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # Verilator 5.006 writes ~ on 1-bit values held in bools; clang warns.
    list(APPEND unit_options -Wno-bool-operation)
  endif()
  if(BRDF_SANITIZE)
    # The C++ Verilator generates from the RTL is not the project's C++
    # either (its trace code reads 64-bit values from 32-bit slots, which
    # UBSan rejects): compiled plain, as the runtime. The driver and the
    # harnesses around it stay instrumented.
    list(APPEND unit_options -fno-sanitize=all)
  endif()
  set_property(SOURCE ${unit} APPEND PROPERTY COMPILE_OPTIONS ${opt} ${unit_options})
endfunction()

# brdf_verilate_block(<target>
#                     [PREFIX <class>]            default Vbrdf_block
#                     [TOP <module>]              default brdf_block; another
#                                                 top instantiates it (SOURCES)
#                     [SQUARINGS <k>]             the Squarings parameter, default 0
#                     [PIPELINE <p>]              the Pipeline parameter, default 0
#                     [TRACE_FST]
#                     [SOURCES <file>...]         extra .v/.vlt files
#                     [VERILATOR_ARGS <arg>...])
#
# Adds the Verilated brdf_block (--cc, C++ compiled with -O3) to <target>,
# with no PromFile: the driver (brdf_verilated_block, linked here) names the
# image at run time, and the RTL reads it at its first evaluation
# (BRDF_PROM_RUN_TIME_IMAGE, above).
function(brdf_verilate_block target)
  cmake_parse_arguments(ARG "TRACE_FST" "PREFIX;TOP;SQUARINGS;PIPELINE" "SOURCES;VERILATOR_ARGS"
                        ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "brdf_verilate_block: unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_PREFIX)
    set(ARG_PREFIX Vbrdf_block)
  endif()
  if(NOT ARG_TOP)
    set(ARG_TOP brdf_block)
  endif()
  if(NOT ARG_SQUARINGS)
    set(ARG_SQUARINGS 0)
  endif()
  if(NOT ARG_SQUARINGS MATCHES "^[0-3]$")
    message(FATAL_ERROR "brdf_verilate_block: SQUARINGS: expected 0..3, got ${ARG_SQUARINGS}")
  endif()
  set(squarings_arg)
  if(ARG_SQUARINGS GREATER 0)
    # Only then: a block without squarings is Verilated exactly as before.
    set(squarings_arg -GSquarings=${ARG_SQUARINGS})
  endif()
  if(ARG_PIPELINE)
    if(NOT ARG_PIPELINE STREQUAL "1")
      message(FATAL_ERROR "brdf_verilate_block: PIPELINE: expected 0 or 1, got ${ARG_PIPELINE}")
    endif()
    list(APPEND squarings_arg -GPipeline=1)
  endif()
  set(trace)
  if(ARG_TRACE_FST)
    set(trace TRACE_FST)
  endif()
  get_property(sources GLOBAL PROPERTY BRDF_RTL_SOURCES)
  # The mutation run (scripts/mutate, docs/mutation.md) builds the shared
  # blocks (brdf_rtl_k<K>, brdf_rtl_p1_k<K>) and the exhaustive run's lanes
  # of the "file" PROM (brdf_lanes_k<K>, brdf_lanes_p1_k<K>) with Yosys
  # netlists of mutants in place of the RTL, for the configurations it has
  # netlists of (brdf_block[_p1]_k<K>.v); BRDF_MUTANT selects a mutant at
  # run time (0: none).
  set(config k${ARG_SQUARINGS})
  if(ARG_PIPELINE)
    set(config p1_${config})
  endif()
  set(mutant_netlist ${BRDF_RTL_MUTANTS}/brdf_block_${config}.v)
  if(BRDF_RTL_MUTANTS AND EXISTS ${mutant_netlist} AND target MATCHES "^brdf_(rtl|lanes)_${config}$")
    set(sources ${mutant_netlist} ${BRDF_RTL_MUTANTS}/brdf_block_mutants_${config}.v)
    # The registers range_plant.vlt names are flattened away.
    list(FILTER ARG_SOURCES EXCLUDE REGEX "\\.vlt$")
    list(APPEND ARG_VERILATOR_ARGS -Wno-fatal -Wno-lint -Wno-style)
    target_compile_definitions(${target} PUBLIC BRDF_RTL_MUTANTS)
    target_link_libraries(${target} PUBLIC brdf_mutant_select)
  endif()
  brdf_verilate_with_runtime(${target} ${trace} PREFIX ${ARG_PREFIX} TOP ${ARG_TOP}
    SOURCES ${ARG_SOURCES} ${sources}
    VERILATOR_ARGS -I${BRDF_RTL_DIR} ${squarings_arg} ${ARG_VERILATOR_ARGS})
endfunction()

# brdf_verilate_each_k(<library stem> <class> [PIPELINED] [ARGS of brdf_verilate_block]):
# one library <stem>_k<K> for each Squarings k, its class <class> for k = 0
# and <class>_k<K> else; with PIPELINED also the same with Pipeline = 1
# (docs/pipeline.md): <stem>_p1_k<K>, classes <class>_p1 and <class>_p1_k<K>.
function(brdf_verilate_each_k stem class)
  set(pipelines 0)
  if(ARGV2 STREQUAL "PIPELINED")
    set(pipelines 0 1)
    list(REMOVE_AT ARGN 0)
  endif()
  foreach(p ${pipelines})
    foreach(k 0 1 2 3)
      set(lib ${stem}_k${k})
      set(prefix ${class})
      if(p EQUAL 1)
        set(lib ${stem}_p1_k${k})
        set(prefix ${class}_p1)
      endif()
      if(k GREATER 0)
        set(prefix ${prefix}_k${k})
      endif()
      add_library(${lib} STATIC)
      brdf_verilate_block(${lib} PREFIX ${prefix} SQUARINGS ${k} PIPELINE ${p} ${ARGN})
    endforeach()
  endforeach()
endfunction()

# The block of each Squarings k Verilated once, as a library, for every bench
# and tool that drives it (lockstep, exhaustive, stability, vectors, figures,
# render): class Vbrdf_block for k = 0, Vbrdf_block_k<K> else, and the
# pipelined block's Vbrdf_block_p1[_k<K>] (brdf_rtl_p1_k<K>). FST tracing,
# and public the registers brdf-stability plants values into.
brdf_verilate_each_k(brdf_rtl Vbrdf_block PIPELINED TRACE_FST
  SOURCES ${CMAKE_SOURCE_DIR}/tb/stability/range_plant.vlt)

# The stream wrapper (rtl/brdf_stream.v) around the block, for each k:
# class Vbrdf_stream for k = 0, Vbrdf_stream_k<K> else, without tracing
# (brdf-lockstep --stream drives them); and the same with its registered
# source port, OutReg = 1 (--stream --out-reg 1).
brdf_verilate_each_k(brdf_stream_rtl Vbrdf_stream TOP brdf_stream
  SOURCES ${BRDF_RTL_DIR}/brdf_stream.v)
brdf_verilate_each_k(brdf_stream_out_reg_rtl Vbrdf_stream_out_reg TOP brdf_stream
  SOURCES ${BRDF_RTL_DIR}/brdf_stream.v VERILATOR_ARGS -GOutReg=1)

# brdf_verilate_pow(<target> [CONFIG <id>]
#                   [PREFIX <class>]            default Vbrdf_pow_<id>
#                   [TOP <module>]              default brdf_pow; another top
#                                               instantiates it (SOURCES)
#                   [TRACE_FST]
#                   [SOURCES <file>...]         extra .v files
#                   [VERILATOR_ARGS <arg>...])
#
# Adds the Verilated log2/exp2 pow unit (rtl/brdf_pow.f, docs/pow.md) of
# configuration <id> of model/golden/brdf/pow_unit.h to <target>, its
# precision parameters from rom/pow/<id>.json (brdf_pow_parameters), with
# no table files: the driver names them at run time through brdf_prom's
# DPI import, one per ROM (brdf/verilated_pow.h). Without CONFIG, TOP and
# PREFIX are required and the top sets the parameters of its units.
function(brdf_verilate_pow target)
  cmake_parse_arguments(ARG "TRACE_FST" "CONFIG;PREFIX;TOP" "SOURCES;VERILATOR_ARGS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "brdf_verilate_pow: unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  set(params)
  if(DEFINED ARG_CONFIG)
    get_property(configs GLOBAL PROPERTY BRDF_POW_CONFIGS)
    if(NOT ARG_CONFIG IN_LIST configs)
      message(FATAL_ERROR "brdf_verilate_pow: CONFIG: expected one of ${configs}, got '${ARG_CONFIG}'")
    endif()
    brdf_pow_parameters(${ARG_CONFIG} params)
  elseif(NOT ARG_PREFIX OR NOT ARG_TOP)
    message(FATAL_ERROR "brdf_verilate_pow: without CONFIG, expected PREFIX and TOP")
  endif()
  if(NOT ARG_PREFIX)
    set(ARG_PREFIX Vbrdf_pow_${ARG_CONFIG})
  endif()
  if(NOT ARG_TOP)
    set(ARG_TOP brdf_pow)
  endif()
  set(trace)
  if(ARG_TRACE_FST)
    set(trace TRACE_FST)
  endif()
  get_property(sources GLOBAL PROPERTY BRDF_POW_RTL_SOURCES)
  brdf_verilate_with_runtime(${target} ${trace} PREFIX ${ARG_PREFIX} TOP ${ARG_TOP}
    SOURCES ${ARG_SOURCES} ${sources}
    VERILATOR_ARGS -I${BRDF_RTL_DIR} ${params} ${ARG_VERILATOR_ARGS})
endfunction()

# brdf_arg_defaults(<NAME> <value> ...): in a function that parsed its
# arguments with the prefix ARG, ARG_<NAME> = <value> for each not given.
macro(brdf_arg_defaults)
  set(_brdf_pairs ${ARGN})
  while(_brdf_pairs)
    list(POP_FRONT _brdf_pairs _brdf_name _brdf_value)
    if(NOT ARG_${_brdf_name})
      set(ARG_${_brdf_name} ${_brdf_value})
    endif()
  endwhile()
endmacro()

# brdf_verilate_seg(<target>
#                   [PREFIX <class>]            default Vbrdf_seg
#                   [TOP <module>]              default brdf_seg; another top
#                                               instantiates it (SOURCES)
#                   [PROM_STYLE file|case]      default file; case adds the
#                                               case ROM rom/seg/seg8.v
#                   [TRACE_FST]
#                   [SOURCES <file>...]         extra .v files
#                   [VERILATOR_ARGS <arg>...])
#
# Adds the Verilated segmented quadratic (rtl/brdf_seg.f, docs/seg.md,
# configuration seg8 of model/golden/brdf/seg_unit.h) to <target>, with no
# PromFile: as brdf_block's, the driver (brdf/verilated_block.h: one
# VerilatedBlock<class>, the ports are the block's) names the image at run
# time through brdf_prom's DPI import, e.g. PromImage::of_file of the checked
# rom/seg/seg8.hex (brdf::seg::load_checked_seg_table), or of_text of a
# planted fault's words.
function(brdf_verilate_seg target)
  # TRACE_FST, the one flag, is passed on as it came.
  cmake_parse_arguments(ARG "" "PREFIX;TOP;PROM_STYLE" "SOURCES;VERILATOR_ARGS" ${ARGN})
  set(trace ${ARG_UNPARSED_ARGUMENTS})
  if(trace AND NOT trace STREQUAL "TRACE_FST")
    message(FATAL_ERROR "brdf_verilate_seg: unexpected arguments: ${trace}")
  endif()
  brdf_arg_defaults(PREFIX Vbrdf_seg TOP brdf_seg PROM_STYLE file)
  set(style_args)
  if(ARG_PROM_STYLE STREQUAL "case")
    get_property(case_rom GLOBAL PROPERTY BRDF_SEG_CASE_ROM)
    list(APPEND ARG_SOURCES ${case_rom})
    set(style_args -GPromStyle=\"case\")
  elseif(NOT ARG_PROM_STYLE STREQUAL "file")
    message(FATAL_ERROR "brdf_verilate_seg: PROM_STYLE: expected file or case, got '${ARG_PROM_STYLE}'")
  endif()
  get_property(seg_sources GLOBAL PROPERTY BRDF_SEG_RTL_SOURCES)
  brdf_verilate_with_runtime(${target} ${trace} PREFIX ${ARG_PREFIX} TOP ${ARG_TOP}
    SOURCES ${ARG_SOURCES} ${seg_sources}
    VERILATOR_ARGS -I${BRDF_RTL_DIR} ${style_args} ${ARG_VERILATOR_ARGS})
endfunction()

# The segmented quadratic Verilated once, as a library, for every bench that
# drives one unit (the lockstep, the vectors): class Vbrdf_seg, FST tracing.
add_library(brdf_seg_rtl STATIC)
brdf_verilate_seg(brdf_seg_rtl TRACE_FST)
