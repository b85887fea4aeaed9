#include "brdf/accuracy.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "brdf/coeff.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/shading.h"

namespace brdf {
namespace {

// Largest f over [lo, hi]: the best of `grid` evenly spaced points, then a
// golden-section search in the two intervals around it (f is smooth there).
std::pair<double, double> maximise(const std::function<double(double)>& f, double lo, double hi,
                                   int grid) {
  double best_t = lo, best = f(lo);
  const double step = (hi - lo) / grid;
  for (int i = 1; i <= grid; ++i) {
    const double t = i == grid ? hi : lo + i * step;
    const double v = f(t);
    if (v > best) best = v, best_t = t;
  }
  double a = std::max(lo, best_t - step), b = std::min(hi, best_t + step);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 80; ++it) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (f(x1) > f(x2)) b = x2; else a = x1;
  }
  const double t = 0.5 * (a + b), v = f(t);
  return v > best ? std::pair{t, v} : std::pair{best_t, best};
}

}  // namespace

ErrorFigures double_model_errors(double n, double ordinate, int grid) {
  const double a = a_of_n(n);
  const auto rel = [&](double t) {
    const double ideal = ideal_spec(t, n);
    return std::fabs(quadratic_clamped(t, a) - ideal) / ideal;
  };
  const auto abs = [&](double t) { return std::fabs(quadratic_clamped(t, a) - ideal_spec(t, n)); };
  ErrorFigures e;
  const double t_lo = std::pow(ordinate, 1.0 / n);
  std::tie(e.worst_rel_t, e.worst_rel) = maximise(rel, t_lo, 1.0, grid);
  std::tie(e.worst_abs_t, e.worst_abs) = maximise(abs, 0.0, 1.0, grid);
  return e;
}

ErrorFigures fixed_model_errors(int n, uint32_t a_word, int a_frac, double ordinate) {
  ErrorFigures e;
  for (int32_t code = 0; code <= fmt::kCosOne; ++code) {
    const double t = std::ldexp(code, -fmt::kCosFrac);
    const double ideal = ideal_spec(t, n);
    const double got = std::ldexp(fixed::spec(a_word, static_cast<uint32_t>(code), a_frac),
                                  -fmt::kOutFrac);
    const double abs = std::fabs(got - ideal);
    if (abs > e.worst_abs) e.worst_abs = abs, e.worst_abs_t = t;
    if (ideal >= ordinate && abs / ideal > e.worst_rel) e.worst_rel = abs / ideal, e.worst_rel_t = t;
  }
  return e;
}

namespace {

template <typename PerN>
RangeFigures range_errors(int n_lo, int n_hi, PerN per_n) {
  RangeFigures r;
  r.n_lo = n_lo, r.n_hi = n_hi;
  for (int n = n_lo; n <= n_hi; ++n) {
    const ErrorFigures e = per_n(n);
    if (e.worst_rel >= r.worst.worst_rel) {
      r.worst.worst_rel = e.worst_rel, r.worst.worst_rel_t = e.worst_rel_t, r.worst_rel_n = n;
    }
    if (e.worst_abs >= r.worst.worst_abs) {
      r.worst.worst_abs = e.worst_abs, r.worst.worst_abs_t = e.worst_abs_t, r.worst_abs_n = n;
    }
  }
  return r;
}

}  // namespace

RangeFigures double_range_errors(int n_lo, int n_hi, double ordinate) {
  return range_errors(n_lo, n_hi, [&](int n) { return double_model_errors(n, ordinate); });
}

RangeFigures fixed_range_errors(int n_lo, int n_hi, const std::vector<uint32_t>& prom, int a_frac,
                                double ordinate) {
  return range_errors(n_lo, n_hi,
                      [&](int n) { return fixed_model_errors(n, prom.at(n), a_frac, ordinate); });
}

}  // namespace brdf
