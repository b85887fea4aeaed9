// The number formats, ranges and latency of the block: the one place they are
// defined. The PROM generator, the golden model, the SystemC model and the
// tests read them from here; rtl/brdf_format.vh is generated from this file
// (brdf-promgen --verilog-header) and checked for freshness by ctest.
//
// Q notation: UQm.f is unsigned with m integer and f fraction bits (m + f
// bits); SQm.f is two's complement with a sign bit, m integer and f fraction
// bits (1 + m + f bits).
#pragma once

#include <cstdint>

namespace brdf::fmt {

// RG1: the specular exponent n, an unsigned integer that addresses the PROM.
inline constexpr int kNBits = 10;
inline constexpr int kNMin = 1;     // n = 0 behaves as kNMin, raises range_err
inline constexpr int kNMax = 1000;  // n > kNMax behaves as kNMax, raises range_err
inline constexpr int kPromDepth = 1 << kNBits;

// cos_i: SQ1.16 in 18 bits. RG2 holds it saturated to [0, 1.0]: UQ1.16.
inline constexpr int kCosFrac = 16;
inline constexpr int kCosBits = 2 + kCosFrac;  // sign + 1 integer + fraction
inline constexpr int32_t kCosOne = 1 << kCosFrac;
inline constexpr int kRg2Bits = 1 + kCosFrac;  // UQ1.16: 0 .. kCosOne

// PROM word a(n): UQ10.14 in 24 bits by default (a(1000) = 786.44 < 2^10).
inline constexpr int kAFracDefault = 14;
inline constexpr int kAIntBits = 10;
inline constexpr int kAWordDefault = kAIntBits + kAFracDefault;

// MUL1: c^2, UQ2.32 (34 bits; the value is at most 1.0).
inline constexpr int kSqBits = 2 * kRg2Bits;
inline constexpr int kSqFrac = 2 * kCosFrac;
// ADD1: c^2 - c, SQ0.32 kept in 2*kCosFrac - 1 = 31 bits: the value lies in
// [-1/4, 0], i.e. the code in [-2^30, 0], the most negative 31-bit code.
inline constexpr int kDiffBits = 2 * kCosFrac - 1;
// MUL2: a * (c^2 - c), a zero-extended to signed: SQ.46 in 1 + 24 + 31 = 56 bits.
inline constexpr int kProdBits(int a_word_bits) { return 1 + a_word_bits + kDiffBits; }
inline constexpr int kProdFrac(int a_frac) { return a_frac + kSqFrac; }

// spec_o: UQ1.16 in 17 bits, 0 .. 1.0 (1.0 = 65536).
inline constexpr int kOutFrac = 16;
inline constexpr int kOutBits = 1 + kOutFrac;
inline constexpr uint32_t kOutOne = 1u << kOutFrac;

// The accuracy knob (docs/accuracy.md): k = 0 .. kMaxSquarings squaring
// stages after the clamp, one register each (rtl/brdf_block.v's Squarings).
inline constexpr int kMaxSquarings = 3;

// Bits of the j field (0 .. k) that sits above a in the PROM word of a
// k-stage block: ceil(log2(k + 1)), i.e. 0, 1, 2, 2 for k = 0 .. 3, as the
// RTL's $clog2(Squarings + 1). k = 0 has no field: the paper's word.
constexpr int squarings_j_bits(int k) {
  int bits = 0;
  while ((1 << bits) < k + 1) ++bits;
  return bits;
}

// The block at full speed (docs/pipeline.md, rtl/brdf_block.v's Pipeline):
// 0 is the paper's block; 1 places registers inside the arithmetic, with
// the same output bits.
inline constexpr int kMaxPipeline = 1;

// Clock edges from a sample on the inputs to its result on the outputs.
// The paper's block: RG1/RG2 -> PROM read and MUL1 -> ADD1 and MUL2 ->
// ADD2, round and clamp, then one edge per squaring stage. Pipeline = 1:
// RG1/RG2 -> 1 - c and the PROM read -> MUL1's pieces -> joined -> MUL2's
// pieces -> ADD2 carry-save -> its chunks -> their carries -> the clamped
// output, then two edges per squaring stage (y^2's pieces, then joined).
inline constexpr int kQuadStages[kMaxPipeline + 1] = {4, 9};
inline constexpr int kSquaringStages[kMaxPipeline + 1] = {1, 2};
constexpr int latency(int squarings, int pipeline = 0) {
  return kQuadStages[pipeline] + kSquaringStages[pipeline] * squarings;
}
inline constexpr int kLatency = latency(0);
inline constexpr int kLatencyPipelined = latency(0, 1);
inline constexpr int kLatencyMax = latency(kMaxSquarings, kMaxPipeline);

}  // namespace brdf::fmt
