// The block's pipelined path (Pipeline = 1): its stages in clock order, its
// registers as StageValues shows them, and its waveform under the RTL's
// names (brdf_block.v's g_pipe and each squaring stage's g_split).
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>

#include "brdf_sc/brdf_block.h"
#include "brdf_sc/traced_pipe.h"
#include "brdf_sc/tracer.h"

namespace brdf::sc {
namespace {

// Fields, lowest first, side by side in one vector, as the RTL's {...}
// concatenations put them (the last named first there).
template <typename T>
T packed(std::initializer_list<std::pair<uint64_t, int>> fields) {
  T v = 0;
  int at = 0;
  for (const auto& [value, bits] : fields) {
    v |= T(value) << at;
    at += bits;
  }
  return v;
}

constexpr int kJBits(int squarings) { return fmt::squarings_j_bits(squarings); }

// chunks_q7 and candidates_q8: their fields in the RTL's order and widths.
constexpr int kChunksBits = 1 + 2 + 2 + 2 * (kChunkBits + 1) + 2 * (kU1Bits + 1) + 2;
constexpr int kCandidatesBits = 3 + 2 * fmt::kOutBits;

uint64_t packed_chunks(const Chunks& c) {
  constexpr int kU0 = kChunkBits + 1, kU1 = kU1Bits + 1;
  return packed<uint64_t>({{c.l0_fit, 1}, {c.l1_fit, 2}, {c.l2_fit, 2}, {c.u0_sum0, kU0},
                           {c.u0_sum1, kU0}, {c.u1_sum0, kU1}, {c.u1_sum1, kU1}, {c.sign, 2}});
}

uint64_t packed_candidates(const Candidates& c) {
  return packed<uint64_t>(
      {{c.carry, 1}, {c.neg, 2}, {c.bits0, fmt::kOutBits}, {c.bits1, fmt::kOutBits}});
}

using MulFactor = MulSplit<fmt::kCosFrac>::Factor;

}  // namespace

// The flag of n from RG1's register (n_loaded: it holds a sample, not its
// reset value), a stage later than the paper's.
bool BrdfBlock::range_err_n() const { return n_loaded_.out() && Rg1::range_error(rg1_.n_q()); }

void BrdfBlock::comb_pipelined() {
  // Stage 2: 1 - c beside the PROM read; c, the word and the flags in lines.
  one_minus_.comb(rg2_.q());
  n_loaded_.comb(true);
  range_.comb(range_err_n());
  c_line_.comb(rg2_.q());
  a_line_.comb(prom_.q());
  // Stages 3 and 4: c (1 - c) in two pieces, then their sum in chunks.
  mul1_split_.comb(MulFactor(c_line_.q(0)), MulFactor(one_minus_.q()));
  mul1_join_.comb(mul1_split_.q());
  // Stage 5: the sum's upper chunk picked, a c (1 - c) in four pieces; 6:
  // ADD2 carry-save; 7: its chunks; 8: their carries and both candidates;
  // 9: the output register.
  mul2_split_.comb(Prom::a_field(a_line_.q(1)), JoinSelect::eval(mul1_join_.q()));
  add2_csa_.comb(mul2_split_.q(), c_line_.q(3));
  add2_chunks_.comb(add2_csa_.q());
  add2_resolve_.comb(add2_chunks_.q());
  spec_select_.comb(add2_resolve_.q());
  // Two stages per squaring, j beside them from stage 5 on: j_.q(5 + 2i)
  // beside stage i's pieces.
  if (squarings_ > 0) {
    j_.comb(Prom::j_field(a_line_.q(1)));
    for (int i = 0; i < squarings_; ++i)
      split_sq_[i]->comb(i == 0 ? spec_select_.q() : split_sq_[i - 1]->q(),
                         j_.q(kJCopiesPipelined + 1 + 2 * i));
  }
}

PipeStageValues BrdfBlock::pipe_stages() const {
  PipeStageValues p{};
  p.n_loaded = n_loaded_.out();
  for (int i = 0; i < 4; ++i) p.c_line[i] = static_cast<uint32_t>(c_line_.q(i));
  for (int i = 0; i < 2; ++i) p.a_line[i] = static_cast<uint32_t>(a_line_.q(i));
  p.e_q2 = static_cast<uint32_t>(one_minus_.q());
  p.m_lo_q3 = static_cast<uint32_t>(mul1_split_.q().lo);
  p.m_hi_q3 = static_cast<uint32_t>(mul1_split_.q().hi);
  const JoinChunks join = mul1_join_.q();
  p.m_low_q4 = static_cast<uint32_t>(join.low);
  p.m_top0_q4 = static_cast<uint32_t>(join.top0);
  p.m_top1_q4 = static_cast<uint32_t>(join.top1);
  const Mul2Pieces pieces = mul2_split_.q();
  p.p00 = static_cast<uint32_t>(pieces.p00);
  p.p01 = static_cast<uint32_t>(pieces.p01);
  p.p10 = static_cast<uint32_t>(pieces.p10);
  p.p11 = static_cast<uint32_t>(pieces.p11);
  p.sum = add2_csa_.q().sum;
  p.carry = add2_csa_.q().carry;
  p.chunks_q7 = packed_chunks(add2_chunks_.q());
  p.candidates_q8 = packed_candidates(add2_resolve_.q());
  if (squarings_ > 0)
    for (int i = 0; i < kJCopiesPipelined + 2 * squarings_; ++i)
      p.j[i] = static_cast<uint32_t>(j_.q(i));
  for (int i = 0; i < squarings_; ++i) {
    p.sq_lo[i] = static_cast<uint32_t>(split_sq_[i]->pieces_q().lo);
    p.sq_hi[i] = static_cast<uint32_t>(split_sq_[i]->pieces_q().hi);
    p.sq_y_in[i] = static_cast<uint32_t>(split_sq_[i]->y_in_q());
  }
  return p;
}

namespace {

// Chunks' fields of more than one bit under their RTL names, and widths.
struct ChunkField {
  const char* name;
  int bits;
};
constexpr ChunkField kChunkFields[7] = {{"l1_fit", 2},
                                        {"l2_fit", 2},
                                        {"u0_sum0", kChunkBits + 1},
                                        {"u0_sum1", kChunkBits + 1},
                                        {"u1_sum0", kU1Bits + 1},
                                        {"u1_sum1", kU1Bits + 1},
                                        {"sign", 2}};

TracedChunks traced(const Chunks& c) {
  TracedChunks t;
  t.l0_fit = c.l0_fit;
  const uint64_t fields[7] = {c.l1_fit,  c.l2_fit,  c.u0_sum0, c.u0_sum1,
                              c.u1_sum0, c.u1_sum1, c.sign};
  for (int f = 0; f < 7; ++f) t.fields[f] = static_cast<uint32_t>(fields[f]);
  t.packed = packed_chunks(c);
  return t;
}

TracedCandidates traced(const Candidates& c) {
  return {c.carry, static_cast<uint32_t>(c.neg), static_cast<uint32_t>(c.bits0),
          static_cast<uint32_t>(c.bits1), packed_candidates(c)};
}

// Stages 6 .. 9 from the registers that feed them.
void fill_add2(TracedPipe& t, const Mul2Pieces& p_q5, C c_q5, const CarrySave& q6, const Chunks& q7,
               const Candidates& q8) {
  const CarrySave row1 = Add2Csa::row1(p_q5), d6 = Add2Csa::eval(p_q5, c_q5);
  const auto pair = [](const CarrySave& v) { return TracedPipe::Pair{v.sum, v.carry}; };
  t.w = Add2Csa::w(c_q5);
  t.row1 = pair(row1);
  t.d6 = pair(d6);
  t.q6 = pair(q6);
  t.chunks_d = traced(Add2Chunks::eval(q6));
  t.chunks_q = traced(q7);
  t.candidates_d = traced(Add2Resolve::eval(q7));
  t.candidates_q = traced(q8);
  t.bits = static_cast<uint32_t>(q8.carry ? q8.bits1 : q8.bits0);
  t.spec_in = static_cast<uint32_t>(SpecSelect::eval(q8));
}

}  // namespace

void BrdfBlock::update_traced_pipe(const StageValues& v) {
  TracedPipe& t = *traced_pipe_;
  const PipeStageValues& p = v.pipe;
  const int word_bits = kAWordBits + kJBits(squarings_), j_bits = kJBits(squarings_);
  t.n_loaded = p.n_loaded;
  t.range_err_n = range_err_n();
  t.valid_q1 = v.valid[0];
  constexpr int kC = fmt::kRg2Bits;
  t.c_line = packed<decltype(t.c_line)>(
      {{p.c_line[0], kC}, {p.c_line[1], kC}, {p.c_line[2], kC}, {p.c_line[3], kC}});
  t.a_line = packed<uint64_t>({{p.a_line[0], word_bits}, {p.a_line[1], word_bits}});
  t.valid_line = t.range_err_line = 0;
  for (int i = 0; i < 7; ++i) {
    t.valid_line |= uint32_t{v.valid[i + 1]} << i;
    t.range_err_line |= uint32_t{v.range[i + 1]} << i;
  }
  t.c_q = v.rg2[0];
  t.c_q5 = p.c_line[3];
  t.a_q = v.prom_a;
  t.a_q4 = p.a_line[1];
  t.a4_field = static_cast<uint32_t>(Prom::a_field(p.a_line[1]));
  t.j_d = static_cast<uint32_t>(Prom::j_field(p.a_line[1]));
  t.j_line = static_cast<uint32_t>(
      packed<uint64_t>({{p.j[0], j_bits}, {p.j[1], j_bits}, {p.j[2], j_bits}}));
  t.j_q7 = p.j[2];
  // Stages 2 .. 4: 1 - c, c (1 - c) in pieces, joined.
  t.e_d = static_cast<uint32_t>(OneMinus::eval(rg2_.q()));
  t.e_q2 = p.e_q2;
  t.mul1_x = static_cast<uint32_t>(MulFactor(p.c_line[0]));
  t.mul1_y = static_cast<uint32_t>(MulFactor(p.e_q2));
  const auto m_pieces = MulSplit<fmt::kCosFrac>::eval(MulFactor(p.c_line[0]), MulFactor(p.e_q2));
  t.m_lo_d = static_cast<uint32_t>(m_pieces.lo);
  t.m_hi_d = static_cast<uint32_t>(m_pieces.hi);
  t.m_lo_q3 = p.m_lo_q3;
  t.m_hi_q3 = p.m_hi_q3;
  const JoinChunks join_d = Mul1Join::eval(mul1_split_.q());
  t.join_d = {static_cast<uint32_t>(join_d.low), static_cast<uint32_t>(join_d.top0),
              static_cast<uint32_t>(join_d.top1)};
  t.join_q = {p.m_low_q4, p.m_top0_q4, p.m_top1_q4};
  // Stage 5: the upper chunk picked, MUL2's pieces, a register each.
  const M m = JoinSelect::eval(mul1_join_.q());
  t.m = static_cast<uint32_t>(m);
  const Mul2Pieces d = Mul2Split::eval(Prom::a_field(a_line_.q(1)), m);
  const uint64_t pd[4] = {d.p00, d.p01, d.p10, d.p11}, pq[4] = {p.p00, p.p01, p.p10, p.p11};
  for (int i = 0; i < 4; ++i) {
    t.p_d[i] = static_cast<uint32_t>(pd[i]);
    t.p_q[i] = static_cast<uint32_t>(pq[i]);
  }
  fill_add2(t, mul2_split_.q(), c_line_.q(3), add2_csa_.q(), add2_chunks_.q(), add2_resolve_.q());
  update_traced_squares(v);
}

void BrdfBlock::update_traced_squares(const StageValues& v) {
  const int j_bits = kJBits(squarings_);
  for (int i = 0; i < squarings_; ++i) {
    TracedPipe::Square& q = traced_pipe_->square[i];
    const SplitSquarer& sq = *split_sq_[i];
    const Spec y = i == 0 ? spec_select_.q() : split_sq_[i - 1]->q();
    const SplitSquarer::Pieces d = SplitSquarer::pieces(y), pieces = sq.pieces_q();
    q.x = static_cast<uint32_t>(SplitSquarer::Split::Factor(y));
    q.lo_d = static_cast<uint32_t>(d.lo);
    q.hi_d = static_cast<uint32_t>(d.hi);
    q.lo_q = static_cast<uint32_t>(pieces.lo);
    q.hi_q = static_cast<uint32_t>(pieces.hi);
    // The flags and j beside the stage's input (after stage 9 + 2i), then
    // beside its pieces: {range_err, valid, j, y}.
    const int at = fmt::kQuadStages[1] - 1 + 2 * i;
    const JField j_q = j_.q(kJCopiesPipelined + 2 * i), j_in_q = j_.q(kJCopiesPipelined + 1 + 2 * i);
    q.in_d = static_cast<uint32_t>(packed<uint64_t>(
        {{y, fmt::kOutBits}, {j_q, j_bits}, {v.valid[at], 1}, {v.range[at], 1}}));
    q.y_in_q = static_cast<uint32_t>(sq.y_in_q());
    q.j_in_q = static_cast<uint32_t>(j_in_q);
    q.valid_in_q = v.valid[at + 1];
    q.range_err_in_q = v.range[at + 1];
    q.in_q = static_cast<uint32_t>(packed<uint64_t>(
        {{q.y_in_q, fmt::kOutBits}, {q.j_in_q, j_bits}, {q.valid_in_q, 1}, {q.range_err_in_q, 1}}));
    const SplitSquarer::Joined joined = MulJoin<fmt::kOutFrac>::eval(pieces);
    q.sq = joined;
    q.sq_half = SplitSquarer::plus_half(joined);
    q.rnd = static_cast<uint32_t>(SplitSquarer::rounded(sq.y_in_q(), SplitSquarer::plus_half(joined)));
    q.y_o = static_cast<uint32_t>(sq.joined(pieces, sq.y_in_q(), j_in_q));
  }
}

namespace {

// The lines beside the datapath, and j's in g_j.
void trace_lines(const Tracer& tr, const TracedPipe& t, int word_bits, int squarings) {
  const std::string g = "g_pipe.";
  tr.flag(t.n_loaded, {g + "n_loaded", g + "n_loaded_q.q_o", g + "n_loaded_q.q"});
  tr.flag(t.range_err_n, {g + "range_err_n", g + "range_err_line_q.d_i"});
  tr.flag(t.valid_q1, {g + "valid_line_q.d_i"});
  tr.u32(t.c_q, fmt::kRg2Bits, {g + "c_line_q.d_i", g + "add1.c_i"});
  tr.wide(t.c_line, {g + "c_line", g + "c_line_q.q_o", g + "c_line_q.q"});
  tr.u32(t.a_q, word_bits, {g + "a_line_q.d_i"});
  tr.u64(t.a_line, 2 * word_bits, {g + "a_line", g + "a_line_q.q_o", g + "a_line_q.q"});
  tr.u32(t.valid_line, 7, {g + "valid_line", g + "valid_line_q.q_o", g + "valid_line_q.q"});
  tr.u32(t.range_err_line, 7,
         {g + "range_err_line", g + "range_err_line_q.q_o", g + "range_err_line_q.q"});
  tr.u32(t.c_q5, fmt::kRg2Bits, {g + "c_q5", g + "add2.c_i"});
  tr.u32(t.a_q4, word_bits, {g + "a_q4"});
  tr.u32(t.a4_field, kAWordBits, {g + "mul2.a_i"});
  if (squarings == 0) return;
  const int j_bits = kJBits(squarings);
  const std::string gj = g + "g_j.";
  tr.u32(t.j_d, j_bits, {gj + "j_q.d_i"});
  tr.u32(t.j_line, 3 * j_bits, {gj + "j_line", gj + "j_q.q_o", gj + "j_q.q"});
  tr.u32(t.j_q7, j_bits, {gj + "j_q7"});
}

// Stages 2 .. 5: ADD1, MUL1's pieces and their join in two stages, MUL2's
// pieces.
void trace_products(const Tracer& tr, const TracedPipe& t) {
  const std::string g = "g_pipe.";
  tr.u32(t.e_d, fmt::kRg2Bits, {g + "e_d", g + "add1.e_o", g + "e_q.d_i"});
  tr.u32(t.e_q2, fmt::kRg2Bits, {g + "e_q2", g + "e_q.q_o", g + "e_q.q"});
  tr.u32(t.mul1_x, fmt::kCosFrac, {g + "mul1.x_i"});
  tr.u32(t.mul1_y, fmt::kCosFrac, {g + "mul1.y_i"});
  constexpr int kLo = fmt::kCosFrac + kPieceSplit, kHi = 2 * fmt::kCosFrac - kPieceSplit;
  tr.u32(t.m_lo_d, kLo, {g + "m_lo_d", g + "mul1.lo_o", g + "m_lo_q.d_i"});
  tr.u32(t.m_lo_q3, kLo, {g + "m_lo_q3", g + "m_lo_q.q_o", g + "m_lo_q.q", g + "mul1_join.lo_i"});
  tr.u32(t.m_hi_d, kHi, {g + "m_hi_d", g + "mul1.hi_o", g + "m_hi_q.d_i"});
  tr.u32(t.m_hi_q3, kHi, {g + "m_hi_q3", g + "m_hi_q.q_o", g + "m_hi_q.q", g + "mul1_join.hi_i"});
  constexpr int kLow = kJoinLowBits + 1, kTop = kJoinTopBits;
  tr.u32(t.join_d.low, kLow, {g + "m_low_d", g + "mul1_join.low_o", g + "m_low_q.d_i"});
  tr.u32(t.join_q.low, kLow,
         {g + "m_low_q4", g + "m_low_q.q_o", g + "m_low_q.q", g + "mul1_select.low_i"});
  tr.u32(t.join_d.top0, kTop, {g + "m_top0_d", g + "mul1_join.top0_o", g + "m_top0_q.d_i"});
  tr.u32(t.join_q.top0, kTop,
         {g + "m_top0_q4", g + "m_top0_q.q_o", g + "m_top0_q.q", g + "mul1_select.top0_i"});
  tr.u32(t.join_d.top1, kTop, {g + "m_top1_d", g + "mul1_join.top1_o", g + "m_top1_q.d_i"});
  tr.u32(t.join_q.top1, kTop,
         {g + "m_top1_q4", g + "m_top1_q.q_o", g + "m_top1_q.q", g + "mul1_select.top1_i"});
  tr.u32(t.m, fmt::kDiffBits, {g + "m", g + "mul1_select.prod_o", g + "mul2.m_i"});
  const char* const piece[4] = {"p00", "p01", "p10", "p11"};
  for (int i = 0; i < 4; ++i) {
    const int bits = i % 2 == 0 ? kPieceLowBits : kPieceHighBits;
    const std::string name = piece[i];
    tr.u32(t.p_d[i], bits, {g + name + "_d", g + "mul2." + name + "_o", g + name + "_q.d_i"});
    tr.u32(t.p_q[i], bits,
           {g + name + "_q5", g + name + "_q.q_o", g + name + "_q.q", g + "add2." + name + "_i"});
  }
}

// Stages 6 .. 9: ADD2's carry-save pair, its chunks, the candidates, the
// one selected.
void trace_add2(const Tracer& tr, const TracedPipe& t) {
  const std::string g = "g_pipe.";
  tr.u64(t.w, kProdBits, {g + "add2.w"});
  tr.u64(t.row1.sum, kProdBits, {g + "add2.s1"});
  tr.u64(t.row1.carry, kProdBits, {g + "add2.k1"});
  tr.u64(t.d6.sum, kProdBits, {g + "sum_d", g + "add2.sum_o", g + "sum_q.d_i"});
  tr.u64(t.d6.carry, kProdBits, {g + "carry_d", g + "add2.carry_o", g + "carry_q.d_i"});
  tr.u64(t.q6.sum, kProdBits, {g + "sum_q6", g + "sum_q.q_o", g + "sum_q.q", g + "add2_chunks.sum_i"});
  tr.u64(t.q6.carry, kProdBits,
         {g + "carry_q6", g + "carry_q.q_o", g + "carry_q.q", g + "add2_chunks.carry_i"});
  tr.flag(t.chunks_d.l0_fit, {g + "l0_fit", g + "add2_chunks.l0_fit_o"});
  tr.flag(t.chunks_q.l0_fit, {g + "add2_resolve.l0_fit_i"});
  for (int f = 0; f < 7; ++f) {
    const std::string name = kChunkFields[f].name;
    tr.u32(t.chunks_d.fields[f], kChunkFields[f].bits, {g + name, g + "add2_chunks." + name + "_o"});
    tr.u32(t.chunks_q.fields[f], kChunkFields[f].bits, {g + "add2_resolve." + name + "_i"});
  }
  tr.u64(t.chunks_d.packed, kChunksBits, {g + "chunks_q.d_i"});
  tr.u64(t.chunks_q.packed, kChunksBits, {g + "chunks_q7", g + "chunks_q.q_o", g + "chunks_q.q"});
  const TracedCandidates& d = t.candidates_d;
  const TracedCandidates& q = t.candidates_q;
  tr.flag(d.carry, {g + "carry", g + "add2_resolve.carry_o"});
  tr.u32(d.neg, 2, {g + "neg", g + "add2_resolve.neg_o"});
  tr.u32(d.bits0, fmt::kOutBits, {g + "bits0", g + "add2_resolve.bits0_o"});
  tr.u32(d.bits1, fmt::kOutBits, {g + "bits1", g + "add2_resolve.bits1_o"});
  tr.u64(d.packed, kCandidatesBits, {g + "candidates_q.d_i"});
  tr.u64(q.packed, kCandidatesBits,
         {g + "candidates_q8", g + "candidates_q.q_o", g + "candidates_q.q"});
  tr.flag(q.carry, {g + "spec_select.carry_i"});
  tr.u32(q.neg, 2, {g + "spec_select.neg_i"});
  tr.u32(q.bits0, fmt::kOutBits, {g + "spec_select.bits0_i"});
  tr.u32(q.bits1, fmt::kOutBits, {g + "spec_select.bits1_i"});
  tr.u32(t.bits, fmt::kOutBits, {g + "spec_select.bits"});
  tr.u32(t.spec_in, fmt::kOutBits, {g + "spec_select.spec_o"});
}

// Each squaring stage's halves: g_split of the RTL's g_sq[i], which the
// SystemC model names sq<i> (docs/waveforms.md).
void trace_squares(const Tracer& tr, const TracedPipe& t, int squarings) {
  const int j_bits = kJBits(squarings);
  constexpr int kLo = fmt::kOutFrac + kPieceSplit, kHi = 2 * fmt::kOutFrac - kPieceSplit;
  for (int i = 0; i < squarings; ++i) {
    const TracedPipe::Square& q = t.square[i];
    const std::string b = "sq" + std::to_string(i + 1) + ".g_split.";
    const std::string join = b + "square_join.";
    tr.u32(q.x, fmt::kOutFrac, {b + "square_split.x_i", b + "square_split.y_i"});
    tr.u32(q.lo_d, kLo, {b + "lo_d", b + "square_split.lo_o", b + "lo_reg.d_i"});
    tr.u32(q.lo_q, kLo, {b + "lo_q", b + "lo_reg.q_o", b + "lo_reg.q", join + "lo_i", join + "mul.lo_i"});
    tr.u32(q.hi_d, kHi, {b + "hi_d", b + "square_split.hi_o", b + "hi_reg.d_i"});
    tr.u32(q.hi_q, kHi, {b + "hi_q", b + "hi_reg.q_o", b + "hi_reg.q", join + "hi_i", join + "mul.hi_i"});
    tr.u32(q.in_d, fmt::kOutBits + j_bits + 2, {b + "in_reg.d_i"});
    tr.u32(q.in_q, fmt::kOutBits + j_bits + 2, {b + "in_q", b + "in_reg.q_o", b + "in_reg.q"});
    tr.u32(q.y_in_q, fmt::kOutBits, {b + "y_in_q", join + "y_i"});
    tr.u32(q.j_in_q, j_bits, {b + "j_in_q", join + "j_i"});
    tr.flag(q.valid_in_q, {b + "valid_in_q"});
    tr.flag(q.range_err_in_q, {b + "range_err_in_q"});
    tr.u64(q.sq, 2 * fmt::kOutFrac, {join + "sq", join + "mul.prod_o"});
    tr.u64(q.sq_half, 2 * fmt::kOutFrac + 1, {join + "sq_half"});
    tr.u32(q.rnd, fmt::kOutBits, {join + "rnd"});
    tr.u32(q.y_o, fmt::kOutBits, {join + "y_o"});
  }
}

}  // namespace

void BrdfBlock::trace_pipe(sc_core::sc_trace_file* tf, const std::string& s) {
  if (!traced_pipe_) traced_pipe_ = std::make_unique<TracedPipe>();
  update_traced_pipe(stages());
  const Tracer tr(tf, s);
  trace_lines(tr, *traced_pipe_, kAWordBits + kJBits(squarings_), squarings_);
  trace_products(tr, *traced_pipe_);
  trace_add2(tr, *traced_pipe_);
  trace_squares(tr, *traced_pipe_, squarings_);
}

}  // namespace brdf::sc
