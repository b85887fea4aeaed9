// The parts of the paper's Fig. 1 as SystemC modules without ports: each holds
// its registers and offers member functions that the top's one SC_METHOD calls
// in pipeline order, so parts exchange values by plain calls and no delta
// cycle or signal update lies between them (about twice as fast as parts
// joined by sc_signals).
//
// This is the project's second implementation of the datapath: every part
// computes in SystemC's bit-accurate datatypes, and each value's type is its
// register or wire in rtl/ (the widths below, written from format.h): a
// value assigned to a narrower type keeps its low bits, as a part-select
// does. Part-selects (range(), operator[]) are avoided on purpose: SystemC
// takes their proxies from one global pool, which is slow and not
// thread-safe, and the exhaustive check runs the parts on every core. It
// shares with the golden model only the formats and the PROM image, never
// its arithmetic: nothing here includes brdf/fixed.h or brdf/squarings.h, so
// a fault in either shows as a mismatch against this model (ctest
// sc_exhaustive.*, docs/mutation.md).
//
// A register part has eval(inputs), a pure function giving the value its
// register loads; comb(inputs), which stores eval's result as the next value;
// tick(), which loads it (every cycle, valid or not, as the RTL); and
// reset(), which clears it to 0. Combinational parts (Add1, Add2) have only
// eval(). The exhaustive check calls the same eval()s without the kernel.
// Parts with one register of type T take its tick(), reset() and q() from
// RegisterPart<T>.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/format.h"
#include "brdf/prom_image.h"

namespace brdf::sc {

// The PROM's a field: UQ10.14. The model's widths are types, fixed when it
// is compiled: it takes images of format.h's default a format (any k).
inline constexpr int kAWordBits = fmt::kAWordDefault;
inline constexpr int kAFracBits = fmt::kAFracDefault;
// The j field above a, at its widest (k = kMaxSquarings).
inline constexpr int kJBitsMax = fmt::squarings_j_bits(fmt::kMaxSquarings);
inline constexpr int kPromWordBits = kAWordBits + kJBitsMax;
// MUL2's product and ADD2's sum: SQ23.46 in 1 + 24 + 31 = 56 bits.
inline constexpr int kProdBits = fmt::kProdBits(kAWordBits);
// ADD2 aligns c to the product's binary point; CLAMP shifts back by as much.
inline constexpr int kAlignShift = kAFracBits + fmt::kCosFrac;
// The squarer's exact y^2: UQ2.32.
inline constexpr int kSquareBits = 2 * fmt::kOutBits;

using NCode = sc_dt::sc_uint<fmt::kNBits>;       // n_i, RG1
using CosCode = sc_dt::sc_int<fmt::kCosBits>;    // cos_i: SQ1.16
using C = sc_dt::sc_uint<fmt::kRg2Bits>;         // RG2: UQ1.16, 0 .. 1.0
using PromWord = sc_dt::sc_uint<kPromWordBits>;  // j above a
using AWord = sc_dt::sc_uint<kAWordBits>;        // a: UQ10.14
using JField = sc_dt::sc_uint<kJBitsMax>;        // j: 0 .. k
using Sq = sc_dt::sc_uint<fmt::kSqBits>;         // MUL1: c^2, UQ2.32
using Diff = sc_dt::sc_int<fmt::kDiffBits>;      // ADD1: c^2 - c, SQ0.32 in 31 bits
using Prod = sc_dt::sc_int<kProdBits>;           // MUL2, ADD2: SQ23.46
using Spec = sc_dt::sc_uint<fmt::kOutBits>;      // CLAMP, squarers: UQ1.16
using Square = sc_dt::sc_uint<kSquareBits>;      // a squarer's y^2, UQ2.32

// A part with one output register: comb() stores the next value with
// set_next(), tick() loads it, reset() clears both to 0 (T{}: a register
// of several fields, as the pipelined block's, clears every one).
template <typename T>
class RegisterPart : public sc_core::sc_module {
 public:
  explicit RegisterPart(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  void tick() { q_ = d_; }
  void reset() { d_ = q_ = T{}; }
  T q() const { return q_; }

 protected:
  void set_next(T d) { d_ = d; }

 private:
  T d_{}, q_{};
};

// RG1: the exponent n (addresses the PROM directly) and the range flag.
class Rg1 : public sc_core::sc_module {
 public:
  explicit Rg1(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  static bool range_error(NCode n) { return n < fmt::kNMin || n > fmt::kNMax; }
  void comb(NCode n_in) {
    n_d_ = n_in;
    range_d_ = range_error(n_in);
  }
  void tick() {
    n_q_ = n_d_;
    range_q_ = range_d_;
  }
  void reset() {
    n_d_ = n_q_ = 0;
    range_d_ = range_q_ = false;
  }
  NCode n_q() const { return n_q_; }
  bool range_q() const { return range_q_; }

 private:
  NCode n_d_ = 0, n_q_ = 0;
  bool range_d_ = false, range_q_ = false;
};

// RG2: cos_i saturated to [0, 1.0]: negative gives 0, 1.0 and above give
// 1.0, else the code fits UQ1.16 as it is. Its register is written out, not
// a RegisterPart: the source mutant of RG2's reset value (docs/mutation.md)
// changes this reset alone.
class Rg2 : public sc_core::sc_module {
 public:
  explicit Rg2(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  static C eval(CosCode cos) {
    if (cos < 0) return 0;
    if (cos >= fmt::kCosOne) return C(fmt::kCosOne);
    return C(cos);
  }
  void comb(CosCode cos) { c_d_ = eval(cos); }
  void tick() { c_q_ = c_d_; }
  void reset() { c_d_ = c_q_ = 0; }
  C q() const { return c_q_; }

 private:
  C c_d_ = 0, c_q_ = 0;
};

// The PROM with its synchronous read register: word <= PROM[RG1]. It takes
// an image already read by load_checked_prom and refuses one that failed
// that check, is not of the model's a format, or does not have exactly
// kPromDepth words of the declared width. Its fields: a in the low
// kAWordBits bits, j (0 .. k) above it.
class Prom : public RegisterPart<PromWord> {
 public:
  Prom(const sc_core::sc_module_name& name, const LoadedProm& image);
  PromWord eval(NCode address) const { return words_[address]; }
  static AWord a_field(PromWord word) { return AWord(word); }  // the low bits
  static JField j_field(PromWord word) { return JField(word >> kAWordBits); }
  void comb(NCode address) { set_next(eval(address)); }
  int squarings() const { return squarings_; }

 private:
  std::array<PromWord, fmt::kPromDepth> words_{};
  int squarings_ = 0;
};

// Multiplier 1 and its register: c^2, exact.
class Mul1 : public RegisterPart<Sq> {
 public:
  using RegisterPart::RegisterPart;
  static Sq eval(C c) { return Sq(c * c); }
  void comb(C c) { set_next(eval(c)); }
};

// Adder 1 (combinational): c^2 - c, c aligned to c^2's 32 fraction bits.
// The difference lies in [-1/4, 0], so the 31 bits of Diff hold it exactly;
// the full difference needs one bit more than c^2.
class Add1 : public sc_core::sc_module {
 public:
  explicit Add1(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  static Diff eval(Sq sq, C c) {
    using Full = sc_dt::sc_int<fmt::kSqBits + 1>;
    const Full full = Full(sq) - (Full(c) << fmt::kCosFrac);
    return Diff(full);
  }
};

// Multiplier 2 and its register: a * (c^2 - c), a zero-extended to signed.
class Mul2 : public RegisterPart<Prod> {
 public:
  using RegisterPart::RegisterPart;
  static Prod eval(AWord a, Diff diff) {
    using ASigned = sc_dt::sc_int<kAWordBits + 1>;  // a, zero-extended
    return Prod(ASigned(a) * diff);
  }
  void comb(AWord a, Diff diff) { set_next(eval(a, diff)); }
};

// Adder 2 (combinational): prod + c and the rounding half in one operand.
// c aligned to the product's binary point has zeros below it, so the half
// (the bit just below the output's LSB) is set by an OR, as the RTL's
// concatenation {c, 1, 0...} does.
class Add2 : public sc_core::sc_module {
 public:
  explicit Add2(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  static Prod c_and_half(C c) {
    return (Prod(c) << kAlignShift) | (Prod(1) << (kAlignShift - 1));
  }
  static Prod eval(Prod prod, C c) { return Prod(prod + c_and_half(c)); }
};

// The output register spec: the sum's 17 bits from the output's LSB up, or
// 0 when the sum is negative (the clamp).
class Clamp : public RegisterPart<Spec> {
 public:
  using RegisterPart::RegisterPart;
  static Spec eval(Prod sum) {
    if (sum < 0) return 0;
    return Spec(sum >> kAlignShift);
  }
  void comb(Prod sum) { set_next(eval(sum)); }
};

// One squaring stage (rtl/brdf_square.v in a block sq<stage> of
// brdf_block.v) and its output register: y^2 + 1/2 LSB, its bits from the
// LSB up, when j >= stage; else y. y <= 1.0 keeps y^2 + 1/2 below 2^33.
class Squarer : public RegisterPart<Spec> {
 public:
  Squarer(const sc_core::sc_module_name& name, int stage)
      : RegisterPart(name), stage_(static_cast<unsigned>(stage)) {}
  static Square squared(Spec y) { return Square(y * y); }
  static Square plus_half(Square sq) {
    return Square(sq + (Square(1) << (fmt::kOutFrac - 1)));
  }
  static Spec rounded(Square sq_half) { return Spec(sq_half >> fmt::kOutFrac); }
  Spec eval(Spec y, JField j) const {
    return j >= stage_ ? rounded(plus_half(squared(y))) : y;
  }
  void comb(Spec y, JField j) { set_next(eval(y, j)); }

 private:
  unsigned stage_;
};

// The pipeline copies that travel beside the datapath (valid, range flag,
// RG2, j; in the pipelined block also the PROM word and n_loaded, and a
// squaring stage's y): N registers in a row, out() is the last.
template <typename T, int N>
class Delay : public sc_core::sc_module {
  static_assert(N >= 1);

 public:
  explicit Delay(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  void comb(T in) { in_ = in; }
  void tick() {
    for (int i = N - 1; i > 0; --i) q_[i] = q_[i - 1];
    q_[0] = in_;
  }
  void reset() {
    in_ = T{};
    q_.fill(T{});
  }
  T q(int stage) const { return q_[stage]; }  // stage 0 = first copy
  T out() const { return q_[N - 1]; }

 private:
  T in_{};
  std::array<T, N> q_{};
};

}  // namespace brdf::sc
