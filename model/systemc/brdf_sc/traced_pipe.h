// The pipelined block's traced copies (BrdfBlock::trace with Pipeline = 1):
// g_pipe's registers and wires and each squaring stage's g_split, as plain
// variables that sc_trace reads at the end of each time step; vectors wider
// than 64 bits as sc_biguints. Internal to the model's sources.
#pragma once

#include <cstdint>
#include <systemc>

#include "brdf/format.h"
#include "brdf_sc/pipe_parts.h"

namespace brdf::sc {

// One register of ADD2's chunks (chunks_q7) or the wires that load it.
struct TracedChunks {
  bool l0_fit = false;
  uint32_t fields[7] = {};  // l1_fit .. sign, as chunks_q7 holds them
  uint64_t packed = 0;
};

// One register of candidates (candidates_q8) or the wires that load it.
struct TracedCandidates {
  bool carry = false;
  uint32_t neg = 0, bits0 = 0, bits1 = 0;
  uint64_t packed = 0;
};

struct TracedPipe {
  static constexpr int kPieceBits = 2 * kPieceLowBits + 2 * kPieceHighBits;
  // The lines beside the datapath.
  bool n_loaded = false, range_err_n = false, valid_q1 = false;
  sc_dt::sc_biguint<4 * fmt::kRg2Bits> c_line;
  uint64_t a_line = 0;
  uint32_t valid_line = 0, range_err_line = 0, c_q = 0, c_q5 = 0, a_q = 0, a_q4 = 0, a4_field = 0;
  uint32_t j_d = 0, j_line = 0, j_q7 = 0;
  // Stages 2 .. 5.
  uint32_t e_d = 0, e_q2 = 0, mul1_x = 0, mul1_y = 0;
  uint32_t m_lo_d = 0, m_lo_q3 = 0, m_hi_d = 0, m_hi_q3 = 0;
  // MUL1's join: its chunks, their registers, and m picked from them.
  struct Join {
    uint32_t low = 0, top0 = 0, top1 = 0;
  };
  Join join_d, join_q;
  uint32_t m = 0;
  uint32_t p_d[4] = {}, p_q[4] = {};  // p00, p01, p10, p11
  // Stages 6 .. 9.
  // ADD2's w, its first row of full adders (s1, k1), its pair and the
  // pair's registers.
  struct Pair {
    uint64_t sum = 0, carry = 0;
  };
  uint64_t w = 0;
  Pair row1, d6, q6;
  TracedChunks chunks_d, chunks_q;
  TracedCandidates candidates_d, candidates_q;
  uint32_t bits = 0, spec_in = 0;
  // The squaring stages' halves.
  struct Square {
    uint32_t x = 0, lo_d = 0, lo_q = 0, hi_d = 0, hi_q = 0, in_d = 0, in_q = 0, y_in_q = 0;
    uint32_t j_in_q = 0, rnd = 0, y_o = 0;
    uint64_t sq = 0, sq_half = 0;
    bool valid_in_q = false, range_err_in_q = false;
  } square[fmt::kMaxSquarings];
};

}  // namespace brdf::sc
