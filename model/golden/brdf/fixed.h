// The bit-exact fixed-point datapath of the block: the arithmetic
// specification that rtl/ and model/systemc/ reproduce bit for bit. One
// function per part of the paper's Fig. 1; docs/arithmetic.md derives every
// width and the error bound.
//
//   RG2  c    = saturate(cos_i) to [0, 1.0]        UQ1.16            17 bits
//   MUL1 sq   = c * c                              UQ2.32            34 bits
//   ADD1 diff = sq - c * 2^16       (c^2 - c)      SQ0.32, [-2^30,0] 31 bits
//   MUL2 prod = a * diff                           SQ(AI).(AF+32)    1+AW+31 bits
//   ADD2 sum  = prod + c * 2^(AF+16) + 2^(AF+15)   (+ c, + 1/2 LSB)  same
//   CLAMP out = sum < 0 ? 0 : sum >> (AF+16)       UQ1.16            17 bits
//
// Every step before the final shift is exact, so the output is the exact
// value a_q*t^2 + (1 - a_q)*t rounded to nearest (ties up) and clamped at 0:
// monotonic in t, never above 1.0 (prod <= 0), within 1/2 + 2^(13 - AF) LSB
// of the clamped quadratic with the exact a.
#pragma once

#include <cstdint>

#include "brdf/format.h"

namespace brdf::fixed {

// The 18 input bits of cos_i as a signed code (two's complement).
constexpr int32_t decode_cos(uint32_t cos_bits) {
  const uint32_t field = cos_bits & ((1u << fmt::kCosBits) - 1);
  constexpr uint32_t kSign = 1u << (fmt::kCosBits - 1);
  return static_cast<int32_t>(field ^ kSign) - static_cast<int32_t>(kSign);
}

// RG2's input: cos <= 0 gives 0, cos >= 1.0 gives exactly 1.0.
constexpr uint32_t rg2_saturate(int32_t cos_code) {
  return cos_code <= 0 ? 0u
                       : cos_code >= fmt::kCosOne ? static_cast<uint32_t>(fmt::kCosOne)
                                                  : static_cast<uint32_t>(cos_code);
}

// n = 0 and n > kNMax raise the range flag (the PROM maps them, see prom.h).
constexpr bool range_error(uint32_t n) { return n < fmt::kNMin || n > fmt::kNMax; }

constexpr uint64_t mul1(uint32_t c) { return uint64_t{c} * c; }

constexpr int64_t add1(uint64_t sq, uint32_t c) {
  return static_cast<int64_t>(sq) - (int64_t{c} << fmt::kCosFrac);
}

constexpr int64_t mul2(uint32_t a_word, int64_t diff) { return int64_t{a_word} * diff; }

// ADD2 adds c aligned to the product's binary point and the rounding half in
// one adder: c has zeros below that point, so the half costs no logic.
constexpr int64_t add2(int64_t prod, uint32_t c, int a_frac) {
  const int shift = a_frac + fmt::kCosFrac;  // product fraction - output fraction
  return prod + (int64_t{c} << shift) + (int64_t{1} << (shift - 1));
}

constexpr uint32_t clamp_out(int64_t sum, int a_frac) {
  return sum < 0 ? 0u : static_cast<uint32_t>(sum >> (a_frac + fmt::kCosFrac));
}

// The whole datapath from the PROM word and the raw cos_i bits.
constexpr uint32_t spec(uint32_t a_word, uint32_t cos_bits, int a_frac = fmt::kAFracDefault) {
  const uint32_t c = rg2_saturate(decode_cos(cos_bits));
  return clamp_out(add2(mul2(a_word, add1(mul1(c), c)), c, a_frac), a_frac);
}

// The bound, in output LSBs, on |spec - quadratic_clamped(t, a(n)) * 2^16|:
// 1/2 for the final rounding, 2^-(AF+1) * max t(1-t) = 2^-(AF+3) for a's.
constexpr double error_bound_lsb(int a_frac) {
  return 0.5 + static_cast<double>(int64_t{1} << fmt::kOutFrac) /
                   static_cast<double>(int64_t{1} << (a_frac + 3));
}

}  // namespace brdf::fixed
