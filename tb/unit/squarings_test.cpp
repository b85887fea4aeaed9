// The squarings fit and the error sweep against their plain versions
// (plain_squarings.h): the library prunes the bisection and caches the
// grids for speed; the results must not move by a bit.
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
#include "plain_squarings.h"

namespace {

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
      REQUIRE(a == brdf::plain::fit_a(n, j));
      // Exact equality is a sharp check: a bisection stopped at 40 of its
      // some 50 steps already gives another a.
      if (a > 0.0) ++bisected, moved_by_early_stop += brdf::plain::fit_a(n, j, 40) != a;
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
      const brdf::ErrorFigures got = sweep.errors(y), want = brdf::plain::errors(y, n);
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
