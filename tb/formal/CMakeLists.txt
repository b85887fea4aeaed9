# Formal proofs with Yosys and yosys-smtbmc (z3): docs/stream.md, "Proofs".
# Label formal; each a k-induction (base case and induction step of the
# same depth) or, for the planted faults, a bounded check that must FAIL
# with a counterexample waveform. Yosys comes with BRDF_SYNTH, like the
# other Yosys checks; the sanitized tree has neither.
if(NOT BRDF_SYNTH OR BRDF_SANITIZE)
  return()
endif()
find_program(BRDF_YOSYS_SMTBMC yosys-smtbmc)
find_program(BRDF_Z3 z3)
if(NOT BRDF_YOSYS_SMTBMC OR NOT BRDF_Z3)
  message(STATUS "tb/formal: no yosys-smtbmc or no z3 (apt-get install z3): the formal proofs are left out")
  return()
endif()

# scripts/test runs these; the proofs of the other k take longer (about 7,
# 10, 38 and 56 s of CPU for block k=1, 2 and stream k=2, 3) and are behind
# this option, as the registered stream's (OutReg = 1) beyond k = 0.
option(BRDF_FORMAL_ALL_CONFIGS "The formal proofs for every Squarings, not only k = 0 and 3 (block), 0 and 1 (stream), 0 (stream with OutReg = 1)" OFF)

set(prove ${CMAKE_CURRENT_SOURCE_DIR}/prove.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BRDF_RTL_DIR}/brdf_stream.v)

# The proofs: formal_<proof>_k<K>, k-induction of depth Latency + 1 (block)
# and Latency + 2 (stream, datapath), Latency = 4 + K; stream_out_reg is the
# stream with OutReg = 1, which closes at the same depth. The datapath proof
# runs at reduced widths (8-bit cos and a, prove.sh --widths 8,8,4: about
# 10 s); at 10-bit cos and a, every a word of 10 bits, it takes about a
# minute of CPU (formal_datapath_wide, with BRDF_FORMAL_ALL_CONFIGS).
# block_p1 is the pipelined block (Pipeline = 1, docs/pipeline.md), Latency
# 9 + 2K: k = 0 about 5 s, k = 3 about 32 s of CPU (with the rest).
# seg is the segmented quadratic (brdf_seg, docs/seg.md) under the block's
# properties, Latency 4: about 1 s.
set(configs block:0 block:3 block_p1:0 seg:0 stream:0 stream:1 stream_out_reg:0 datapath:0)
if(BRDF_FORMAL_ALL_CONFIGS)
  list(APPEND configs block:1 block:2 block_p1:1 block_p1:2 block_p1:3 stream:2 stream:3
       stream_out_reg:1 stream_out_reg:2 stream_out_reg:3)
endif()
# prove.sh's arguments of a proof's name: stream_out_reg is the stream's,
# block_p1 the block's.
function(formal_proof_args name out_var)
  if(name STREQUAL stream_out_reg)
    set(${out_var} --proof stream --out-reg 1 PARENT_SCOPE)
  elseif(name STREQUAL block_p1)
    set(${out_var} --proof block --pipeline 1 PARENT_SCOPE)
  else()
    set(${out_var} --proof ${name} PARENT_SCOPE)
  endif()
endfunction()
foreach(config IN LISTS configs)
  string(REPLACE ":" ";" config ${config})
  list(GET config 0 proof)
  list(GET config 1 k)
  if(proof STREQUAL block OR proof STREQUAL seg)
    math(EXPR depth "5 + ${k}")
  elseif(proof STREQUAL block_p1)
    math(EXPR depth "10 + 2 * ${k}")
  else()
    math(EXPR depth "6 + ${k}")
  endif()
  set(name formal_${proof}_k${k})
  formal_proof_args(${proof} args)
  add_test(NAME ${name}
    COMMAND ${prove} ${args} --squarings ${k} --mode prove --depth ${depth} --out ${work}/${name}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS formal TIMEOUT 300
    PASS_REGULAR_EXPRESSION "k-induction of depth ${depth} PASSED: proven")
endforeach()
if(BRDF_FORMAL_ALL_CONFIGS)
  add_test(NAME formal_datapath_wide
    COMMAND ${prove} --proof datapath --squarings 0 --widths 10,10,6 --mode prove --depth 6
            --out ${work}/formal_datapath_wide
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(formal_datapath_wide PROPERTIES LABELS formal TIMEOUT 900
    PASS_REGULAR_EXPRESSION "k-induction of depth 6 PASSED: proven")
endif()

# Planted faults (no ';' in the texts: CMake lists), each in a copy of the RTL that prove.sh makes: the
# bounded check must fail on the named property and write the waveform.
# The stream's are checked against the interface properties alone (not the
# invariants that the induction needs), so each shows which rule it breaks.
#   name | file | text | replacement | proof | depth | failing property
# (a/b: either; which one the solver's first trace breaks depends on the
# model, and both are the fault's symptom)
set(faults
  "stream_valid_drops|brdf_stream.v|wire push = blk_valid|wire push = blk_valid & ~(fifo_empty & ~fifo_take)|stream|12|valid_holds/data_holds"
  "stream_skipped_slot|brdf_stream.v|(wr_slot_q == LAST_SLOT)|(wr_slot_q == LAST_SLOT - 1'b1)|stream|14|data_holds/bit_exact"
  "stream_latency_off_by_one|brdf_stream.v|Latency = `BRDF_LATENCY_OF(Squarings, Pipeline)|Latency = `BRDF_LATENCY_OF(Squarings, Pipeline) - 1|stream|12|ready_follows"
  "stream_out_reg_not_held|brdf_stream.v|end else if (fifo_ready) begin|end else begin|stream_out_reg|12|valid_holds/data_holds"
  "stream_out_reg_no_credit|brdf_stream.v|integer Depth   = Slots + OutReg|integer Depth   = Slots|stream_out_reg|12|ready_follows"
  "stream_out_reg_skips_fifo|brdf_stream.v|word_q  <= fifo_word|word_q  <= blk_word|stream_out_reg|12|bit_exact"
  "block_latency_off_by_one|brdf_block.v|assign valid_in     = valid_q3|assign valid_in     = valid_q2|block|6|reset_zero"
  "block_range_off_by_one|brdf_rg1.v|(n_i > N_MAX)|(n_i > N_MAX + 1'b1)|block|6|range_delay"
  "block_p1_latency_off_by_one|brdf_block.v|assign valid_in     = valid_line[6]|assign valid_in     = valid_line[5]|block_p1|11|reset_zero"
  "block_p1_range_off_by_one|brdf_range_flag.v|above(n_i, N_MAX)|above(n_i, N_MAX + 1'b1)|block_p1|11|range_delay"
  "block_no_clamp|brdf_clamp.v|is_neg ? {OutW{1'b0}} : sum_i[SHIFT +: OutW]|sum_i[SHIFT +: OutW]|block|6|at_most_one"
  "seg_latency_off_by_one|brdf_seg.v|assign out_valid_o = valid_q4|assign out_valid_o = valid_q3|seg|6|reset_zero"
  "seg_range_dropped|brdf_seg.v|range_err_q2 <= range_err_q1|range_err_q2 <= 1'b0|seg|6|range_delay"
  "seg_valid_not_reset|brdf_seg.v|valid_q1     <= 1'b0|valid_q1     <= in_valid_i|seg|6|reset_zero"
  "seg_no_clamp|brdf_seg_mul2.v|else if (above_one)|else if (1'b0)|seg|6|at_most_one"
  "seg_no_zero_flag|brdf_seg_mul2.v|else if (zero_i |else if (1'b0 |seg|6|reset_zero/zero_at_or_below_0"
  "seg_no_one_flag|brdf_seg_mul2.v|if (one_i)|if (1'b0)|seg|6|one_at_or_above_1"
  "datapath_no_rounding|brdf_add2.v|c_i, 1'b1,|c_i, 1'b0,|datapath|6|datapath"
  "datapath_diff_unsigned|brdf_mul2.v|{(1 + AW){diff_i[DiffW-1]}}|{(1 + AW){1'b0}}|datapath|6|datapath"
)
foreach(fault IN LISTS faults)
  string(REPLACE "|" ";" f "${fault}")
  list(GET f 0 name)
  list(GET f 1 file)
  list(GET f 2 from)
  list(GET f 3 to)
  list(GET f 4 proof)
  list(GET f 5 depth)
  list(GET f 6 property)
  string(REPLACE "/" "|" property "${property}")
  set(iface)
  if(proof MATCHES "^stream")
    set(iface --interface-only)
  endif()
  formal_proof_args(${proof} args)
  set(test formal_fault_${name})
  add_test(NAME ${test}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1
            "-DEXPECT_REGEX=failed: [a-z_]+: (${property})\n;base case FAILED within ${depth} cycles, counterexample [^ ]+/trace\\.vcd \\([1-9][0-9]* bytes\\)"
            -P ${CMAKE_SOURCE_DIR}/tb/cmake/expect.cmake --
            ${prove} ${args} --squarings 0 --mode bmc --depth ${depth} ${iface}
            --mutate ${file} --from ${from} --to ${to} --out ${work}/${test}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${test} PROPERTIES LABELS formal TIMEOUT 120)
endforeach()
