// The accuracy knob: k squaring stages after the paper's quadratic.
//
// With j squarings the block computes clamp(a t^2 + (1 - a) t, 0, 1)^(2^j):
// the quadratic then approximates t^(n / 2^j), whose curve is flatter, and
// each squaring roughly halves the error for large n. A block built with k
// stages lets every n use its own j <= k (the other stages pass the value
// through, so the latency stays 4 + k); a and j come from one PROM word.
// docs/accuracy.md gives the fit criterion, the PROM layout and the
// datapath, and the figures each k reaches.
//
//   k = 0: the paper's block, bit for bit: a(n) by formula (7), the PROM of
//          prom_table(), fixed::spec.
//   k > 0: a fitted per (n, j) by minimax relative error where t^n >= 0.56,
//          j the best of 0..k for that n; PROM word = j << word_bits | a.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom.h"

namespace brdf {

// The stage count and the j field's width are format.h's.
using fmt::kMaxSquarings;
using fmt::squarings_j_bits;

// Width of the whole PROM word of a k-stage block: a's bits, then j's.
constexpr int squarings_word_bits(int k, const PromFormat& f = {}) {
  return f.word_bits + squarings_j_bits(k);
}

// The double model with j squarings: clamp(a t^2 + (1 - a) t, 0, 1)^(2^j),
// t saturated to [0, 1]. The clamp at 0 comes before the squarings, so the
// negative lobe of the quadratic (a > 1) gives 0, not a positive square.
double squared_quadratic(double t, double a, int j);

// a fitted for one (n, j): the a >= 0 that minimises the worst relative
// error of squared_quadratic against t^n where t^n >= kPaperOrdinate, and
// the errors of the double model with that a.
struct SquaringsFit {
  int n = 0;
  int j = 0;
  double a = 0.0;
  ErrorFigures errors;  // of squared_quadratic(t, a, j) against t^n
};

// Bisection on a: raising a lowers the curve at every t, so the largest
// error above t^n falls with a and the largest below rises; the minimax a
// is where they meet (on 1024 points of log t^n in [ln 0.56, 0]).
// errors are then maximised over a fine grid with a local refinement.
SquaringsFit fit_squarings(int n, int j);

// fits[n][j] for n in [kNMin, kNMax] and j in 0..k_max (row 0 and j above
// k_max are left empty). About half a second for k_max = 3: compute once, plan
// every k from it.
using SquaringsFits = std::vector<std::array<SquaringsFit, kMaxSquarings + 1>>;
SquaringsFits fit_all_squarings(int k_max = kMaxSquarings);

// What the PROM of a k-stage block holds for every n: per_n[n] (index 0
// unused) is the fit of the j the table uses; fits must hold j = 0..k. An n
// whose row of fits is empty is left empty (per_n[n].n == 0): a plan of some
// n only, for a quick look; prom_table_squarings needs every n. k = 0 is the paper: j = 0,
// a = a_of_n(n), errors = double_model_errors(n). For k > 0, j is the one
// of 0..k with the smallest worst relative error (ties: the smaller j).
struct SquaringsPlan {
  int k = 0;
  std::vector<SquaringsFit> per_n;
};
SquaringsPlan plan_squarings(int k, const SquaringsFits& fits);

// An empty string when k and f make a valid k-stage PROM (k in
// 0..kMaxSquarings, f valid for prom_table, the whole word at most 31 bits);
// otherwise why not (one line, naming the field).
std::string check_squarings_format(int k, const PromFormat& f);

// The PROM word of one n: round(a * 2^frac_bits), with j above it for k > 0.
// Throws std::logic_error when a does not fit word_bits.
uint32_t squarings_word(int k, const SquaringsFit& fit, const PromFormat& f = {});

// The PROM image of a k-stage block, kPromDepth words, addresses mapped to n
// as prom_table() does (prom_n_of_address). k = 0 returns prom_table(f)
// exactly. Word for k > 0: bits [word_bits-1:0] a = round(a * 2^frac_bits),
// bits [word_bits + squarings_j_bits(k) - 1 : word_bits] j.
// Throws std::invalid_argument unless check_squarings_format(k, f) is empty.
// Fits every (n, j <= k) first: about two seconds for k = 3.
std::vector<uint32_t> prom_table_squarings(int k, const PromFormat& f = {});
// The same from a plan of every n (std::invalid_argument if one is missing).
std::vector<uint32_t> prom_table_squarings(const SquaringsPlan& plan, const PromFormat& f = {});

}  // namespace brdf

namespace brdf::fixed {

// One squaring stage: y in UQ1.16 (0 .. 2^16), y^2 exact in UQ2.32 (34
// bits), rounded to nearest (half up) back to UQ1.16. y <= 2^16 gives at
// most (2^32 + 2^15) >> 16 = 2^16: no saturation needed, and 1.0 stays 1.0.
constexpr uint32_t square_stage(uint32_t y) {
  constexpr uint64_t kHalf = uint64_t{1} << (fmt::kOutFrac - 1);
  return static_cast<uint32_t>((uint64_t{y} * y + kHalf) >> fmt::kOutFrac);
}

// The fields of a k-stage PROM word whose a field is a_word_bits wide.
constexpr uint32_t squarings_a(uint32_t word, int a_word_bits = fmt::kAWordDefault) {
  return word & ((uint32_t{1} << a_word_bits) - 1);
}
constexpr uint32_t squarings_j(uint32_t word, int k, int a_word_bits = fmt::kAWordDefault) {
  return k <= 0 ? 0u : (word >> a_word_bits) & ((uint32_t{1} << squarings_j_bits(k)) - 1);
}

// The whole datapath of a k-stage block from its PROM word and the raw
// cos_i bits: the paper's datapath (spec) on the a field, then stage i of
// 1..k squares when i <= j and passes the value through otherwise (a j
// above k squares in every stage). k = 0 is spec(word, cos_bits) itself.
constexpr uint32_t spec_squarings(int k, uint32_t word, uint32_t cos_bits,
                                  int a_word_bits = fmt::kAWordDefault,
                                  int a_frac = fmt::kAFracDefault) {
  if (k <= 0) return spec(word, cos_bits, a_frac);
  const uint32_t j = squarings_j(word, k, a_word_bits);
  uint32_t y = spec(squarings_a(word, a_word_bits), cos_bits, a_frac);
  for (int i = 1; i <= k; ++i) {
    if (static_cast<uint32_t>(i) <= j) y = square_stage(y);
  }
  return y;
}

// The bound, in output LSBs, on |spec_squarings - squared_quadratic(t, a, j)
// * 2^16| with the exact a the word was rounded from: the quadratic is
// within error_bound_lsb(a_frac) = e0, and a stage turns an error e into at
// most 2e + 1/2 (|y^2 - z^2| = |y - z| (y + z) <= 2 |y - z|, then rounding).
// So 2^j e0 + (2^j - 1) / 2: 1, 2.5, 5.5, 11.5 LSB for j = 0..3 at AF = 14.
constexpr double squarings_error_bound_lsb(int j, int a_frac = fmt::kAFracDefault) {
  const double p = static_cast<double>(1 << j);
  return p * error_bound_lsb(a_frac) + (p - 1.0) / 2.0;
}

}  // namespace brdf::fixed
