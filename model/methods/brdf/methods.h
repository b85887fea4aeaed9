// The other ways to compute cos^n, beside the paper's quadratic: each in
// double and in a fixed-point version from the same UQ1.16 cos code c
// (0 .. 2^16, the saturated RG2 value) to a UQ1.16 output, with its formats
// and a bound on its distance from its double version (docs/accuracy.md).
//
// Transcendental function units (log2, exp2, arccos, cos, pow) are modelled
// as correctly rounded to their output format (what a table or CORDIC of
// that width would deliver); everything else is exact integer arithmetic
// with the rounding written out. Every fixed-point version is monotonic
// non-decreasing in c, and stays within [0, 1.0].
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "brdf/prom.h"
#include "brdf/squarings.h"

namespace brdf::methods {

// Exact pow: t^n, and round(t^n * 2^16) (half up). Bound 1/2 LSB: the
// floor any UQ1.16 output can reach.
double pow_double(double t, double n);
uint32_t pow_fixed(uint32_t c, int n);
inline constexpr double kPowBoundLsb = 0.5;

// exp2(n * log2 t), as a GPU's special-function units compute a power:
//   L = round(-log2(c / 2^16) * 2^24)  UQ5.24, 29 bits (L <= 16 for c >= 1)
//   P = n * L                          UQ15.24, 39 bits, exact
//   y = round(2^(16 - P / 2^24))       UQ1.16 (c = 0 gives 0)
// Bound 1/2 + 2^16 (2^(n 2^-25) - 1) LSB: 1.85 LSB at n = 1000.
inline constexpr int kLog2Frac = 24;
uint32_t log2_unit(uint32_t c);                          // L for c in 1 .. 2^16
uint32_t exp2_log2_from_log(uint32_t log2_word, int n);  // y from L
uint32_t exp2_log2_fixed(uint32_t c, int n);
double exp2_log2_double(double t, double n);
double exp2_log2_bound_lsb(int n);

// Schlick's rational approximation t / (n - n t + t), with one divider:
//   d = n (2^16 - c) + c               27 bits (the denominator * 2^16)
//   y = floor((c 2^17 + d) / (2 d))    round(c 2^16 / d), half up
// Exact rounding of the exact quotient: bound 1/2 LSB.
double schlick_double(double t, double n);
uint32_t schlick_fixed(uint32_t c, int n);
inline constexpr double kSchlickBoundLsb = 0.5;

// Lyon's shape (1 - x / 2^k)^(2^k) with x = n (1 - t) (the chord's
// |D|^2 / 2 is exactly 1 - cos): a base, then k squaring stages.
//   p = n (2^16 - c)                   UQ10.16, 27 bits, exact
//   b = max(0, 2^16 - round(p / 2^k))  UQ1.16 (round half up; k = 0: exact)
//   y = k times fixed::square_stage(b)
// Bound (2^k - 1/2) LSB for k >= 1 (the base's 1/2 doubled per stage, plus
// each stage's 1/2), 0 for k = 0.
double lyon_double(double t, double n, int k);
uint32_t lyon_fixed(uint32_t c, int n, int k);
double lyon_bound_lsb(int k);
// Lyon's k chosen by the range of n: the largest k <= 3 with 2^k <= n.
int lyon_k_of_n(int n);

// The paper's reference [4]: cos^k(sqrt(n / k) * gamma), gamma = arccos t,
// k = 1, 2, 4, 8 (k = 1 is cos(sqrt(n) gamma), exact for n = 1); the argument is clamped at pi/2
// (where cos reaches 0), so that the even power does not rise again.
//   g  = round(arccos(c / 2^16) * 2^20)  UQ1.20, 21 bits (arccos unit)
//   s  = round(sqrt(n / k) * 2^16)       UQ5.16, 21 bits (a PROM per n)
//   th = round(s g / 2^16)               UQ6.20, 26 bits (product UQ6.36)
//   u  = th >= ceil(pi/2 2^20) ? 0 : round(cos(th / 2^20) * 2^16)  UQ1.16
//   y  = log2(k) times fixed::square_stage(u)
// Bound 2^m e0 + (2^m - 1)/2 LSB, m = log2 k, e0 = 1/2 + pi/4 + (s/2^16 + 1)/32
// (the angle's three roundings, through |d cos| <= |d th|).
inline constexpr int kAngleFrac = 20;
inline constexpr int kScaleFrac = 16;
uint32_t acos_unit(uint32_t c);
uint32_t ref4_scale(int n, int k);
uint32_t ref4_from_angle(uint32_t gamma, uint32_t scale, int k);
uint32_t ref4_fixed(uint32_t c, int n, int k);
double ref4_double(double t, double n, int k);
double ref4_bound_lsb(int n, int k);
// [4]'s k chosen by the range of n: the largest of 1, 2, 4, 8 that is <= n.
int ref4_k_of_n(int n);

// A 256-entry table of t^n per n with linear interpolation, as fixed-function
// GPUs kept one per specular exponent:
//   T[i] = round((i / 256)^n * 2^16), i = 0 .. 255   UQ0.16; T[256] = 1.0 implied
//   i = c >> 8, f = c & 255                          index, UQ0.8 weight
//   y = T[i] + ((T[i+1] - T[i]) f + 128) >> 8        UQ1.16
// The double version interpolates the exact samples. Bound 1 LSB (1/2 from
// the entries, 1/2 from the final rounding).
inline constexpr int kTableIndexBits = 8;
std::vector<uint32_t> shine_table(int n);
uint32_t table_fixed(uint32_t c, const std::vector<uint32_t>& table);
double table_double(double t, double n);
inline constexpr double kTableBoundLsb = 1.0;

// One method prepared for one n.
struct MethodAtN {
  std::function<double(double)> value;      // the double version, t in [0, 1]
  std::function<uint32_t(uint32_t)> fixed;  // the fixed-point version of code c
  double bound_lsb = 0.0;                   // documented max |fixed - value * 2^16|
};

struct Method {
  std::string id;        // for CSV columns: "paper", "squarings_k1", "schlick", ...
  std::string name;      // for tables
  std::string hardware;  // what it needs beyond the input register
  std::function<MethodAtN(int n)> at;
};

// Every method of the comparison: the quadratic with k = 0 .. kMaxSquarings
// squarings (plans[k]; the fixed point from the PROM word squarings_word
// gives, so at(n) needs n planned),
// then pow, exp2/log2, Schlick, Lyon k = 1..3 and k per n, [4] k = 2, 4, 8
// and k per n, the table.
std::vector<Method> comparison_methods(const std::vector<SquaringsPlan>& plans,
                                       const PromFormat& f = {});

}  // namespace brdf::methods
