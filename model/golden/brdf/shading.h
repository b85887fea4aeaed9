// The specular term in double: the ideal cos^n, the paper's quadratic, and
// cos(gamma) from the Phong and Blinn formulas.
#pragma once

#include <algorithm>
#include <array>

namespace brdf {

using Vec3 = std::array<double, 3>;

// cos^n for t in [0, 1]; t <= 0 gives 0, t >= 1 gives 1. n >= 1.
double ideal_spec(double t, double n);

// a*t^2 + (1 - a)*t, unclamped: exact 0 at t = 0 and exactly 1 at t = 1.
double quadratic(double t, double a);

// What the block computes, in real arithmetic: t saturated to [0, 1], the
// quadratic with a, and the result clamped to [0, 1] (negative for a > 1 and
// 0 < t < 1 - 1/a). Inline: the squarings fit evaluates it some 10^8 times.
inline double quadratic_clamped(double t, double a) {
  const double ts = std::clamp(t, 0.0, 1.0);
  // t + a*t*(t - 1) keeps t = 1 exact and avoids a large cancellation.
  return std::clamp(ts + a * ts * (ts - 1.0), 0.0, 1.0);
}

// cos(gamma) by Phong: 2 (L.N)(N.V) - V.L, and by Blinn: N.(L+V)/|L+V|.
// N, L, V need not be unit length: each is normalised first (scaled by its
// largest component, so tiny and denormal vectors normalise too). A zero (or
// non-finite) vector, and for Blinn L = -V, give 0: no highlight. The result
// is always finite and clamped to [-1, 1].
double cos_phong(const Vec3& n, const Vec3& l, const Vec3& v);
double cos_blinn(const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace brdf
