// The squarings fit and the error sweep against plain versions of the same
// algorithms: every point at every step, every function value computed on
// the spot. The library prunes the bisection and caches the grids for speed;
// the results must not move by a bit.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/coeff.h"
#include "brdf/error_sweep.h"
#include "brdf/shading.h"
#include "brdf/squarings.h"

namespace {

// The bisection of model/golden/squarings.cpp without pruning, on the same
// grid (1025 points evenly in ln t^n over [ln 0.56, 0]), with at most
// `iterations` steps.
double plain_fit_a(int n, int j, int iterations = 64) {
  std::vector<double> t, x;
  const double ln_o = std::log(brdf::kPaperOrdinate);
  for (int i = 0; i <= 1024; ++i) {
    t.push_back(std::exp(ln_o * i / 1024 / n));
    x.push_back(brdf::ideal_spec(t.back(), n));
  }
  const auto above_below = [&](double a) {
    double above = 0.0, below = 0.0;
    for (size_t i = 0; i < t.size(); ++i) {
      const double d = (brdf::squared_quadratic(t[i], a, j) - x[i]) / x[i];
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
std::pair<double, double> plain_maximise(const std::function<double(double)>& f, int grid) {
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

brdf::ErrorFigures plain_errors(const std::function<double(double)>& y, double n) {
  const int grid = 2048;
  const double ln_o = std::log(brdf::kPaperOrdinate);
  const auto t_rel = [&](double s) { return std::exp(s * ln_o / n); };
  const auto [s, r] = plain_maximise(
      [&](double s) {
        const double t = t_rel(s), x = brdf::ideal_spec(t, n);
        return std::fabs(y(t) - x) / x;
      },
      grid);
  const auto abs_t = [&](double t) { return std::fabs(y(t) - brdf::ideal_spec(t, n)); };
  const auto t_of_u = [&](double u) { return std::pow(u, 1.0 / n); };
  const auto [p1, a1] = plain_maximise(abs_t, grid);
  const auto [p2, a2] = plain_maximise([&](double u) { return abs_t(t_of_u(u)); }, grid);
  brdf::ErrorFigures e;
  e.worst_rel = r, e.worst_rel_t = t_rel(s);
  if (a1 >= a2)
    e.worst_abs = a1, e.worst_abs_t = p1;
  else
    e.worst_abs = a2, e.worst_abs_t = t_of_u(p2);
  return e;
}

// Every n at the edges and at the powers of two (where j changes), and a
// stride through the rest.
std::vector<int> sample_n() {
  std::vector<int> ns{1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 32, 33, 63, 64, 65, 127, 128, 129,
                      255, 256, 257, 511, 512, 513, 998, 999, 1000};
  for (int n = 11; n < 1000; n += 23) ns.push_back(n);
  return ns;
}

}  // namespace

TEST_CASE("the pruned bisection fits the a of the plain one, bit for bit") {
  int bisected = 0, moved_by_early_stop = 0;
  for (const int n : sample_n())
    for (int j = 0; j <= brdf::kMaxSquarings; ++j) {
      INFO("n = " << n << ", j = " << j);
      const double a = brdf::fit_squarings(n, j).a;
      REQUIRE(a == plain_fit_a(n, j));
      // Exact equality is a sharp check: a bisection stopped at 40 of its
      // some 50 steps already gives another a.
      if (a > 0.0) ++bisected, moved_by_early_stop += plain_fit_a(n, j, 40) != a;
    }
  CHECK(bisected > 100);
  CHECK(moved_by_early_stop == bisected);
}

TEST_CASE("the cached error sweep gives the figures of evaluating every point") {
  for (const int n : {1, 2, 17, 100, 640, 1000}) {
    const brdf::ErrorSweep sweep(n);
    const double a = brdf::a_of_n(n);
    const std::function<double(double)> ys[] = {
        [&](double t) { return brdf::quadratic_clamped(t, a); },
        [&](double t) { return brdf::squared_quadratic(t, 0.5 * a, 2); },
        [&](double t) { return t * t * t; },
    };
    for (const auto& y : ys) {
      INFO("n = " << n);
      const brdf::ErrorFigures got = sweep.errors(y), want = plain_errors(y, n);
      CHECK(got.worst_rel == want.worst_rel);
      CHECK(got.worst_rel_t == want.worst_rel_t);
      CHECK(got.worst_abs == want.worst_abs);
      CHECK(got.worst_abs_t == want.worst_abs_t);
      const brdf::ErrorFigures once = brdf::approximation_errors(y, n);
      CHECK(once.worst_rel == want.worst_rel);
      CHECK(once.worst_abs == want.worst_abs);
    }
  }
}

TEST_CASE("an error sweep moved to another n equals a fresh one") {
  brdf::ErrorSweep moved(3.0);
  moved.set_n(250.0);
  const brdf::ErrorSweep fresh(250.0);
  const auto y = [](double t) { return brdf::quadratic_clamped(t, brdf::a_of_n(250)); };
  const brdf::ErrorFigures m = moved.errors(y), f = fresh.errors(y);
  CHECK(m.worst_rel == f.worst_rel);
  CHECK(m.worst_rel_t == f.worst_rel_t);
  CHECK(m.worst_abs == f.worst_abs);
  CHECK(m.worst_abs_t == f.worst_abs_t);
}
