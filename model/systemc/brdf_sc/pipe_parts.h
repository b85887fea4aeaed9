// The parts of the pipelined block (rtl/brdf_block.v with Pipeline = 1:
// its g_pipe block and the halves g_split of each squaring stage), in the
// style of parts.h: SystemC datatypes of the RTL's widths, no part-selects,
// each eval() the part's combinational function written from its RTL file
// (rtl/brdf_one_minus.v .. brdf_square_join.v), each register part loading
// its eval() every cycle. Another arithmetic than the paper's parts, with
// the same output bits: c (1 - c) instead of c^2 - c, products in pieces,
// ADD2 as a carry-save pair added in chunks of at most 10 bits, each carry
// out kept as its complement (a chunk's fit bit).
#pragma once

#include <cstdint>

#include "brdf/format.h"
#include "brdf_sc/parts.h"

namespace brdf::sc {

// Bit i of v, by a shift (operator[] takes a proxy from SystemC's pool).
inline bool bit_of(uint64_t v, int i) { return ((v >> i) & 1) != 0; }

// The two sums of a chunk, offset by 2^W: its W bits, and on top the
// complement of its carry out (1 where the sum fits in W bits). [0] for a
// carry in of 0, [1] of 1.
template <int W>
struct ChunkSums {
  sc_dt::sc_uint<W + 1> sum0, sum1;
};

// One chunk of a carry-select adder (brdf_chunk_add.v): 2^W + a + b and
// 2^W + a + b + 1 (mod 2^(W+1)), the second as ({1, a, 1} + {b, 1}) >> 1,
// as the RTL writes it.
template <int W>
struct ChunkAdd {
  static ChunkSums<W> eval(sc_dt::sc_uint<W> a, sc_dt::sc_uint<W> b) {
    constexpr uint64_t kOffset = uint64_t{1} << W;
    const sc_dt::sc_uint<W + 2> with_one =
        ((uint64_t{a} << 1) | 1) + ((uint64_t{b} << 1) | 1) + (kOffset << 1);
    return {sc_dt::sc_uint<W + 1>(kOffset + a + b), sc_dt::sc_uint<W + 1>(with_one >> 1)};
  }
};

// [h]: the bit at `at` of the sum for a carry in of h.
template <int W>
sc_dt::sc_uint<2> bit_pair(const ChunkSums<W>& s, int at) {
  return sc_dt::sc_uint<2>((uint64_t{bit_of(s.sum1, at)} << 1) | bit_of(s.sum0, at));
}

// A product of two F-bit codes in two pieces (brdf_mul_split.v):
// lo = x y[Split-1:0], hi = x y[F-1:Split], x y = lo + hi 2^Split.
inline constexpr int kPieceSplit = 12;
template <int F>
struct ProductPieces {
  sc_dt::sc_uint<F + kPieceSplit> lo;
  sc_dt::sc_uint<2 * F - kPieceSplit> hi;
};

template <int F>
class MulSplit : public RegisterPart<ProductPieces<F>> {
 public:
  using Factor = sc_dt::sc_uint<F>;
  using Pieces = ProductPieces<F>;
  using RegisterPart<Pieces>::RegisterPart;
  static Pieces eval(Factor x, Factor y) {
    using Lo = sc_dt::sc_uint<F + kPieceSplit>;
    using Hi = sc_dt::sc_uint<2 * F - kPieceSplit>;
    return {Lo(x * sc_dt::sc_uint<kPieceSplit>(y)), Hi(x * (y >> kPieceSplit))};
  }
  void comb(Factor x, Factor y) { this->set_next(eval(x, y)); }
};

// The pieces joined in two steps, of which the low PW bits are kept:
// their sum above Split in two chunks side by side (brdf_join_chunks.v),
// the lower one with its fit bit on top, the upper one for either carry
// in; then the upper chunk of the lower one's carry (brdf_join_select.v).
// A squaring stage's join takes both at once (brdf_mul_join.v); MUL1
// registers the chunks between them.
template <int F, int PW>
struct JoinChunksOf {
  static constexpr int kChunk = (2 * F - kPieceSplit) / 2;  // the lower chunk
  static constexpr int kLowBits = kPieceSplit + kChunk;     // below the upper chunk
  static constexpr int kTopBits = PW - kLowBits;
  struct Value {
    sc_dt::sc_uint<kLowBits + 1> low;
    sc_dt::sc_uint<kTopBits> top0, top1;
  };
  static Value eval(const ProductPieces<F>& p) {
    using Chunk = sc_dt::sc_uint<kChunk>;
    using Top = sc_dt::sc_uint<kTopBits>;
    const uint64_t lo_high = p.lo >> kPieceSplit;
    const uint64_t low = (uint64_t{1} << kChunk) + Chunk(lo_high) + Chunk(p.hi);
    // x y < 2^PW: the upper chunk's bits from PW up leave the result.
    const ChunkSums<kTopBits> top =
        ChunkAdd<kTopBits>::eval(Top(lo_high >> kChunk), Top(p.hi >> kChunk));
    return {sc_dt::sc_uint<kLowBits + 1>((low << kPieceSplit) | sc_dt::sc_uint<kPieceSplit>(p.lo)),
            Top(top.sum0), Top(top.sum1)};
  }
  static sc_dt::sc_uint<PW> select(const Value& j) {
    const uint64_t top = bit_of(j.low, kLowBits) ? j.top0 : j.top1;
    return sc_dt::sc_uint<PW>((top << kLowBits) | sc_dt::sc_uint<kLowBits>(j.low));
  }
};

template <int F>
struct MulJoin {
  using Chunks = JoinChunksOf<F, 2 * F>;
  static sc_dt::sc_uint<2 * F> eval(const ProductPieces<F>& p) {
    return Chunks::select(Chunks::eval(p));
  }
};

// m = c (1 - c) in UQ0.2f: at most 1/4, so kDiffBits hold it (m, MUL2's input).
using M = sc_dt::sc_uint<fmt::kDiffBits>;

// ADD1 first (brdf_one_minus.v) and its register e_q2: e = 1.0 - c as
// ~(c - 1) + 1.0, c - 1 as c plus the constant of all ones (one carry
// chain), its complement with the top bit kept (+ 1.0 flips it).
class OneMinus : public RegisterPart<C> {
 public:
  using RegisterPart::RegisterPart;
  static C eval(C c) {
    constexpr int kTop = fmt::kRg2Bits - 1;
    const C c_less_one = C(uint64_t{c} + ((uint64_t{1} << fmt::kRg2Bits) - 1));
    const sc_dt::sc_uint<kTop> below = ~uint64_t{c_less_one};
    return C((uint64_t{bit_of(c_less_one, kTop)} << kTop) | below);
  }
  void comb(C c) { set_next(eval(c)); }
};

// MUL1's pieces joined, first stage (brdf_join_chunks.v), and its registers
// m_low_q4, m_top0_q4, m_top1_q4: of c (1 - c) (kDiffBits hold it; e = 1.0
// has c = 0: 16 bits hold both factors) the low 12 + 10 bits with the
// lower chunk's fit bit on top, and the upper chunk for either carry in.
using Mul1Chunks = JoinChunksOf<fmt::kCosFrac, fmt::kDiffBits>;
using JoinChunks = Mul1Chunks::Value;
inline constexpr int kJoinLowBits = Mul1Chunks::kLowBits;
inline constexpr int kJoinTopBits = Mul1Chunks::kTopBits;

class Mul1Join : public RegisterPart<JoinChunks> {
 public:
  using RegisterPart::RegisterPart;
  static JoinChunks eval(const ProductPieces<fmt::kCosFrac>& p) { return Mul1Chunks::eval(p); }
  void comb(const ProductPieces<fmt::kCosFrac>& p) { set_next(eval(p)); }
};

// The pieces joined, second stage (brdf_join_select.v), in front of MUL2:
// m, the upper chunk of the lower one's carry.
struct JoinSelect {
  static M eval(const JoinChunks& j) { return Mul1Chunks::select(j); }
};

// MUL2 (brdf_mul2_split.v) in four pieces and their registers p00_q5 .. p11_q5:
// a = a_hi 2^H + a_lo, m = m_hi 2^16 + m_lo, pij = a_i m_j.
inline constexpr int kAHalf = kAWordBits / 2;                 // H
inline constexpr int kMLow = 16;                              // m_lo's bits
inline constexpr int kMHigh = fmt::kDiffBits - kMLow;         // m_hi's bits
inline constexpr int kPieceLowBits = kAHalf + kMLow;         // p00, p10
inline constexpr int kPieceHighBits = kAHalf + kMHigh;        // p01, p11
using PieceLow = sc_dt::sc_uint<kPieceLowBits>;
using PieceHigh = sc_dt::sc_uint<kPieceHighBits>;
struct Mul2Pieces {
  PieceLow p00;
  PieceHigh p01;
  PieceLow p10;
  PieceHigh p11;
};

class Mul2Split : public RegisterPart<Mul2Pieces> {
 public:
  using RegisterPart::RegisterPart;
  static Mul2Pieces eval(AWord a, M m) {
    const sc_dt::sc_uint<kAHalf> a_lo(a), a_hi(a >> kAHalf);
    const sc_dt::sc_uint<kMLow> m_lo(m);
    const sc_dt::sc_uint<kMHigh> m_hi(m >> kMLow);
    return {PieceLow(a_lo * m_lo), PieceHigh(a_lo * m_hi), PieceLow(a_hi * m_lo),
            PieceHigh(a_hi * m_hi)};
  }
  void comb(AWord a, M m) { set_next(eval(a, m)); }
};

// ADD2's carry-save pair (brdf_add2_csa.v) and its registers sum_q6, carry_q6:
// sum + carry = c 2^S + 2^(S-1) - a c (1 - c) mod 2^ProdW, the paper's ADD2
// output bit for bit. -P = ~X + ~Y + ~Z + 3, X = p11 2^(H+16) + p00 (no
// overlap), Y = p10 2^H, Z = p01 2^16; two rows of full adders reduce
// W + 3, ~X, ~Y, ~Z to two vectors.
using Vec = sc_dt::sc_uint<kProdBits>;
struct CarrySave {
  Vec sum, carry;
};

class Add2Csa : public RegisterPart<CarrySave> {
 public:
  using RegisterPart::RegisterPart;
  // The carry row of three vectors: the majority, one place up.
  static Vec carries(Vec a, Vec b, Vec c) { return Vec(((a & b) | (a & c) | (b & c)) << 1); }
  static Vec w(C c) { return Vec((uint64_t{c} << kAlignShift) | (uint64_t{1} << (kAlignShift - 1)) | 3); }
  // Row 1: ~x + ~y + ~z as {s1, k1}.
  static CarrySave row1(const Mul2Pieces& p) {
    const Vec nx = ~((uint64_t{p.p11} << (kAHalf + kMLow)) | p.p00);
    const Vec ny = ~(uint64_t{p.p10} << kAHalf);
    const Vec nz = ~(uint64_t{p.p01} << kMLow);
    return {Vec(nx ^ ny ^ nz), carries(nx, ny, nz)};
  }
  // Row 2: s1 + k1 + w.
  static CarrySave eval(const Mul2Pieces& p, C c) {
    const CarrySave r1 = row1(p);
    return {Vec(r1.sum ^ r1.carry ^ w(c)), carries(r1.sum, r1.carry, w(c))};
  }
  void comb(const Mul2Pieces& p, C c) { set_next(eval(p, c)); }
};

// ADD2's chunks (brdf_add2_chunks.v) and their register chunks_q7: of the
// pair's sum only the output bits [S + OutW - 1 : S] and the sign are kept,
// the bits below S for their carry: L0 [9:0] (carry in 0), L1 [19:10],
// L2 [S-1:20] fit bits only; U0 [S+9:S], U1 [S+OutW-1:S+10] sums and fit
// bits; U2 [ProdW-1:S+OutW] its top bit. Each for either carry in; a fit
// bit is the complement of the chunk's carry out.
inline constexpr int kChunkBits = 10;
inline constexpr int kL2Bits = kAlignShift - 2 * kChunkBits;
inline constexpr int kU1Bits = fmt::kOutBits - kChunkBits;
inline constexpr int kU2Bits = kProdBits - kAlignShift - fmt::kOutBits;
struct Chunks {
  bool l0_fit;
  sc_dt::sc_uint<2> l1_fit, l2_fit;  // [h]: no carry out for a carry in of h
  sc_dt::sc_uint<kChunkBits + 1> u0_sum0, u0_sum1;
  sc_dt::sc_uint<kU1Bits + 1> u1_sum0, u1_sum1;
  sc_dt::sc_uint<2> sign;  // [h]: U2's top bit for a carry in of h
};

class Add2Chunks : public RegisterPart<Chunks> {
 public:
  using RegisterPart::RegisterPart;
  static Chunks eval(const CarrySave& cs) {
    const uint64_t s = cs.sum, k = cs.carry;
    const uint64_t l0 = (uint64_t{1} << kChunkBits) + sc_dt::sc_uint<kChunkBits>(s) +
                        sc_dt::sc_uint<kChunkBits>(k);
    const auto l1 = ChunkAdd<kChunkBits>::eval(s >> kChunkBits, k >> kChunkBits);
    const auto l2 = ChunkAdd<kL2Bits>::eval(s >> (2 * kChunkBits), k >> (2 * kChunkBits));
    const auto u0 = ChunkAdd<kChunkBits>::eval(s >> kAlignShift, k >> kAlignShift);
    constexpr int kU1At = kAlignShift + kChunkBits, kU2At = kAlignShift + fmt::kOutBits;
    const auto u1 = ChunkAdd<kU1Bits>::eval(s >> kU1At, k >> kU1At);
    const auto u2 = ChunkAdd<kU2Bits>::eval(s >> kU2At, k >> kU2At);
    return {bit_of(l0, kChunkBits), bit_pair(l1, kChunkBits), bit_pair(l2, kL2Bits), u0.sum0,
            u0.sum1, u1.sum0, u1.sum1, bit_pair(u2, kU2Bits - 1)};
  }
  void comb(const CarrySave& cs) { set_next(eval(cs)); }
};

// ADD2's resolve (brdf_add2_resolve.v) and its register candidates_q8: the
// true carry into bit S from the low chunks' fit bits (a chunk carries
// where it does not fit), and for either value of it the output bits and
// whether the sum is negative.
struct Candidates {
  bool carry;
  sc_dt::sc_uint<2> neg;  // [h]: the sum is negative for a carry h into bit S
  Spec bits0, bits1;
};

class Add2Resolve : public RegisterPart<Candidates> {
 public:
  using RegisterPart::RegisterPart;
  static Candidates eval(const Chunks& ch) {
    const bool carry_10 = !ch.l0_fit;
    const bool carry_20 = !bit_of(ch.l1_fit, carry_10);
    // U0's carry out picks U1's sum, whose carry out picks the sign.
    const uint64_t u1_for0 = bit_of(ch.u0_sum0, kChunkBits) ? ch.u1_sum0 : ch.u1_sum1;
    const uint64_t u1_for1 = bit_of(ch.u0_sum1, kChunkBits) ? ch.u1_sum0 : ch.u1_sum1;
    const sc_dt::sc_uint<2> neg((uint64_t{bit_of(ch.sign, !bit_of(u1_for1, kU1Bits))} << 1) |
                                bit_of(ch.sign, !bit_of(u1_for0, kU1Bits)));
    const uint64_t low_mask = (uint64_t{1} << kChunkBits) - 1;
    return {!bit_of(ch.l2_fit, carry_20), neg, Spec((u1_for0 << kChunkBits) | (ch.u0_sum0 & low_mask)),
            Spec((u1_for1 << kChunkBits) | (ch.u0_sum1 & low_mask))};
  }
  void comb(const Chunks& ch) { set_next(eval(ch)); }
};

// CLAMP of the pipelined block (brdf_spec_select.v) and the output register
// spec_q: the candidate of the true carry, or 0 where that sum is negative.
class SpecSelect : public RegisterPart<Spec> {
 public:
  using RegisterPart::RegisterPart;
  static Spec eval(const Candidates& c) {
    if (bit_of(c.neg, c.carry)) return 0;
    return c.carry ? c.bits1 : c.bits0;
  }
  void comb(const Candidates& c) { set_next(eval(c)); }
};

// One squaring stage of the pipelined block (g_sq[i].g_split): its first
// half's registers, y'^2 in two pieces (y' = y below 1.0) and y beside
// them, then its register y_q: the pieces joined, rounded to nearest as
// the paper's squarer does (brdf_square_join.v), and used when j >= stage.
// y = 1.0 has y' = 0; its square is 1.0.
class SplitSquarer : public RegisterPart<Spec> {
 public:
  using Split = MulSplit<fmt::kOutFrac>;
  using Pieces = Split::Pieces;
  using Joined = sc_dt::sc_uint<2 * fmt::kOutFrac>;
  using Half = sc_dt::sc_uint<2 * fmt::kOutFrac + 1>;
  SplitSquarer(const sc_core::sc_module_name& name, int stage)
      : RegisterPart(name), pieces_("pieces"), y_in_("y_in"), stage_(static_cast<unsigned>(stage)) {}
  static Pieces pieces(Spec y) { return Split::eval(Split::Factor(y), Split::Factor(y)); }
  static Half plus_half(Joined sq) { return Half(uint64_t{sq} + (uint64_t{1} << (fmt::kOutFrac - 1))); }
  static Spec rounded(Spec y, Half sq_half) {
    return bit_of(y, fmt::kOutFrac) ? Spec(fmt::kOutOne) : Spec(sq_half >> fmt::kOutFrac);
  }
  Spec joined(const Pieces& p, Spec y, JField j) const {
    return j >= stage_ ? rounded(y, plus_half(MulJoin<fmt::kOutFrac>::eval(p))) : y;
  }
  // Both halves at once: what the stage's register holds for (y, j).
  Spec eval(Spec y, JField j) const { return joined(pieces(y), y, j); }
  // y: the previous stage's register; j_in: j beside this stage's pieces.
  void comb(Spec y, JField j_in) {
    set_next(joined(pieces_.q(), y_in_.out(), j_in));
    pieces_.comb(Split::Factor(y), Split::Factor(y));
    y_in_.comb(y);
  }
  void tick() {
    RegisterPart::tick();
    pieces_.tick();
    y_in_.tick();
  }
  void reset() {
    RegisterPart::reset();
    pieces_.reset();
    y_in_.reset();
  }
  Pieces pieces_q() const { return pieces_.q(); }
  Spec y_in_q() const { return y_in_.out(); }

 private:
  Split pieces_;
  Delay<Spec, 1> y_in_;
  unsigned stage_;
};

}  // namespace brdf::sc
