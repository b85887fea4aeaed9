// The parts of the paper's Fig. 1 as SystemC modules without ports: each holds
// its registers and offers member functions that the top's one SC_METHOD calls
// in pipeline order, so parts exchange values by plain calls and no delta
// cycle or signal update lies between them (conventions.md: twice as fast as
// parts joined by sc_signals).
//
// A register part has comb(inputs), which computes its next value from the
// current register outputs of its sources, tick(), which loads it (every
// cycle, valid or not, as the RTL), and reset(), which clears it to 0.
// Combinational parts (Add1, Add2) have only eval(); the others' eval()
// gives the combinational value their register would load (for waveforms). The arithmetic of each
// part is the one function of brdf/fixed.h for that part; what this model adds
// is the structure: which register holds what, at which width, when.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"

namespace brdf::sc {

// A register of `bits` bits keeps only those bits, as hardware does; the
// golden model then catches any value that would not fit.
constexpr uint64_t wrap_unsigned(uint64_t v, int bits) {
  return bits >= 64 ? v : v & ((uint64_t{1} << bits) - 1);
}
constexpr int64_t wrap_signed(int64_t v, int bits) {
  if (bits >= 64) return v;
  const uint64_t sign = uint64_t{1} << (bits - 1);
  const uint64_t field = static_cast<uint64_t>(v) & ((sign << 1) - 1);
  return static_cast<int64_t>(field ^ sign) - static_cast<int64_t>(sign);
}

// RG1: the exponent n (addresses the PROM directly) and the range flag.
class Rg1 : public sc_core::sc_module {
 public:
  explicit Rg1(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  void comb(uint32_t n_in) {
    n_d_ = static_cast<uint32_t>(wrap_unsigned(n_in, fmt::kNBits));
    range_d_ = fixed::range_error(n_d_);
  }
  void tick() {
    n_q_ = n_d_;
    range_q_ = range_d_;
  }
  void reset() {
    n_d_ = n_q_ = 0;
    range_d_ = range_q_ = false;
  }
  uint32_t n_q() const { return n_q_; }
  bool range_q() const { return range_q_; }

 private:
  uint32_t n_d_ = 0, n_q_ = 0;
  bool range_d_ = false, range_q_ = false;
};

// RG2: cos_i decoded (SQ1.16) and saturated to [0, 1.0], held as UQ1.16.
class Rg2 : public sc_core::sc_module {
 public:
  explicit Rg2(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  void comb(uint32_t cos_bits) {
    c_d_ = static_cast<uint32_t>(
        wrap_unsigned(fixed::rg2_saturate(fixed::decode_cos(cos_bits)), fmt::kRg2Bits));
  }
  void tick() { c_q_ = c_d_; }
  void reset() { c_d_ = c_q_ = 0; }
  uint32_t q() const { return c_q_; }

 private:
  uint32_t c_d_ = 0, c_q_ = 0;
};

// The PROM with its synchronous read register: a <= PROM[RG1]. It takes an
// image already read by load_checked_prom and refuses one that failed that
// check or does not have exactly kPromDepth words of the declared width.
class Prom : public sc_core::sc_module {
 public:
  Prom(const sc_core::sc_module_name& name, const LoadedProm& image);
  uint32_t word(uint32_t address) const { return words_[address & (fmt::kPromDepth - 1)]; }
  void comb(uint32_t address) { a_d_ = word(address); }
  void tick() { a_q_ = a_d_; }
  void reset() { a_d_ = a_q_ = 0; }
  uint32_t q() const { return a_q_; }
  const PromFormat& format() const { return format_; }

 private:
  std::array<uint32_t, fmt::kPromDepth> words_{};
  PromFormat format_;
  uint32_t a_d_ = 0, a_q_ = 0;
};

// Multiplier 1 and its register: c^2, UQ2.32.
class Mul1 : public sc_core::sc_module {
 public:
  explicit Mul1(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  static uint64_t eval(uint32_t c) { return wrap_unsigned(fixed::mul1(c), fmt::kSqBits); }
  void comb(uint32_t c) { sq_d_ = eval(c); }
  void tick() { sq_q_ = sq_d_; }
  void reset() { sq_d_ = sq_q_ = 0; }
  uint64_t q() const { return sq_q_; }

 private:
  uint64_t sq_d_ = 0, sq_q_ = 0;
};

// Adder 1 (combinational): c^2 - c in kDiffBits signed bits.
class Add1 : public sc_core::sc_module {
 public:
  explicit Add1(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {}
  static int64_t eval(uint64_t sq, uint32_t c) {
    return wrap_signed(fixed::add1(sq, c), fmt::kDiffBits);
  }
};

// Multiplier 2 and its register: a * (c^2 - c), a zero-extended to signed.
class Mul2 : public sc_core::sc_module {
 public:
  Mul2(const sc_core::sc_module_name& name, int a_word_bits)
      : sc_core::sc_module(name), prod_bits_(fmt::kProdBits(a_word_bits)) {}
  int64_t eval(uint32_t a, int64_t diff) const {
    return wrap_signed(fixed::mul2(a, diff), prod_bits_);
  }
  void comb(uint32_t a, int64_t diff) { prod_d_ = eval(a, diff); }
  void tick() { prod_q_ = prod_d_; }
  void reset() { prod_d_ = prod_q_ = 0; }
  int64_t q() const { return prod_q_; }

 private:
  int prod_bits_;
  int64_t prod_d_ = 0, prod_q_ = 0;
};

// Adder 2 (combinational): prod + c aligned + the rounding half, same width.
class Add2 : public sc_core::sc_module {
 public:
  Add2(const sc_core::sc_module_name& name, const PromFormat& f)
      : sc_core::sc_module(name), a_frac_(f.frac_bits), sum_bits_(fmt::kProdBits(f.word_bits)) {}
  int64_t eval(int64_t prod, uint32_t c) const {
    return wrap_signed(fixed::add2(prod, c, a_frac_), sum_bits_);
  }

 private:
  int a_frac_, sum_bits_;
};

// Round (the shift) and clamp at 0 into the output register spec, UQ1.16.
class Clamp : public sc_core::sc_module {
 public:
  Clamp(const sc_core::sc_module_name& name, int a_frac)
      : sc_core::sc_module(name), a_frac_(a_frac) {}
  uint32_t eval(int64_t sum) const {
    return static_cast<uint32_t>(wrap_unsigned(fixed::clamp_out(sum, a_frac_), fmt::kOutBits));
  }
  void comb(int64_t sum) { spec_d_ = eval(sum); }
  void tick() { spec_q_ = spec_d_; }
  void reset() { spec_d_ = spec_q_ = 0; }
  uint32_t q() const { return spec_q_; }

 private:
  int a_frac_;
  uint32_t spec_d_ = 0, spec_q_ = 0;
};

// One squaring stage (rtl/brdf_square.v in a block sq<stage> of
// brdf_block.v) and its output register: y squared and rounded
// (fixed::square_stage) when j >= stage, else y, UQ1.16.
class Square : public sc_core::sc_module {
 public:
  Square(const sc_core::sc_module_name& name, int stage)
      : sc_core::sc_module(name), stage_(static_cast<uint32_t>(stage)) {}
  uint32_t eval(uint32_t y, uint32_t j) const {
    return static_cast<uint32_t>(
        wrap_unsigned(j >= stage_ ? fixed::square_stage(y) : y, fmt::kOutBits));
  }
  void comb(uint32_t y, uint32_t j) { y_d_ = eval(y, j); }
  void tick() { y_q_ = y_d_; }
  void reset() { y_d_ = y_q_ = 0; }
  uint32_t q() const { return y_q_; }

 private:
  uint32_t stage_;
  uint32_t y_d_ = 0, y_q_ = 0;
};

// The pipeline copies that travel beside the datapath (valid, range flag,
// RG2, j): N registers in a row, out() is the last.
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
