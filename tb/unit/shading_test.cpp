// The double model: the quadratic, the paper's accuracy claim, Phong, Blinn.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "brdf/accuracy.h"
#include "brdf/coeff.h"
#include "brdf/shading.h"

TEST_CASE("the quadratic is 0 at cos = 0 and exactly 1 at cos = 1 for every n") {
  for (int n = 1; n <= 1000; ++n) {
    const double a = brdf::a_of_n(n);
    INFO("n = " << n);
    REQUIRE(brdf::quadratic(0.0, a) == 0.0);
    REQUIRE(brdf::quadratic(1.0, a) == 1.0);
    REQUIRE(brdf::quadratic_clamped(1.0, a) == 1.0);
    REQUIRE(brdf::quadratic_clamped(0.0, a) == 0.0);
  }
}

TEST_CASE("the clamped quadratic is monotonic in cos for every n") {
  for (int n = 1; n <= 1000; ++n) {
    const double a = brdf::a_of_n(n);
    double previous = 0.0;
    for (int i = 0; i <= 1 << 14; ++i) {
      const double y = brdf::quadratic_clamped(std::ldexp(i, -14), a);
      if (y < previous || y > 1.0) FAIL("n = " << n << ", t = " << std::ldexp(i, -14) << ": " << y);
      previous = y;
    }
  }
}

TEST_CASE("the quadratic goes negative below the zero crossing 1 - 1/a, hence the clamp") {
  const double a = brdf::a_of_n(1000);
  CHECK(brdf::quadratic(0.5, a) == Approx(-196.1).epsilon(1e-3));
  CHECK(brdf::quadratic_clamped(0.5, a) == 0.0);
  CHECK(brdf::quadratic(1.0 - 1.0 / a, a) == Approx(0.0).margin(1e-12));
}

TEST_CASE("the paper's claim: <= 4 % relative error above 0.56 for every n from 2 to 512") {
  double worst = 0.0;
  int worst_n = 0;
  for (int n = 2; n <= 512; ++n) {
    const double e = brdf::double_model_errors(n).worst_rel;
    INFO("n = " << n);
    REQUIRE(e <= 0.032);
    if (e > worst) worst = e, worst_n = n;
  }
  // The independently checked figure: 3.15 % at n = 512; n = 2 is exact.
  CHECK(worst_n == 512);
  CHECK(worst == Approx(0.0315).margin(0.00005));
  CHECK(brdf::double_model_errors(2).worst_rel <= 1e-15);
  // Towards n = 1000 it tends to about 3.16 %; the absolute error to 0.28.
  const brdf::ErrorFigures e1000 = brdf::double_model_errors(1000);
  CHECK(e1000.worst_rel == Approx(0.0316).margin(0.0001));
  CHECK(e1000.worst_abs == Approx(0.28).margin(0.001));
}

TEST_CASE("the ideal cos^n saturates below 0 and above 1") {
  CHECK(brdf::ideal_spec(-0.5, 10) == 0.0);
  CHECK(brdf::ideal_spec(0.0, 10) == 0.0);
  CHECK(brdf::ideal_spec(1.5, 10) == 1.0);
  CHECK(brdf::ideal_spec(0.5, 3) == 0.125);
}

namespace {
const brdf::Vec3 kUp{0, 0, 1};
}

TEST_CASE("Phong and Blinn on unit and non-unit vectors") {
  const double s = std::sqrt(0.5);
  // Mirror direction: L at 45 degrees, V on its reflection: cos = 1 for both.
  CHECK(brdf::cos_phong(kUp, {s, 0, s}, {-s, 0, s}) == Approx(1.0).epsilon(1e-15));
  CHECK(brdf::cos_blinn(kUp, {s, 0, s}, {-s, 0, s}) == Approx(1.0).epsilon(1e-15));
  // V along N, L at 60 degrees from N: Phong's R.V = cos 60, Blinn's N.H = cos 30.
  const brdf::Vec3 l{std::sin(M_PI / 3), 0, std::cos(M_PI / 3)};
  CHECK(brdf::cos_phong(kUp, l, kUp) == Approx(0.5).epsilon(1e-14));
  CHECK(brdf::cos_blinn(kUp, l, kUp) == Approx(std::cos(M_PI / 6)).epsilon(1e-14));
  // Length does not matter.
  CHECK(brdf::cos_phong({0, 0, 7}, {3 * l[0], 0, 3 * l[2]}, {0, 0, 1e-3}) ==
        Approx(0.5).epsilon(1e-14));
  CHECK(brdf::cos_blinn({0, 0, 1e200}, {1e-300 * l[0], 0, 1e-300 * l[2]}, {0, 0, 5}) ==
        Approx(std::cos(M_PI / 6)).epsilon(1e-14));
}

TEST_CASE("degenerate vectors give 0, never NaN") {
  const double den = std::numeric_limits<double>::denorm_min();
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const brdf::Vec3& bad : {brdf::Vec3{0, 0, 0}, brdf::Vec3{inf, 0, 0}, brdf::Vec3{nan, 1, 0}}) {
    CHECK(brdf::cos_phong(bad, kUp, kUp) == 0.0);
    CHECK(brdf::cos_phong(kUp, bad, kUp) == 0.0);
    CHECK(brdf::cos_blinn(kUp, kUp, bad) == 0.0);
  }
  // Blinn with L = -V: no half vector.
  CHECK(brdf::cos_blinn(kUp, {1, 0, 0}, {-1, 0, 0}) == 0.0);
  CHECK(brdf::cos_blinn(kUp, {1, 2, 3}, {-2, -4, -6}) == 0.0);
  // Denormal vectors still have a direction.
  CHECK(brdf::cos_phong({0, 0, den}, {0, 0, den}, {0, 0, 3 * den}) == 1.0);
  CHECK(brdf::cos_blinn({den, 0, den}, {den, 0, 0}, {0, den, 0}) == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("the cosines stay within -1..1 when rounding pushes them past") {
  // L = V = N: 2 (L.N)(N.V) - V.L is 1 in exact arithmetic and rounds above
  // 1 for some directions; the result must still be exactly 1.
  int rounded_above = 0;
  for (int i = 1; i <= 5000; ++i) {
    const brdf::Vec3 n{0.001 * i, 0.3 + 1e-4 * i, 1.0};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const brdf::Vec3 u{n[0] / len, n[1] / len, n[2] / len};
    const double d = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    rounded_above += 2 * d * d - d > 1.0;
    INFO("i = " << i);
    REQUIRE(brdf::cos_phong(n, n, n) <= 1.0);
    REQUIRE(brdf::cos_blinn(n, n, n) <= 1.0);
    REQUIRE(brdf::cos_phong(n, n, n) == Approx(1.0).margin(1e-14));
    const brdf::Vec3 m{-n[0], -n[1], -n[2]};
    REQUIRE(brdf::cos_phong(n, n, m) >= -1.0);
    REQUIRE(brdf::cos_blinn(m, n, n) >= -1.0);
  }
  CHECK(rounded_above > 0);  // the case the clamp is there for did occur
}
