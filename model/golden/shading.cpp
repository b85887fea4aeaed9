#include "brdf/shading.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace brdf {

double ideal_spec(double t, double n) {
  if (!(t > 0.0)) return 0.0;
  if (t >= 1.0) return 1.0;
  return std::pow(t, n);
}

double quadratic(double t, double a) { return a * t * t + (1.0 - a) * t; }

namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The unit vector along v, or nothing for a zero or non-finite vector.
std::optional<Vec3> unit(const Vec3& v) {
  const double m = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
  if (!(m > 0.0) || !std::isfinite(m)) return std::nullopt;
  const Vec3 s{v[0] / m, v[1] / m, v[2] / m};  // largest component is +-1
  const double len = std::sqrt(dot(s, s));
  return Vec3{s[0] / len, s[1] / len, s[2] / len};
}

double clamp_cos(double c) { return std::clamp(c, -1.0, 1.0); }

}  // namespace

double cos_phong(const Vec3& n, const Vec3& l, const Vec3& v) {
  const auto un = unit(n), ul = unit(l), uv = unit(v);
  if (!un || !ul || !uv) return 0.0;
  return clamp_cos(2.0 * dot(*ul, *un) * dot(*un, *uv) - dot(*uv, *ul));
}

double cos_blinn(const Vec3& n, const Vec3& l, const Vec3& v) {
  const auto un = unit(n), ul = unit(l), uv = unit(v);
  if (!un || !ul || !uv) return 0.0;
  const auto h = unit(Vec3{(*ul)[0] + (*uv)[0], (*ul)[1] + (*uv)[1], (*ul)[2] + (*uv)[2]});
  if (!h) return 0.0;  // L = -V: the half vector is undefined
  return clamp_cos(dot(*un, *h));
}

}  // namespace brdf
