# brdf-exhaustive: all 2^28 (n, cos) codes through the Verilated RTL against
# the golden datapath, and the tests that show it catches faults.
add_executable(brdf-exhaustive exhaustive.cpp)
target_link_libraries(brdf-exhaustive PRIVATE brdf_io brdf_wave brdf_common)
# The lanes: brdf_lanes.v holds BRDF_EXHAUSTIVE_LANES copies of brdf_block,
# so that one eval() clocks that many vectors (docs/exhaustive.md has the
# measurements that chose 16); the case-ROM block, proven once more after
# Yosys has proven its PROM equal, takes 4, at 15 % more run time
# (docs/exhaustive.md). The sanitized build, which runs a few n only,
# takes 2 lanes and no case ROM: its compile time counts twice in CI, and
# the C++ it checks is the same.
if(BRDF_SANITIZE)
  set(lanes_default 2)
  set(case_lanes_default 0)
else()
  set(lanes_default 16)
  set(case_lanes_default 4)
endif()
set(BRDF_EXHAUSTIVE_LANES ${lanes_default} CACHE STRING "Blocks side by side in brdf-exhaustive's model")
set(BRDF_EXHAUSTIVE_CASE_LANES ${case_lanes_default} CACHE STRING
    "The same for the case-ROM block (--prom-style case); 0: none built")
# The case-ROM block of k = 0 only, by default: Yosys proves each k's case
# ROM equal to its file PROM from any state (rtl_prom_style_equiv_k<K>), and
# the exhaustive run of k = 0 witnesses that proof in simulation. Every k
# costs three more Verilated models (scripts/bench turns them on).
option(BRDF_EXHAUSTIVE_CASE_ALL_K "brdf-exhaustive: the case-ROM lanes of every k, not only k = 0" OFF)
option(BRDF_EXHAUSTIVE_PIPELINED_ALL_K
       "brdf-exhaustive: the pipelined block's lanes of every k, not only k = 0" OFF)
target_compile_definitions(brdf-exhaustive PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}"
                           BRDF_LANES=${BRDF_EXHAUSTIVE_LANES}
                           BRDF_CASE_LANES=${BRDF_EXHAUSTIVE_CASE_LANES}
                           BRDF_CASE_ALL_K=$<BOOL:${BRDF_EXHAUSTIVE_CASE_ALL_K}>
                           BRDF_PIPELINED_ALL_K=$<BOOL:${BRDF_EXHAUSTIVE_PIPELINED_ALL_K}>)
# One Verilated class per Squarings and PROM style, for this tool alone; the
# image's manifest picks the k. --single-block and --trace drive the shared
# single block instead (brdf_rtl_k<K>, with TRACE_FST).
target_link_libraries(brdf-exhaustive PRIVATE brdf_rtl_k0 brdf_rtl_k1 brdf_rtl_k2 brdf_rtl_k3)
set(styles file)
if(BRDF_EXHAUSTIVE_CASE_LANES GREATER 0)
  list(APPEND styles case)
endif()
foreach(k 0 1 2 3)
  set(rom ${BRDF_ROM_DIR}/a_coeffs_k${k}.v)
  if(k EQUAL 0)
    set(rom ${BRDF_ROM_DIR}/a_coeffs.v)
  endif()
  foreach(style IN LISTS styles)
    if(style STREQUAL "case" AND k GREATER 0 AND NOT BRDF_EXHAUSTIVE_CASE_ALL_K)
      continue()
    endif()
    set(lib brdf_lanes_k${k})
    set(extra)
    set(lanes ${BRDF_EXHAUSTIVE_LANES})
    if(style STREQUAL "case")
      set(lib brdf_lanes_case_k${k})
      set(extra ${rom})
      set(lanes ${BRDF_EXHAUSTIVE_CASE_LANES})
    endif()
    add_library(${lib} STATIC)
    brdf_verilate_block(${lib} PREFIX V${lib} TOP brdf_lanes SQUARINGS ${k}
      SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/brdf_lanes.v ${extra}
      VERILATOR_ARGS -I${CMAKE_CURRENT_SOURCE_DIR} -GLanes=${lanes} -GPromStyle=\"${style}\"
                     --x-assign fast --x-initial fast)
    target_link_libraries(brdf-exhaustive PRIVATE ${lib})
  endforeach()
  # The pipelined block's lanes (--pipeline 1, docs/pipeline.md), file PROM:
  # k = 0 by default (about 8 s on two threads, six times the paper's block,
  # 13 s for k = 3), every k with BRDF_EXHAUSTIVE_PIPELINED_ALL_K.
  if(k GREATER 0 AND NOT BRDF_EXHAUSTIVE_PIPELINED_ALL_K)
    continue()
  endif()
  set(lib brdf_lanes_p1_k${k})
  add_library(${lib} STATIC)
  brdf_verilate_block(${lib} PREFIX V${lib} TOP brdf_lanes SQUARINGS ${k} PIPELINE 1
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/brdf_lanes.v
    VERILATOR_ARGS -I${CMAKE_CURRENT_SOURCE_DIR} -GLanes=${BRDF_EXHAUSTIVE_LANES}
                   --x-assign fast --x-initial fast
                   # Every module inlined: Verilator 5.006 leaks the name of a block
                   # it keeps as a class of its own (LeakSanitizer).
                   --inline-mult 0)
  target_link_libraries(brdf-exhaustive PRIVATE ${lib})
endforeach()

set(expect ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake)
set(bad_dir ${CMAKE_CURRENT_BINARY_DIR}/bad_images)

# Every code, 2^10 x 2^18 = 268435456 vectors, of every k: a second or two
# each on two threads, on the lanes (exhaustive_all_codes is k = 0,
# exhaustive_all_codes_k<K> the block with K squaring stages; scripts/mutate
# runs them by name). Under the sanitizers (ten times slower) the runs take
# the n at the edge of the range (996..1000 and three out-of-range ones)
# instead of every n: ASan and UBSan see the same code paths, and the plain
# build keeps the proof. The SystemC model's proof (sc_exhaustive_k<K>,
# below), whose datatypes run about 100 times slower under them, takes the
# same n (sc_n_args, its own options).
if(BRDF_SANITIZE)
  set(all_n_args --n-range 996:1003)
  set(sc_n_args --n-lo 996 --n-hi 1003)
  set(all_n_regex "2097152 vectors \\(n 996\\.\\.1003 x")
else()
  set(all_n_args)
  set(sc_n_args)
  set(all_n_regex "268435456 vectors \\(n 0\\.\\.1023 x")
endif()
foreach(k 0 1 2 3)
  set(name exhaustive_all_codes_k${k})
  set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
  set(table "prom_table_squarings\\(\\)")
  if(k EQUAL 0)
    set(name exhaustive_all_codes)
    set(image ${BRDF_ROM_DIR}/a_coeffs.hex)
    set(table "prom_table\\(\\)")
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=${k} squarings, equal to ${table};RTL: ${BRDF_EXHAUSTIVE_LANES} lanes of brdf_block, file PROM;: ${all_n_regex} 262144 cos codes\\), all equal"
            -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --threads 2 ${all_n_args} --prom ${image}
  )
  set_tests_properties(${name} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE COST 3)
  # The same proof of the pipelined block (docs/pipeline.md): k = 0, every
  # k with BRDF_EXHAUSTIVE_PIPELINED_ALL_K.
  if(k EQUAL 0 OR BRDF_EXHAUSTIVE_PIPELINED_ALL_K)
    add_test(NAME exhaustive_all_codes_p1_k${k}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
              "-DEXPECT_REGEX=${k} squarings, equal to ${table};RTL: ${BRDF_EXHAUSTIVE_LANES} lanes of brdf_block Pipeline = 1, file PROM;: ${all_n_regex} 262144 cos codes\\), all equal"
              -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --threads 2 ${all_n_args}
              --prom ${image} --pipeline 1
    )
    set_tests_properties(exhaustive_all_codes_p1_k${k} PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE COST 12)
  endif()
  # The same proof of the block with the case ROM (rom/a_coeffs*.v).
  if(BRDF_EXHAUSTIVE_CASE_LANES GREATER 0 AND (k EQUAL 0 OR BRDF_EXHAUSTIVE_CASE_ALL_K))
    add_test(NAME exhaustive_case_rom_k${k}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
              "-DEXPECT_REGEX=${k} squarings, equal to ${table};RTL: ${BRDF_EXHAUSTIVE_CASE_LANES} lanes of brdf_block, case PROM;: ${all_n_regex} 262144 cos codes\\), all equal"
              -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --threads 2 ${all_n_args}
              --prom ${image} --prom-style case
    )
    set_tests_properties(exhaustive_case_rom_k${k} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE COST 3)
  endif()
endforeach()
# --all-k: the four committed images in one run, each k's figures and the
# sums (here over four n, for the format; scripts/bench runs every code).
add_test(NAME exhaustive_all_k
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=0 squarings(.|\n)*1 squarings(.|\n)*2 squarings(.|\n)*3 squarings(.|\n)*: all k = 0\\.\\.3: RTL \\+ golden [0-9.]+ s, golden alone [0-9.]+ s; RTL run / golden = [0-9.]+"
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --all-k --n-range 1000:1003
)
add_test(NAME exhaustive_all_k_refuses_prom
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--all-k runs the committed images; drop --prom"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --all-k --prom ${BRDF_ROM_DIR}/a_coeffs.hex
)

# A fault planted in one lane's PROM copy alone is caught in that lane: the
# first, a middle and the last. Every lane reads every n, and takes every
# kLanes-th cos code, so a bit that moves the result enough (bit 6 of
# a(517): about 1/4 LSB of spec over most codes above 0.99) shows in each.
math(EXPR last_lane "${BRDF_EXHAUSTIVE_LANES} - 1")
math(EXPR mid_lane "${BRDF_EXHAUSTIVE_LANES} / 2 - 1")
set(fault_lanes 0 ${mid_lane} ${last_lane})
list(REMOVE_DUPLICATES fault_lanes)  # the sanitized build's 2 lanes
foreach(lane IN LISTS fault_lanes)
  add_test(NAME exhaustive_catches_prom_fault_lane_${lane}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=mismatch at n=517 cos=0x[0-9a-f]+ in lane ${lane} "
            -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 500:540 --fault-prom 517:6
            --fault-lane ${lane}
  )
endforeach()
if(BRDF_EXHAUSTIVE_CASE_LANES GREATER 0)
  # The case ROM has its words built in: no copy to corrupt.
  add_test(NAME exhaustive_case_rom_refuses_fault
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--fault-prom: this model's PROMs have their words built in"
            -DEXPECT_STDERR_LINES=1
            -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 0:0 --fault-prom 1:0
            --prom-style case
  )
endif()
if(BRDF_EXHAUSTIVE_CASE_LANES GREATER 0 AND NOT BRDF_EXHAUSTIVE_CASE_ALL_K)
  add_test(NAME exhaustive_case_rom_refuses_other_k
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--prom-style case: this build has the case-ROM lanes of k = 0 only"
            -DEXPECT_STDERR_LINES=1
            -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 0:0 --prom-style case
            --prom ${BRDF_ROM_DIR}/a_coeffs_k1.hex
  )
endif()
add_test(NAME exhaustive_single_block_refuses_case
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--prom-style case: runs on the lanes"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --single-block --prom-style case
)

# The SystemC model's datapath against the golden one at every code of
# every k (BrdfBlock::evaluate: the parts' own arithmetic, no kernel).
add_executable(brdf-sc-exhaustive sc_exhaustive.cpp)
target_compile_definitions(brdf-sc-exhaustive PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}")
target_link_libraries(brdf-sc-exhaustive PRIVATE brdf_sc brdf_io brdf_common)
foreach(k 0 1 2 3)
  if(k EQUAL 0)
    set(image ${BRDF_ROM_DIR}/a_coeffs.hex)
  else()
    set(image ${BRDF_ROM_DIR}/a_coeffs_k${k}.hex)
  endif()
  add_test(NAME sc_exhaustive_k${k}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=k=${k} [^ ]+: ${all_n_regex} 262144 cos codes\\), all equal"
            -P ${expect} -- $<TARGET_FILE:brdf-sc-exhaustive> --threads 2 ${sc_n_args} ${image}
  )
  set_tests_properties(sc_exhaustive_k${k} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endforeach()
# The pipelined block's own parts (--pipeline 1), sized as sc_exhaustive_k0:
# every code of the k = 0 image, which holds the whole quadratic path. Its
# squaring stages equal the paper's squarers at every y, j and stage (a
# unit test, sc_model.the pipelined squaring stage ...), which
# sc_exhaustive_k1..k3 prove. Its parts take about four times as long as
# the paper's: about 5 s on two threads.
add_test(NAME sc_exhaustive_p1_k0
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=k=0 pipeline=1 [^ ]+: ${all_n_regex} 262144 cos codes\\), all equal"
          -P ${expect} -- $<TARGET_FILE:brdf-sc-exhaustive> --threads 2 --pipeline 1 ${sc_n_args}
          ${BRDF_ROM_DIR}/a_coeffs.hex
)
set_tests_properties(sc_exhaustive_p1_k0 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
# The segmented quadratic (--seg, docs/seg.md): BrdfSeg's parts against
# seg::seg_unit at every code of rom/seg's image (about 7 s on two
# threads, the golden side's loop half of it); the LSB of C (2^-18) of set
# 87's segment 2 (n = 480..511) flipped in the SystemC model's copy alone
# is caught, at n = 480.
add_test(NAME sc_exhaustive_seg
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=seg=seg8 [^ ]+seg8\\.hex: ${all_n_regex} 262144 cos codes\\), all equal"
          -P ${expect} -- $<TARGET_FILE:brdf-sc-exhaustive> --threads 2 --seg ${sc_n_args}
)
set_tests_properties(sc_exhaustive_seg PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE COST 4)
add_test(NAME sc_exhaustive_seg_catches_prom_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 -DEXPECT_STDERR_LINES=1
          "-DEXPECT_REGEX=seg8\\.hex: mismatch at seg=seg8 n=480 cos=0x[0-9a-f]+: systemc spec=0x[0-9a-f]+ range_err=0, golden"
          -P ${expect} -- $<TARGET_FILE:brdf-sc-exhaustive> --seg --n-lo 480 --n-hi 520
          --fault-prom 698:0
)
add_test(NAME sc_exhaustive_seg_bad_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 -DEXPECT_STDERR_LINES=1
          "-DEXPECT_REGEX=--fault-prom 698:54: expected ADDR:BIT, ADDR 0\\.\\.1023, BIT 0\\.\\.53"
          -P ${expect} -- $<TARGET_FILE:brdf-sc-exhaustive> --seg --fault-prom 698:54
)
add_test(NAME sc_exhaustive_bad_pipeline
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_REGEX=--pipeline: Value 2 not in range 0 to 1"
          -DEXPECT_STDERR_LINES=1
          -P ${expect} -- $<TARGET_FILE:brdf-sc-exhaustive> --pipeline 2
)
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
# the message names that n: on the single block, which sees every code of
# n = 517 (a lane sees every kLanes-th, too few for this LSB of a(517),
# which moves spec by 1/100 LSB at the codes where it is not 0).
add_test(NAME exhaustive_catches_prom_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=RTL: one brdf_block, file PROM;mismatch at n=517 "
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 500:540 --fault-prom 517:0
          --single-block
)
# Address 1023 stands for n = 1023 (out of range, reads a(1000)).
add_test(NAME exhaustive_catches_prom_fault_out_of_range
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_REGEX=mismatch at n=1023 .*range_err=1"
          -P ${expect} -- $<TARGET_FILE:brdf-exhaustive> --n-range 1020:1023 --fault-prom 1023:23
)

# Bad images: written by make_bad_images.cmake from the committed one, each
# with a manifest whose SHA-256 matches, so that the intended check fires.
add_test(NAME exhaustive_bad_images_setup
  COMMAND ${CMAKE_COMMAND} -DSRC=${BRDF_ROM_DIR}/a_coeffs.hex -DOUT_DIR=${bad_dir} -DDIGIT=8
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

# The log2/exp2 pow unit (docs/pow.md): brdf-pow-exhaustive drives one
# Verilated model that holds BRDF_POW_LANES copies of brdf_pow for each
# configuration of rom/pow/configs.txt (brdf_pow_lanes.v, written here from
# the manifests): one eval() clocks every configuration's lanes, and one
# class of all three compiles in about the time of one configuration's
# alone. 2 lanes: the compile time grows with the lanes (Verilator writes
# each instance's code) and the run time hardly falls beyond 2
# (docs/pow.md has the measurements). Not in the sanitized build:
# its compile time counts twice in CI, and the pow unit's golden model,
# the C++ that matters, is checked there by golden_tests.
if(BRDF_SANITIZE)
  return()
endif()
get_property(pow_configs GLOBAL PROPERTY BRDF_POW_CONFIGS)
set(BRDF_POW_LANES 2 CACHE STRING
    "Pow units of each configuration side by side in brdf-pow-exhaustive's model")
set(pow_units)
set(pow_models)
set(pow_index 0)
# The mutation run (scripts/mutate, docs/mutation.md) gives the units of a
# configuration it has a Yosys mutant netlist of (tb/mutation/rtl_mutants.sh,
# brdf_pow_<id>.v) that netlist in place of brdf_pow: its tables are built
# in, BRDF_MUTANT picks the mutant at run time (0: none), and the other
# configurations stay the RTL.
# brdf_lanes_unit(<var> <module> <parameters> <instance> <index>): appends
# to <var> one unit of a lanes model, lane l at port index
# <index> * Lanes + l (<index> may be an expression).
function(brdf_lanes_unit var module params instance index)
  set(u "${index} * Lanes + l")
  set(${var} "${${var}}    ${module} #(${params}) ${instance} (
      .clk_i (clk_i), .rst_ni (rst_ni), .in_valid_i (in_valid_i[${u}]),
      .n_i (n_i[${u}]), .cos_i (cos_i[${u}]),
      .out_valid_o (out_valid_o[${u}]), .spec_o (spec_o[${u}]),
      .range_err_o (range_err_o[${u}]));
" PARENT_SCOPE)
endfunction()
# brdf_lanes_module(<file> <module> <comment> <parameters> <units> <units text>):
# writes a lanes model: <module> with the parameter Lanes, <parameters>
# (lines of further parameters, or ""), UNITS = <units> and the ports of
# lanes_ports.vh, its body the units of <units text> in each lane g_lane[l].
function(brdf_lanes_module file module comment params units body)
  file(CONFIGURE OUTPUT ${file} CONTENT "${comment}
`default_nettype none
`include \"brdf_format.vh\"

module ${module} #(
  parameter integer Lanes = 4,
${params}  localparam integer UNITS = ${units}
) (
`include \"lanes_ports.vh\"
);

  for (genvar l = 0; l < Lanes; l++) begin : g_lane
${body}  end

endmodule

`default_nettype wire
")
endfunction()

set(pow_netlists)
set(pow_netlist_mask 0)
foreach(id IN LISTS pow_configs)
  brdf_pow_parameters(${id} params)
  list(TRANSFORM params REPLACE "^-G([A-Za-z0-9]+)=(.*)$" ".\\1(\\2)")
  list(JOIN params ", " params)
  set(pow_module brdf_pow)
  if(BRDF_RTL_MUTANTS AND EXISTS ${BRDF_RTL_MUTANTS}/brdf_pow_${id}.v)
    set(pow_module brdf_pow_${id})
    list(APPEND pow_netlists ${BRDF_RTL_MUTANTS}/brdf_pow_${id}.v
         ${BRDF_RTL_MUTANTS}/brdf_pow_mutants_${id}.v)
    math(EXPR pow_netlist_mask "${pow_netlist_mask} | (1 << ${pow_index})")
  endif()
  brdf_lanes_unit(pow_units ${pow_module} "${params}" cfg_${id} ${pow_index})
  string(APPEND pow_models " X(${id}, ${pow_index})")
  math(EXPR pow_index "${pow_index} + 1")
endforeach()
set(pow_gen ${CMAKE_CURRENT_BINARY_DIR}/pow_models)
brdf_lanes_module(${pow_gen}/brdf_pow_lanes.v brdf_pow_lanes
"// Generated by tb/exhaustive/CMakeLists.txt from rom/pow/<id>.json: Lanes
// copies of brdf_pow for each configuration, side by side, for
// brdf-pow-exhaustive (unit l of configuration k at index k * Lanes + l).
// Each unit is the RTL as shipped, with its own two table ROMs (in the
// mutation run, brdf_pow_<id> is a mutant netlist with its tables built in);
// they share the clock and the reset and nothing else."
  "" "${pow_index} * Lanes" "${pow_units}")
file(CONFIGURE OUTPUT ${pow_gen}/pow_models.h CONTENT "// Generated by tb/exhaustive/CMakeLists.txt: the configurations of the
// Verilated brdf_pow_lanes, X(id, index), index k holding units k * lanes ...
#pragma once
#define BRDF_POW_MODELS(X)${pow_models}
#define BRDF_POW_CONFIG_COUNT ${pow_index}
// Bit k set: configuration k's units are a mutant netlist, tables built in.
#define BRDF_POW_NETLIST_MASK ${pow_netlist_mask}
")
set(pow_lanes_args -GLanes=${BRDF_POW_LANES} --x-assign fast --x-initial fast)
if(pow_netlists)
  list(APPEND pow_lanes_args -Wno-fatal -Wno-lint -Wno-style)
endif()
add_library(brdf_pow_lanes STATIC)
brdf_verilate_pow(brdf_pow_lanes PREFIX Vbrdf_pow_lanes TOP brdf_pow_lanes
  SOURCES ${pow_gen}/brdf_pow_lanes.v ${pow_netlists}
  VERILATOR_ARGS -I${CMAKE_CURRENT_SOURCE_DIR} ${pow_lanes_args})
if(pow_netlists)
  target_link_libraries(brdf_pow_lanes PUBLIC brdf_mutant_select)
endif()
add_executable(brdf-pow-exhaustive pow_exhaustive.cpp)
target_link_libraries(brdf-pow-exhaustive PRIVATE brdf_io brdf_common brdf_pow_lanes)
target_compile_definitions(brdf-pow-exhaustive PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}"
                           BRDF_POW_LANES=${BRDF_POW_LANES})
target_include_directories(brdf-pow-exhaustive PRIVATE ${pow_gen})

# brdf_bad_image_tests(<prefix> <fixture> <tool> <image> <manifest> <kind>
#                      <missing regex> <short regex> <wrong regex>): the bad
# images of make_bad_images.cmake (LAYOUT dirs, in <prefix>'s own
# directory) from <image>, and the tool's runs on each (--rom-dir):
# <prefix>_refuses_missing_<kind> and _short_<kind>, exit 2, and
# _wrong_<kind>, exit 1, each with one line on stderr.
function(brdf_bad_image_tests prefix fixture tool image manifest kind missing short wrong)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/bad_${prefix})
  add_test(NAME ${prefix}_bad_${kind}s_setup
    COMMAND ${CMAKE_COMMAND} -DSRC=${image} -DMANIFEST=${manifest} -DOUT_DIR=${dir} -DDIGIT=1
            -DLAYOUT=dirs -P ${CMAKE_CURRENT_SOURCE_DIR}/make_bad_images.cmake)
  set_tests_properties(${prefix}_bad_${kind}s_setup PROPERTIES FIXTURES_SETUP ${fixture})
  set(tests)
  foreach(bad missing short wrong)
    set(rc 2)
    if(bad STREQUAL "wrong")
      set(rc 1)
    endif()
    add_test(NAME ${prefix}_refuses_${bad}_${kind}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=${rc} -DEXPECT_STDERR_LINES=1 "-DEXPECT_REGEX=${${bad}}"
              -P ${expect} -- ${tool} --n-range 1:1 --rom-dir ${dir}/${bad})
    list(APPEND tests ${prefix}_refuses_${bad}_${kind})
  endforeach()
  set_tests_properties(${tests} PROPERTIES FIXTURES_REQUIRED ${fixture})
endfunction()

# The segmented quadratic (docs/seg.md): brdf-seg-exhaustive drives
# BRDF_SEG_LANES copies of brdf_seg side by side (brdf_seg_lanes.v, written
# here), each with its own copy of the PROM image, and the same with the
# case ROM (BRDF_SEG_CASE_LANES, --prom-style case), through the lanes
# check brdf-exhaustive and brdf-pow-exhaustive share (lane_check.h).
set(BRDF_SEG_LANES 16 CACHE STRING "Units side by side in brdf-seg-exhaustive's model")
set(BRDF_SEG_CASE_LANES 4 CACHE STRING "The same for the case-ROM units (--prom-style case)")
set(seg_gen ${CMAKE_CURRENT_BINARY_DIR}/seg_models)
# The mutation run's netlist of brdf_seg, its image built in, where there is one.
set(seg_module brdf_seg)
set(seg_netlists)
if(BRDF_RTL_MUTANTS AND EXISTS ${BRDF_RTL_MUTANTS}/brdf_seg_seg8.v)
  set(seg_module brdf_seg_seg8)
  set(seg_netlists ${BRDF_RTL_MUTANTS}/brdf_seg_seg8.v ${BRDF_RTL_MUTANTS}/brdf_seg_mutants_seg8.v)
endif()
set(seg_units)
brdf_lanes_unit(seg_units ${seg_module} "" cfg_seg8 0)
set(seg_case_units)
brdf_lanes_unit(seg_case_units brdf_seg ".PromStyle (\"case\")" cfg_seg8 0)
foreach(style file case)
  set(body "${seg_units}")
  set(lanes ${BRDF_SEG_LANES})
  set(extra ${seg_netlists})
  set(args)
  if(seg_netlists AND style STREQUAL "file")
    set(args -Wno-fatal -Wno-lint -Wno-style)
  endif()
  if(style STREQUAL "case")
    set(body "${seg_case_units}")
    set(lanes ${BRDF_SEG_CASE_LANES})
    get_property(extra GLOBAL PROPERTY BRDF_SEG_CASE_ROM)
  endif()
  brdf_lanes_module(${seg_gen}/brdf_seg_lanes_${style}.v brdf_seg_lanes_${style}
"// Generated by tb/exhaustive/CMakeLists.txt: Lanes copies of brdf_seg
// (PROM style ${style}) side by side, for brdf-seg-exhaustive. Each unit is
// the RTL as shipped, with its own PROM (in the mutation run, brdf_seg_seg8
// is a mutant netlist with its image built in); they share the clock and
// the reset and nothing else."
    "" "Lanes" "${body}")
  add_library(brdf_seg_lanes_${style} STATIC)
  brdf_verilate_seg(brdf_seg_lanes_${style} PREFIX Vbrdf_seg_lanes_${style} TOP brdf_seg_lanes_${style}
    SOURCES ${seg_gen}/brdf_seg_lanes_${style}.v ${extra}
    VERILATOR_ARGS -I${CMAKE_CURRENT_SOURCE_DIR} -GLanes=${lanes} --x-assign fast --x-initial fast
                   ${args})
  if(seg_netlists AND style STREQUAL "file")
    target_link_libraries(brdf_seg_lanes_${style} PUBLIC brdf_mutant_select)
  endif()
endforeach()
add_executable(brdf-seg-exhaustive seg_exhaustive.cpp)
target_link_libraries(brdf-seg-exhaustive PRIVATE brdf_io brdf_common brdf_golden
                      brdf_seg_lanes_file brdf_seg_lanes_case)
target_compile_definitions(brdf-seg-exhaustive PRIVATE BRDF_ROM_DIR="${BRDF_ROM_DIR}"
                           BRDF_SEG_LANES=${BRDF_SEG_LANES} BRDF_SEG_CASE_LANES=${BRDF_SEG_CASE_LANES})

# Every code, 2^28 vectors, with either PROM style: the file PROM's image
# checked equal to seg_table() first, the case ROM proven equal to it by
# Yosys as well (rtl_seg_prom_style_equiv).
set(seg_exhaustive $<TARGET_FILE:brdf-seg-exhaustive>)
set(seg_all "268435456 vectors \\(n 0\\.\\.1023 x 262144 cos codes\\), all equal")
foreach(style file case)
  set(lanes ${BRDF_SEG_LANES})
  if(style STREQUAL "case")
    set(lanes ${BRDF_SEG_CASE_LANES})
  endif()
  add_test(NAME seg_exhaustive_all_codes_${style}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
            "-DEXPECT_REGEX=image [^ ]+seg8\\.hex: 1024 words, equal to seg_table\\(\\);RTL: ${lanes} lanes of brdf_seg, ${style} PROM;${seg_all}"
            -P ${expect} -- ${seg_exhaustive} --threads 2 --prom-style ${style})
  set_tests_properties(seg_exhaustive_all_codes_${style} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE COST 10)
endforeach()
# A fault in one lane's copy alone is caught in that lane, with one line:
# bit 17 of C (0.5) of segment 0 of the set of n = 512..575 (address 704),
# in the first, a middle and the last lane; and its lowest bit (2^-18, a
# quarter LSB of spec near cos = 1.0).
math(EXPR seg_last_lane "${BRDF_SEG_LANES} - 1")
math(EXPR seg_mid_lane "${BRDF_SEG_LANES} / 2 - 1")
foreach(lane 0 ${seg_mid_lane} ${seg_last_lane})
  add_test(NAME seg_exhaustive_catches_prom_fault_lane_${lane}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 -DEXPECT_STDERR_LINES=1
            "-DEXPECT_REGEX=fault planted in lane ${lane}'s copy;mismatch at n=51[2-9] cos=0x[0-9a-f]+ in lane ${lane} \\(output cycle [0-9]+ of n 512\\.\\.520\\): expected spec=0x[0-9a-f]+ range_err=0 out_valid=[01], got spec="
            -P ${expect} -- ${seg_exhaustive} --threads 1 --n-range 512:520 --fault-prom 704:17
            --fault-lane ${lane})
endforeach()
add_test(NAME seg_exhaustive_catches_prom_lsb_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 -DEXPECT_STDERR_LINES=1 "-DEXPECT_REGEX=mismatch at n=51[2-9] "
          -P ${expect} -- ${seg_exhaustive} --threads 1 --n-range 512:520 --fault-prom 704:0)
add_test(NAME seg_exhaustive_case_rom_refuses_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 -DEXPECT_STDERR_LINES=1
          "-DEXPECT_REGEX=--fault-prom: the case ROM has its words built in"
          -P ${expect} -- ${seg_exhaustive} --n-range 0:0 --fault-prom 704:0 --prom-style case)
add_test(NAME seg_exhaustive_refuses_bad_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 -DEXPECT_STDERR_LINES=1
          "-DEXPECT_REGEX=--fault-prom: expected ADDR:BIT with ADDR 0\\.\\.1023 and BIT 0\\.\\.53, got '704:54'"
          -P ${expect} -- ${seg_exhaustive} --n-range 0:0 --fault-prom 704:54)
# Bad images (make_bad_images.cmake): a missing and a short one, one line
# and exit 2; one word changed (address 3), exit 1 before the RTL runs.
brdf_bad_image_tests(seg_exhaustive brdf_bad_seg ${seg_exhaustive} ${BRDF_ROM_DIR}/seg/seg8.hex
  ${BRDF_ROM_DIR}/seg/seg8.json image
  "missing/seg8\\.hex: cannot read"
  "short/seg8\\.hex: 1023 lines; expected exactly 1024"
  "wrong/seg8\\.hex: word at address 3 is 0x00000000000001, seg_table\\(\\) gives 0x00000000000000")

# Every code of every configuration, 2^28 vectors each, in one run.
set(pow_exhaustive $<TARGET_FILE:brdf-pow-exhaustive>)
set(pow_regex)
foreach(id IN LISTS pow_configs)
  list(APPEND pow_regex "${id}: ${all_n_regex} 262144 cos codes\\), all equal")
endforeach()
add_test(NAME pow_exhaustive_all_codes
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=0
          "-DEXPECT_REGEX=RTL: ${BRDF_POW_LANES} lanes of brdf_pow per configuration;${pow_regex}"
          -P ${expect} -- ${pow_exhaustive} --threads 2)
set_tests_properties(pow_exhaustive_all_codes PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE COST 30)

# A word of one unit's table copy corrupted is caught, in that unit's lane,
# with one line naming the first mismatch: bit 4 of c0 of the last log2
# segment of lin5 (L off by 2^-14 where t is near 1: 11 LSB of spec at
# n = 4), bit 8 of c0 of exp2 segment 7 of quad6 (2^-14 of 2^-g for g
# near 0.23: 4 LSB), in the first and the last lane.
list(GET pow_configs 0 pow_first)
math(EXPR pow_last_lane "${BRDF_POW_LANES} - 1")
add_test(NAME pow_exhaustive_catches_log2_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 -DEXPECT_STDERR_LINES=1
          "-DEXPECT_REGEX=fault planted in lin5 lane 0's copy;lin5: mismatch at n=[1-4] cos=0x[0-9a-f]+ in lane 0 \\(output cycle [0-9]+ of n 1\\.\\.4\\): expected spec=0x[0-9a-f]+ range_err=0 out_valid=[01], got spec="
          -P ${expect} -- ${pow_exhaustive} --threads 1 --n-range 1:4 --fault-table lin5:log2:31:4)
if("quad6" IN_LIST pow_configs)
  add_test(NAME pow_exhaustive_catches_exp2_fault
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 -DEXPECT_STDERR_LINES=1
            "-DEXPECT_REGEX=quad6: mismatch at n=[1-4] cos=0x[0-9a-f]+ in lane ${pow_last_lane} "
            -P ${expect} -- ${pow_exhaustive} --threads 1 --n-range 1:4 --fault-table quad6:exp2:7:8
            --fault-lane ${pow_last_lane})
endif()
add_test(NAME pow_exhaustive_refuses_unknown_fault
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 -DEXPECT_STDERR_LINES=1
          "-DEXPECT_REGEX=--fault-table: expected ID:log2\\|exp2:SEGMENT:BIT .* got 'nosuch:log2:0:0'"
          -P ${expect} -- ${pow_exhaustive} --n-range 1:1 --fault-table nosuch:log2:0:0)

# Bad tables (make_bad_images.cmake, a directory of tables each): a missing
# and a short file, one clear line and exit 2; a well-formed word that
# pow_tables() does not give, exit 1.
brdf_bad_image_tests(pow_exhaustive brdf_bad_pow ${pow_exhaustive}
  ${BRDF_ROM_DIR}/pow/${pow_first}_log2.hex ${BRDF_ROM_DIR}/pow/${pow_first}.json table
  "missing/${pow_first}_log2\\.hex: cannot read \\(No such file or directory\\)"
  "short/${pow_first}_log2\\.hex: [0-9]+ lines; expected exactly [0-9]+ \\(one word per segment\\)"
  "wrong/${pow_first}_log2\\.hex: word of segment 3 is 0x[0-9a-f]+, pow_tables\\(\\) gives 0x[0-9a-f]+")
