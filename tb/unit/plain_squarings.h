// The squarings fit and the error sweep as first written: every point of
// the grid at every bisection step, every function value computed on the
// spot. model/golden prunes the bisection and caches the grids; these plain
// versions are what its results must equal bit for bit (tb/unit) and what
// its speed is measured against (tb/bench).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/shading.h"
#include "brdf/squarings.h"

namespace brdf::plain {

// The bisection of model/golden/squarings.cpp without pruning, on the same
// grid (1025 points evenly in ln t^n over [ln 0.56, 0]), with at most
// `iterations` steps.
inline double fit_a(int n, int j, int iterations = 64) {
  std::vector<double> t, x;
  const double ln_o = std::log(kPaperOrdinate);
  for (int i = 0; i <= 1024; ++i) {
    t.push_back(std::exp(ln_o * i / 1024 / n));
    x.push_back(ideal_spec(t.back(), n));
  }
  const auto above_below = [&](double a) {
    double above = 0.0, below = 0.0;
    for (size_t i = 0; i < t.size(); ++i) {
      const double d = (squared_quadratic(t[i], a, j) - x[i]) / x[i];
      above = std::max(above, d), below = std::max(below, -d);
    }
    return std::pair{above, below};
  };
  if (const auto [above, below] = above_below(0.0); !(above > below)) return 0.0;
  double lo = 0.0, hi = n + 1.0;
  for (int it = 0; it < iterations && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    const auto [above, below] = above_below(mid);
    (above > below ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// error_sweep.h's maximisation with f evaluated at every grid point: the
// first best of grid + 1 points, then 60 golden-section steps around it.
inline std::pair<double, double> maximise(const std::function<double(double)>& f, int grid) {
  std::vector<double> v;
  for (int i = 0; i <= grid; ++i) v.push_back(f(static_cast<double>(i) / grid));
  const auto best_i = std::max_element(v.begin(), v.end()) - v.begin();
  const double best_p = static_cast<double>(best_i) / grid, best = v[best_i];
  double lo = std::max(0.0, best_p - 1.0 / grid), hi = std::min(1.0, best_p + 1.0 / grid);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 60; ++it) {
    const double p1 = hi - g * (hi - lo), p2 = lo + g * (hi - lo);
    const bool left = f(p1) > f(p2);
    (left ? hi : lo) = left ? p2 : p1;
  }
  const double p = 0.5 * (lo + hi), at_p = f(p);
  return at_p > best ? std::pair{p, at_p} : std::pair{best_p, best};
}

inline ErrorFigures errors(const std::function<double(double)>& y, double n) {
  const int grid = 2048;
  const double ln_o = std::log(kPaperOrdinate);
  const auto t_rel = [&](double s) { return std::exp(s * ln_o / n); };
  const auto [s, r] = maximise(
      [&](double s) {
        const double t = t_rel(s), x = ideal_spec(t, n);
        return std::fabs(y(t) - x) / x;
      },
      grid);
  const auto abs_t = [&](double t) { return std::fabs(y(t) - ideal_spec(t, n)); };
  const auto t_of_u = [&](double u) { return std::pow(u, 1.0 / n); };
  const auto [p1, a1] = maximise(abs_t, grid);
  const auto [p2, a2] = maximise([&](double u) { return abs_t(t_of_u(u)); }, grid);
  ErrorFigures e;
  e.worst_rel = r, e.worst_rel_t = t_rel(s);
  if (a1 >= a2)
    e.worst_abs = a1, e.worst_abs_t = p1;
  else
    e.worst_abs = a2, e.worst_abs_t = t_of_u(p2);
  return e;
}


// fit_all_squarings(k_max) the plain way: a, then its figures, per (n, j).
inline double fit_all(int k_max) {
  double sum = 0.0;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n)
    for (int j = 0; j <= k_max; ++j) {
      const double a = fit_a(n, j);
      sum += a + errors([&](double t) { return squared_quadratic(t, a, j); }, n).worst_rel;
    }
  return sum;
}

}  // namespace brdf::plain
