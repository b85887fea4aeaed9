// a(n) against formula (7) evaluated literally in 113-bit __float128:
// independent of the cancellation-free form the library uses.
#include <catch2/catch.hpp>
#include <cmath>
#include <quadmath.h>

#include "brdf/coeff.h"

namespace {

double a_formula7_quad(double n) {
  const __float128 q = n;
  const __float128 t = cosq(atanq(1 / sqrtq(q - 1)));
  return static_cast<double>((powq(t, q - 1) - 1) / (t - 1));
}

double rel_diff(double got, double want) { return std::fabs(got - want) / std::fabs(want); }

}  // namespace

TEST_CASE("a(n) agrees with formula (7) in quad precision at the listed n") {
  for (double n : {1 + 1e-9, 1.01, 1.5, 2.0, 3.0, 10.0, 100.0, 512.0, 1000.0}) {
    INFO("n = " << n);
    CHECK(rel_diff(brdf::a_of_n(n), a_formula7_quad(n)) <= 1e-12);
  }
}

TEST_CASE("a(n) agrees with formula (7) on a sweep of 1..1000") {
  for (int i = 1; i <= 999 * 8; ++i) {
    const double n = 1.0 + i / 8.0;
    INFO("n = " << n);
    REQUIRE(rel_diff(brdf::a_of_n(n), a_formula7_quad(n)) <= 1e-12);
  }
}

TEST_CASE("a(n) takes the paper's checked values") {
  CHECK(brdf::a_of_n(1.0) == 0.0);
  CHECK(brdf::a_of_n(2.0) == 1.0);  // exact: the quadratic is then t^2
  CHECK(brdf::a_of_n(1.5) == Approx(0.568).epsilon(1e-3));
  CHECK(brdf::a_of_n(3.0) == Approx(1.8165).epsilon(1e-4));
  CHECK(brdf::a_of_n(10.0) == Approx(7.3576).epsilon(1e-4));
  CHECK(brdf::a_of_n(100.0) == Approx(78.193).epsilon(1e-4));
  CHECK(brdf::a_of_n(512.0) == Approx(402.41).epsilon(1e-4));
  CHECK(brdf::a_of_n(1000.0) == Approx(786.44).epsilon(1e-4));
}

TEST_CASE("a(n) is finite, non-negative and increasing next to n = 1 and for large n") {
  double previous = brdf::a_of_n(1.0);
  for (int k = 52; k >= 1; --k) {  // n = 1 + 2^-52 .. 1.5
    const double n = 1.0 + std::ldexp(1.0, -k);
    const double a = brdf::a_of_n(n);
    INFO("n = 1 + 2^-" << k);
    REQUIRE(std::isfinite(a));
    REQUIRE(a > previous);
    previous = a;
  }
  // Near n = 1, a ~ (n - 1)/2 * ln(1 / (n - 1)): no cancellation to zero.
  const double eps = 1e-12;
  CHECK(brdf::a_of_n(1.0 + eps) == Approx(a_formula7_quad(1.0 + eps)).epsilon(1e-12));
  for (double n : {1e4, 1e6, 1e9, 1e15}) {
    INFO("n = " << n);
    const double a = brdf::a_of_n(n);
    REQUIRE(std::isfinite(a));
    // a / n tends to 2 (1 - e^(-1/2)) = 0.78694.
    CHECK(a / n == Approx(2.0 * (1.0 - std::exp(-0.5))).epsilon(1e-3));
  }
}

TEST_CASE("a(n) of an invalid n is NaN, never a number that looks right") {
  CHECK(std::isnan(brdf::a_of_n(0.5)));
  CHECK(std::isnan(brdf::a_of_n(-3.0)));
  CHECK(std::isnan(brdf::a_of_n(std::nan(""))));
}

TEST_CASE("the inflection point of cos^n is where the quadratic meets it") {
  for (double n : {1.5, 2.0, 7.0, 100.0, 1000.0}) {
    const double t = brdf::inflection_cos(n);
    const double a = brdf::a_of_n(n);
    INFO("n = " << n);
    CHECK(a * t * t + (1 - a) * t == Approx(std::pow(t, n)).epsilon(1e-12));
  }
}
