#include "brdf/error_sweep.h"

#include <algorithm>
#include <utility>

#include "brdf/shading.h"

namespace brdf {
namespace {

// Largest f(p) for p in [0, 1]: the best of grid + 1 evenly spaced points
// (at_grid(i) = f(i / grid)), then a golden-section search in the two
// intervals around it.
template <typename AtGrid>
std::pair<double, double> maximise(AtGrid&& at_grid, const std::function<double(double)>& f,
                                   int grid) {
  double best_p = 0.0, best = at_grid(0);
  for (int i = 1; i <= grid; ++i) {
    const double v = at_grid(i);
    if (v > best) best = v, best_p = static_cast<double>(i) / grid;
  }
  const double step = 1.0 / grid;
  double lo = std::max(0.0, best_p - step), hi = std::min(1.0, best_p + step);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 60; ++it) {
    const double p1 = hi - g * (hi - lo), p2 = lo + g * (hi - lo);
    if (f(p1) > f(p2))
      hi = p2;
    else
      lo = p1;
  }
  const double p = 0.5 * (lo + hi), v = f(p);
  return v > best ? std::pair{p, v} : std::pair{best_p, best};
}

}  // namespace

ErrorSweep::ErrorSweep(double n, double ordinate, int grid)
    : n_(n), ln_o_(std::log(ordinate)), grid_(grid) {
  set_n(n);
}

void ErrorSweep::set_n(double n) {
  n_ = n;
  rel_.clear(), abs_t_.clear(), abs_u_.clear();
  for (int i = 0; i <= grid_; ++i) {
    const double p = static_cast<double>(i) / grid_;
    const double t_rel = std::exp(p * ln_o_ / n), t_u = std::pow(p, 1.0 / n);
    rel_.push_back({t_rel, ideal_spec(t_rel, n)});
    abs_t_.push_back({p, ideal_spec(p, n)});
    abs_u_.push_back({t_u, ideal_spec(t_u, n)});
  }
}

ErrorFigures ErrorSweep::errors(const std::function<double(double)>& y) const {
  ErrorFigures e;
  const double n = n_, ln_o = ln_o_;
  // Relative: t^n = ordinate^s, s in [0, 1], i.e. t = exp(s ln(ordinate) / n).
  const auto t_rel = [&](double s) { return std::exp(s * ln_o / n); };
  const auto rel = [&](double s) {
    const double t = t_rel(s), x = ideal_spec(t, n);
    return std::fabs(y(t) - x) / x;
  };
  const auto rel_at = [&](int i) {
    const Point& q = rel_[static_cast<size_t>(i)];
    return std::fabs(y(q.t) - q.x) / q.x;
  };
  const auto [s, r] = maximise(rel_at, rel, grid_);
  e.worst_rel = r, e.worst_rel_t = t_rel(s);
  // Absolute: evenly in t, and evenly in u = t^n (t = u^(1/n)) so that a
  // narrow highlight gets as many points as a wide one.
  const auto abs_t = [&](double t) { return std::fabs(y(t) - ideal_spec(t, n)); };
  const auto t_of_u = [&](double u) { return std::pow(u, 1.0 / n); };
  const auto abs_at = [&](const std::vector<Point>& g) {
    return [&](int i) {
      const Point& q = g[static_cast<size_t>(i)];
      return std::fabs(y(q.t) - q.x);
    };
  };
  const auto [p1, a1] = maximise(abs_at(abs_t_), abs_t, grid_);
  const auto [p2, a2] =
      maximise(abs_at(abs_u_), [&](double u) { return abs_t(t_of_u(u)); }, grid_);
  if (a1 >= a2)
    e.worst_abs = a1, e.worst_abs_t = p1;
  else
    e.worst_abs = a2, e.worst_abs_t = t_of_u(p2);
  return e;
}

ErrorFigures approximation_errors(const std::function<double(double)>& y, double n, double ordinate,
                                  int grid) {
  return ErrorSweep(n, ordinate, grid).errors(y);
}

std::vector<double> ideal_at_codes(double n) {
  std::vector<double> x(kCosCodes);
  for (int c = 0; c < kCosCodes; ++c)
    x[static_cast<size_t>(c)] = ideal_spec(std::ldexp(c, -fmt::kCosFrac), n);
  return x;
}

}  // namespace brdf
