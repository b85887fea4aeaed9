// The segmented quadratic (docs/seg.md): cos^n as a quadratic in
// u = n (1 - cos), one of eight segments of u, each with its own
// coefficients, shared by groups of n where n is large. The bit-exact
// specification that rtl/brdf_seg.v and the SystemC BrdfSeg reproduce, one
// function per stage, with its formats, its PROM and its fit.
//
// Why u: t^n = (1 - u/n)^n tends to e^-u as n grows, so one set of
// coefficients in u serves every large n of a group; n < 64 each have
// their own. The segment boundaries are fixed in u (multiples of 1/8), so
// selecting one is a compare of x = n (1 - c)'s top bits with constants.
//
//   RG       n' = n mapped to 1..1000, s = 2^16 - c (UQ1.16),   range flag
//   ADDR     x = n' * (s mod 2^16)                               UQ10.16, 26 bits
//            seg = #{i in 1..7 : x >= X_i}, tail = x >= X_8
//            v = ((x - X_seg) >> 1) mod 2^16                     UQ1.15 (u - U_seg)
//            address = set(n') * 8 + seg; the PROM word is read
//            zero = c == 0 or tail, one = c == 1.0
//   MUL1     qm = (Bm << 13) - A v   mod 2^32                    UQ1.31
//   MUL2     P = (C << 28) - qm v + 2^29                         SQ3.46, 50 bits
//            spec = 1.0 if one, else 0 if zero, else clamp(P >> 30, 0, 1.0)
//
// The PROM word holds C (UQ1.18) in its low 19 bits, Bm (the magnitude of
// the linear coefficient, UQ1.18) above it and A (the square coefficient,
// UQ0.16) on top: p(v) = C - Bm v + A v^2, v = u - U_seg. The fit makes
// every segment non-increasing and every segment start no higher than the
// previous segment's end, so the unit is monotonic in cos (seg_table checks
// it); the flags give exactly 0 and 1.0 at the ends for any PROM content.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/pow_unit.h"

namespace brdf::seg {

// --- Formats --------------------------------------------------------------

inline constexpr int kSegments = 8;
inline constexpr int kSegBits = 3;
// The boundaries U_0 .. U_8 in units of 1/8 of u; u >= U_8 (7.5) gives 0.
inline constexpr int kBoundaryShift = 13;  // X_i = U_i * 2^16 = K_i << 13
inline constexpr std::array<uint32_t, kSegments + 1> kBoundaries{0, 3, 6, 10, 15, 22, 31, 44, 60};
inline constexpr int kSBits = fmt::kCosFrac;       // s mod 2^16 feeds the multiplier
inline constexpr int kXBits = fmt::kNBits + kSBits;  // 26: 1000 * 65535 < 2^26
inline constexpr int kVShift = 1;
inline constexpr int kVBits = 16;  // UQ1.15: every segment is at most 2.0 wide
inline constexpr int kVFrac = fmt::kCosFrac - kVShift;
// n < kExactSets has a set of its own; above, a group is n's leading one
// and the kGroupBits bits below it.
inline constexpr int kExactSets = 64;
inline constexpr int kGroupBits = 3;
inline constexpr int kSetBits = 7;  // 64 + 4 * 8 = 96 sets
inline constexpr int kSets = 96;
inline constexpr int kAddrBits = kSetBits + kSegBits;  // 10
inline constexpr int kPromDepth = 1 << kAddrBits;
// The word's fields, low to high.
inline constexpr int kCFrac = 18, kCBits = 19;  // UQ1.18
inline constexpr int kBFrac = 18, kBBits = 19;  // UQ1.18, the magnitude
inline constexpr int kAFrac = 16, kABits = 16;  // UQ0.16
inline constexpr int kWordBits = kCBits + kBBits + kABits;  // 54
// MUL1: qm in units of 2^-(kAFrac + kVFrac) = 2^-31.
inline constexpr int kQFrac = kAFrac + kVFrac;
inline constexpr int kQBits = 32;
inline constexpr int kBShift = kQFrac - kBFrac;  // 13
// MUL2: P in units of 2^-(kQFrac + kVFrac) = 2^-46, 50 bits signed.
inline constexpr int kPFrac = kQFrac + kVFrac;
inline constexpr int kPBits = 50;
inline constexpr int kCShift = kPFrac - kCFrac;      // 28
inline constexpr int kOutShift = kPFrac - fmt::kOutFrac;  // 30
// RG, ADDR (the PROM read), MUL1, MUL2.
inline constexpr int kLatency = 4;

// U_i as a real number.
constexpr double boundary_u(int i) { return kBoundaries[static_cast<size_t>(i)] / 8.0; }
constexpr uint64_t mask(int bits) { return bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1; }

// --- The PROM ---------------------------------------------------------------

struct Coeffs {
  uint32_t a = 0, bm = 0, c = 0;
};
inline uint64_t pack(const Coeffs& k) {
  return uint64_t{k.c} | uint64_t{k.bm} << kCBits | uint64_t{k.a} << (kCBits + kBBits);
}
inline Coeffs unpack(uint64_t word) {
  Coeffs k;
  k.c = static_cast<uint32_t>(word & mask(kCBits));
  k.bm = static_cast<uint32_t>((word >> kCBits) & mask(kBBits));
  k.a = static_cast<uint32_t>((word >> (kCBits + kBBits)) & mask(kABits));
  return k;
}

// The set of n (1..1000): n below kExactSets, else 64 + 8 (e - 6) + m, e
// n's leading one and m the kGroupBits bits below it.
constexpr uint32_t set_of(uint32_t n) {
  if (n < kExactSets) return n;
  int e = 0;
  while ((n >> (e + 1)) != 0) ++e;
  const uint32_t m = (n >> (e - kGroupBits)) & mask(kGroupBits);
  return kExactSets + static_cast<uint32_t>(e - 6) * (1u << kGroupBits) + m;
}
// The n of a set, lowest and highest (1..1000); an empty range, lo > hi,
// for set 0.
struct NRange {
  int lo = 1, hi = 0;
};
NRange n_range(int set);

// The PROM image: kPromDepth words, address set * 8 + seg; segments that
// no n of the set reaches, and set 0, hold 0.
std::vector<uint64_t> seg_table();
// Empty, or why the table does not give a monotonic unit (one line naming
// set, segment and the condition): every segment non-increasing over its
// v (A (2 vmax - 1) <= Bm << 13), and every segment's start at most the
// previous one's end.
std::string check_seg_table(const std::vector<uint64_t>& table);

// The fit before quantization of one set's segment (docs/seg.md): p(v) =
// c - bm v + a v^2 in u units, and its weighted minimax error against the
// set's representative n, relative on segment 0, absolute on the others.
struct RealFit {
  double a = 0, bm = 0, c = 0, error = 0;
  bool used = false;
};
RealFit fit_segment(int set, int seg);

// --- The stages, bit-exact ---------------------------------------------------

// RG: n mapped as brdf_block's PROM maps it; s = 2^16 - c.
inline uint32_t map_n(uint32_t n_bits) { return pow::map_n(n_bits & mask(fmt::kNBits)); }
inline uint32_t one_minus(uint32_t c) { return static_cast<uint32_t>(fmt::kCosOne) - c; }

struct Addressed {
  uint32_t address = 0;
  uint32_t v = 0;
  bool zero = false, one = false;
};
inline Addressed address_stage(uint32_t n, uint32_t s) {
  const uint32_t x = n * (s & static_cast<uint32_t>(mask(kSBits)));
  const uint32_t top = x >> kBoundaryShift;
  uint32_t seg = 0;
  for (int i = 1; i < kSegments; ++i) seg += top >= kBoundaries[static_cast<size_t>(i)];
  Addressed r;
  r.address = set_of(n) << kSegBits | seg;
  r.v = static_cast<uint32_t>(((x - (kBoundaries[seg] << kBoundaryShift)) >> kVShift) &
                              mask(kVBits));
  r.zero = s == static_cast<uint32_t>(fmt::kCosOne) || top >= kBoundaries[kSegments];
  r.one = s == 0;
  return r;
}
inline uint32_t mul1_stage(uint32_t a, uint32_t bm, uint32_t v) {
  return static_cast<uint32_t>(((uint64_t{bm} << kBShift) - uint64_t{a} * v) & mask(kQBits));
}
inline uint32_t mul2_stage(uint32_t qm, uint32_t v, uint32_t c, bool zero, bool one) {
  if (one) return fmt::kOutOne;
  if (zero) return 0;
  const int64_t p = (static_cast<int64_t>(c) << kCShift) - static_cast<int64_t>(uint64_t{qm} * v) +
                    (int64_t{1} << (kOutShift - 1));
  const int64_t y = p >> kOutShift;  // arithmetic: floor
  return static_cast<uint32_t>(std::clamp<int64_t>(y, 0, fmt::kOutOne));
}

// From n in 1..1000 and the saturated c (0 .. 2^16).
inline uint32_t seg_spec(const std::vector<uint64_t>& table, uint32_t n, uint32_t c) {
  const Addressed ad = address_stage(n, one_minus(c));
  const Coeffs k = unpack(table[ad.address]);
  return mul2_stage(mul1_stage(k.a, k.bm, ad.v), ad.v, k.c, ad.zero, ad.one);
}

struct SegResult {
  uint32_t spec = 0;
  bool range_err = false;
};
// The whole unit from the raw n_i and cos_i bits.
inline SegResult seg_unit(const std::vector<uint64_t>& table, uint32_t n_bits, uint32_t cos_bits) {
  const uint32_t n = n_bits & static_cast<uint32_t>(mask(fmt::kNBits));
  const uint32_t c = fixed::rg2_saturate(fixed::decode_cos(cos_bits));
  return {seg_spec(table, map_n(n), c), fixed::range_error(n)};
}

// --- The real model -----------------------------------------------------------

// The PROM's coefficients in real arithmetic at t (0 <= t <= 1): no
// truncation of v, no rounding of the output, the same flags and clamp.
// The model that docs/seg.md's certified bound covers.
double seg_real(const std::vector<uint64_t>& table, int n, double t);

}  // namespace brdf::seg
