// The log2/exp2 pow unit: cos^n computed as a GPU's special-function units
// do, pow(t, n) = 2^(-n * (-log2 t)), with table lookup and polynomial
// interpolation for log2 and exp2. The bit-exact specification that
// rtl/brdf_pow.v reproduces, one function per stage, with its
// configurations, its tables and its error bound; docs/pow.md derives every
// width and the bound.
//
//   RG1/RG2  n, range flag; c = saturate(cos_i)       UQ1.16, as brdf_block
//   NORM     c = 2^(16 - lz) * (1 + f / 2^16)           lz 0..16, f UQ0.16
//   LOG2     Y ~ log2(1 + f), segment i = f >> R_L      UQ0.F_L (+1 for 1.0)
//            L = lz * 2^F_L - Y  ~ -log2 t              UQ5.F_L
//   MUL      P = n' * L  (n' = n mapped to 1..1000)     UQ14.F_L, exact
//   RND      Q = round(P / 2^(F_L - G)), I = Q >> G,    UQ14.G
//            g = Q mod 2^G
//   EXP2     D ~ 1 - 2^(-g), segment j = g >> R_E       UQ0.F_E
//            m = 2^F_E - D  ~ 2^(-g)                    UQ1.F_E, (1/2, 1]
//   OUT      spec = round(m * 2^(16 - F_E - I)), 0 for c = 0 or I >= 18
//
// Both tables hold an increasing concave function on [0, 1), log2(1 + x)
// and 1 - 2^(-x), as segments that meet the function at both ends and the
// middle: one interpolator (interpolate) serves both. Every segment ends
// exactly where the next begins, so each stage, and the unit, is monotonic.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom.h"

namespace brdf::pow {

namespace detail {
// The low `bits` bits set.
constexpr uint64_t mask(int bits) { return bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1; }
}  // namespace detail

// One precision of the unit. The RTL parameters of rtl/brdf_pow.v have the
// same names in UpperCamelCase (Degree, Log2Index, ...).
struct PowConfig {
  const char* id;    // "lin5", ...: rom/pow/<id>_log2.hex, <id>_exp2.hex
  int degree;        // interpolation degree, 1 or 2, of both tables
  int log2_index;    // S_L: fraction bits of f that index the log2 table
  int log2_frac;     // F_L: fraction bits of L and of the log2 table
  int exp2_in_frac;  // G: fraction bits of g, to which P is rounded
  int exp2_index;    // S_E: fraction bits of g that index the exp2 table
  int exp2_frac;     // F_E: fraction bits of m and of the exp2 table
  int latency;       // clock edges from inputs to outputs in the RTL
};

// The configurations, cheapest first: the one list that promgen, the
// tests, the exhaustive run and the cost sweep take.
const std::vector<PowConfig>& pow_configs();
// nullptr when there is no configuration of that id.
const PowConfig* find_pow_config(const std::string& id);
// The configuration `which` names, or every one for "all"; empty and error
// set to "--pow: no configuration '<which>'; expected all or <ids>" when it
// names none (the tools' --pow).
std::vector<PowConfig> pow_configs_named(const std::string& which, std::string& error);
// An empty string when cfg is a valid configuration (widths in range, the
// coefficient words at most 64 bits); otherwise why not, one line.
std::string check_pow_config(const PowConfig& cfg);

// The RTL's pipeline depth (rtl/brdf_pow.v, LATENCY): every configuration.
inline constexpr int kPowLatency = 10;
// NORM's f: the 16 fraction bits below c's leading one.
inline constexpr int kMantBits = fmt::kCosFrac;
// I at or above this gives 0: 2^-18 is below half an output LSB.
inline constexpr int kZeroShift = fmt::kOutFrac + 2;

// A table of 2^index segments, one word per segment: c0 in the low c0_bits,
// c1 above it, c2 (degree 2 only) above that. All unsigned: c2 is the
// magnitude of the (negative) square coefficient.
struct TableFields {
  int index = 0;  // index bits (S): 2^S words
  int rem = 0;    // bits of the input below the index (R): x = r / 2^R
  int frac = 0;   // fraction bits of the value (F)
  int degree = 1;
  int c0_bits = 0;  // UQ0.F: the function at the segment's start
  int c1_bits = 0;  // UQ.F: the linear coefficient
  int c2_bits = 0;  // UQ.F: the magnitude of the square coefficient, 0 for degree 1
  int word_bits() const { return c0_bits + c1_bits + c2_bits; }
  int depth() const { return 1 << index; }
};
inline TableFields log2_fields(const PowConfig& cfg) {
  TableFields tf;
  tf.index = cfg.log2_index;
  tf.rem = kMantBits - cfg.log2_index;
  tf.frac = cfg.log2_frac;
  tf.degree = cfg.degree;
  tf.c0_bits = cfg.log2_frac;                                             // log2(1 + x) < 1
  tf.c1_bits = cfg.log2_frac - cfg.log2_index + 1;                        // ~ h / ln 2 < 2h
  tf.c2_bits = cfg.degree == 2 ? cfg.log2_frac - 2 * cfg.log2_index : 0;  // ~ h^2 / (2 ln 2) < h^2
  return tf;
}
inline TableFields exp2_fields(const PowConfig& cfg) {
  TableFields tf;
  tf.index = cfg.exp2_index;
  tf.rem = cfg.exp2_in_frac - cfg.exp2_index;
  tf.frac = cfg.exp2_frac;
  tf.degree = cfg.degree;
  tf.c0_bits = cfg.exp2_frac - 1;               // 1 - 2^-x < 1/2
  tf.c1_bits = cfg.exp2_frac - cfg.exp2_index;  // ~ h ln 2 < h
  tf.c2_bits =
      cfg.degree == 2 ? cfg.exp2_frac - 2 * cfg.exp2_index - 1 : 0;  // ~ h^2 ln^2 2 / 2 < h^2 / 2
  return tf;
}

// Bits of the intermediate values (docs/pow.md).
inline constexpr int kLzBits = 5;  // lz: 0 .. 16
int l_bits(const PowConfig& cfg);  // L: UQ5.F_L
int p_bits(const PowConfig& cfg);  // P: UQ14.F_L
int q_bits(const PowConfig& cfg);  // Q: UQ14.G
int m_bits(const PowConfig& cfg);  // m: UQ1.F_E

// The two tables of one configuration, from double arithmetic (docs/pow.md):
//   C0[i] = round(F(i / N) * 2^F), and the exact F(1) * 2^F for i = N
//   degree 2: C2 = round(-2 (F(x_i) - 2 F(x_i + h/2) + F(x_i+1)) * 2^F)
//   C1 = C0[i + 1] - C0[i] + C2
// round to nearest, ties away from zero (std::llround).
struct PowTables {
  std::vector<uint64_t> log2;  // log2(1 + x)
  std::vector<uint64_t> exp2;  // 1 - 2^(-x)
};
PowTables pow_tables(const PowConfig& cfg);
// Empty, or why a table is not what the fields and the monotonicity need
// (a coefficient too wide, C1 < 2 C2): one line naming table and segment.
std::string check_pow_tables(const PowConfig& cfg, const PowTables& t);

// The coefficients of one word.
struct Segment {
  uint64_t c0 = 0, c1 = 0, c2 = 0;
};
inline Segment unpack(const TableFields& tf, uint64_t word) {
  Segment s;
  s.c0 = word & detail::mask(tf.c0_bits);
  s.c1 = (word >> tf.c0_bits) & detail::mask(tf.c1_bits);
  s.c2 = tf.c2_bits == 0 ? 0 : (word >> (tf.c0_bits + tf.c1_bits)) & detail::mask(tf.c2_bits);
  return s;
}
inline uint64_t pack(const TableFields& tf, const Segment& s) {
  uint64_t w = s.c0 | s.c1 << tf.c0_bits;
  if (tf.c2_bits > 0) w |= s.c2 << (tf.c0_bits + tf.c1_bits);
  return w;
}

// --- The stages, bit-exact -------------------------------------------------

// n as the unit uses it: 0 as 1, above 1000 as 1000 (brdf_block's PROM map).
inline uint32_t map_n(uint32_t n) {
  return static_cast<uint32_t>(
      prom_n_of_address(static_cast<int>(std::min<uint32_t>(n, fmt::kPromDepth))));
}

// NORM: c (0 .. 2^16) = 2^(16 - lz) (1 + f / 2^16); zero for c = 0 (then lz
// and f are 0).
struct Normalised {
  uint32_t lz = 0;
  uint32_t f = 0;
  bool zero = false;
};
inline Normalised normalise(uint32_t c) {
  Normalised nm;
  if (c == 0) {
    nm.zero = true;
    return nm;
  }
  uint32_t lz = 0;
  while (((c << lz) & (1u << kMantBits)) == 0) ++lz;
  nm.lz = lz;
  nm.f = (c << lz) & ((1u << kMantBits) - 1);
  return nm;
}

// One segment evaluated at x = r / 2^R, rounded once, half up:
//   degree 1: c0 + floor((c1 r + 2^(R-1)) / 2^R)
//   degree 2: c0 + floor((c1 r 2^R - c2 r^2 + 2^(2R-1)) / 2^(2R))
inline uint64_t interpolate(const TableFields& tf, const Segment& s, uint64_t r) {
  const int R = tf.rem;
  if (tf.degree == 1) return s.c0 + ((s.c1 * r + (uint64_t{1} << (R - 1))) >> R);
  // c1 r 2^R >= c2 r^2 for r <= 2^R, since c1 >= 2 c2: no negative sum.
  const uint64_t num = ((s.c1 * r) << R) - s.c2 * r * r + (uint64_t{1} << (2 * R - 1));
  return s.c0 + (num >> (2 * R));
}
// The table's value at input u (index bits above rem bits).
inline uint64_t table_value(const TableFields& tf, const std::vector<uint64_t>& table, uint64_t u) {
  const Segment s = unpack(tf, table[static_cast<size_t>(u >> tf.rem)]);
  return interpolate(tf, s, u & detail::mask(tf.rem));
}

// LOG2: L = lz * 2^F_L - Y(f), Y = the log2 table at f.
inline uint64_t log2_stage(const PowConfig& cfg, const std::vector<uint64_t>& table,
                           const Normalised& nm) {
  const uint64_t y = table_value(log2_fields(cfg), table, nm.f);
  return (uint64_t{nm.lz} << cfg.log2_frac) - y;
}
// MUL: P = n' L, exact.
inline uint64_t mul_stage(uint32_t n_mapped, uint64_t l) { return uint64_t{n_mapped} * l; }
// RND: Q = round(P / 2^(F_L - G)), half up.
inline uint64_t round_stage(const PowConfig& cfg, uint64_t p) {
  const int drop = cfg.log2_frac - cfg.exp2_in_frac;
  return (p + (uint64_t{1} << (drop - 1))) >> drop;
}
// EXP2: m = 2^F_E - D(g), g the low G bits of Q.
inline uint64_t exp2_stage(const PowConfig& cfg, const std::vector<uint64_t>& table, uint64_t q) {
  const uint64_t d = table_value(exp2_fields(cfg), table, q & detail::mask(cfg.exp2_in_frac));
  return (uint64_t{1} << cfg.exp2_frac) - d;
}
// OUT: spec = round(m 2^(16 - F_E - I)) with I = Q >> G, half up; 0 when
// zero or I >= kZeroShift.
inline uint32_t out_stage(const PowConfig& cfg, uint64_t m, uint64_t q, bool zero) {
  const uint64_t i = q >> cfg.exp2_in_frac;
  if (zero || i >= kZeroShift) return 0;
  const int s = cfg.exp2_frac + static_cast<int>(i) - fmt::kOutFrac;  // >= 1
  return static_cast<uint32_t>((m + (uint64_t{1} << (s - 1))) >> s);
}

struct PowResult {
  uint32_t spec = 0;
  bool range_err = false;
};
// The same from the saturated cos code c (0 .. 2^16) and n in 1..1000.
inline uint32_t pow_spec(const PowConfig& cfg, const PowTables& t, uint32_t c, uint32_t n) {
  const Normalised nm = normalise(c);
  const uint64_t q = round_stage(cfg, mul_stage(n, log2_stage(cfg, t.log2, nm)));
  return out_stage(cfg, exp2_stage(cfg, t.exp2, q), q, nm.zero);
}

// The whole unit from the raw n_i and cos_i bits.
inline PowResult pow_unit(const PowConfig& cfg, const PowTables& t, uint32_t n_bits,
                          uint32_t cos_bits) {
  const uint32_t n = n_bits & ((1u << fmt::kNBits) - 1);
  const uint32_t c = fixed::rg2_saturate(fixed::decode_cos(cos_bits));
  return {pow_spec(cfg, t, c, map_n(n)), fixed::range_error(n)};
}

// The same unit, bit for bit pow_unit, for a loop over every code (the
// exhaustive run, the accuracy figures): the log2 stage, a function of c
// alone, computed once for every c, and the exp2 table's segments
// unpacked once; the exp2 and output stages are exp2_stage's and
// out_stage's arithmetic on them (tb/unit/pow_unit_test.cpp checks the two
// equal at every code).
class PowEvaluator {
 public:
  PowEvaluator(const PowConfig& cfg, PowTables tables);
  const PowConfig& config() const { return cfg_; }
  const PowTables& tables() const { return t_; }
  // From the saturated c (0 .. 2^16) and n in 1..1000.
  uint32_t spec(uint32_t c, uint32_t n) const {
    const uint64_t q = round_stage(cfg_, mul_stage(n, l_[c]));
    const uint64_t g = q & g_mask_;
    const uint64_t m = m_one_ - interpolate(exp2_, seg_[g >> exp2_.rem], g & r_mask_);
    return out_stage(cfg_, m, q, c == 0);
  }
  PowResult operator()(uint32_t n_bits, uint32_t cos_bits) const {
    const uint32_t n = n_bits & ((1u << fmt::kNBits) - 1);
    return {spec(fixed::rg2_saturate(fixed::decode_cos(cos_bits)), map_n(n)),
            fixed::range_error(n)};
  }

 private:
  PowConfig cfg_;
  PowTables t_;
  TableFields exp2_;
  uint64_t g_mask_, r_mask_, m_one_;
  std::vector<uint64_t> l_;   // log2_stage at every c
  std::vector<Segment> seg_;  // the exp2 table, unpacked
};

// --- The error bound (docs/pow.md) ------------------------------------------

// |Y / 2^F_L - log2(1 + f)| at f, and for every f: the interpolation error
// at f's place in its segment (Lagrange's remainder with the derivative's
// largest magnitude on the segment, at its start), and its largest over
// every segment, plus the coefficients' and the final rounding.
double log2_error_bound(const PowConfig& cfg, uint32_t f);
double log2_error_bound(const PowConfig& cfg);
// |m / 2^F_E - 2^(-g)| for every g.
double exp2_error_bound(const PowConfig& cfg);
// The bound on |spec - t^n 2^16| in output LSBs at the cos code c (1 .. 2^16) and n
// in 1..1000: 1/2 + 2^16 (t^n (2^(n EL(c) + EP) - 1) + EE), EP = 2^-(G+1).
double error_bound_lsb(const PowConfig& cfg, uint32_t c, int n);
// Its maximum over the codes of one n, and over every n (the configuration's).
double error_bound_lsb(const PowConfig& cfg, int n);
double error_bound_lsb(const PowConfig& cfg);

}  // namespace brdf::pow
