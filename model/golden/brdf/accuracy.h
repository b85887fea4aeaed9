// How far the block's output lies from cos^n: the figures the paper's claim
// is stated in (worst relative error where cos^n >= 0.56) and the worst
// absolute error over the whole range.
#pragma once

#include <cstdint>
#include <vector>

namespace brdf {

// The ordinate above which the paper states its relative error (Fig. 3).
inline constexpr double kPaperOrdinate = 0.56;

struct ErrorFigures {
  double worst_rel = 0.0;  // max |approx - t^n| / t^n over t with t^n >= ordinate
  double worst_rel_t = 0.0;
  double worst_abs = 0.0;  // max |approx - t^n| over t in [0, 1]
  double worst_abs_t = 0.0;
};

// The clamped quadratic in double with the exact a(n), against cos^n. The
// relative error is maximised over a grid of `grid` points in t (refined by a
// golden-section search around the best grid point), likewise the absolute.
ErrorFigures double_model_errors(double n, double ordinate = kPaperOrdinate, int grid = 2048);

// The bit-exact datapath with PROM word a_word, over every cos code 0 .. 1.0.
ErrorFigures fixed_model_errors(int n, uint32_t a_word, int a_frac,
                                double ordinate = kPaperOrdinate);

// The worst of each figure over a range of integer n, and where it lies.
struct RangeFigures {
  int n_lo = 0, n_hi = 0;  // inclusive
  ErrorFigures worst;
  int worst_rel_n = 0, worst_abs_n = 0;
};

// For n in [n_lo, n_hi]: the double model, and the fixed one with `prom`.
RangeFigures double_range_errors(int n_lo, int n_hi, double ordinate = kPaperOrdinate);
RangeFigures fixed_range_errors(int n_lo, int n_hi, const std::vector<uint32_t>& prom, int a_frac,
                                double ordinate = kPaperOrdinate);

}  // namespace brdf
