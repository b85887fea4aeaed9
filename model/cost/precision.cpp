#include "precision.h"

#include <cmath>
#include <limits>

namespace brdf::cost {

namespace {

// The smallest code c with (c / 2^f)^n >= ordinate.
double first_code(int n, int f, double ordinate) {
  const double scale = std::ldexp(1.0, f);
  double c = std::ceil(std::exp(std::log(ordinate) / n) * scale);
  while (c > 0 && std::pow((c - 1) / scale, n) >= ordinate) --c;
  while (std::pow(c / scale, n) < ordinate) ++c;
  return c;
}

}  // namespace

double analytic_step(int n, int f) { return std::ldexp(static_cast<double>(n), -f); }

double exact_step(int n, int f, double ordinate) {
  const double c0 = first_code(n, f, ordinate);
  if (c0 + 1 > std::ldexp(1.0, f)) return std::numeric_limits<double>::infinity();
  return std::expm1(n * std::log1p(1.0 / c0));
}

double rounding_error(int n, int f, double ordinate) {
  const double c0 = first_code(n, f, ordinate);
  if (c0 < 1) return std::numeric_limits<double>::infinity();
  return std::expm1(-n * std::log1p(-0.5 / c0));
}

int bits_needed(int n, double x, double (*figure)(int, int, double), double ordinate) {
  for (int f = 1; f <= kMaxBits; ++f)
    if (figure(n, f, ordinate) <= x) return f;
  return kMaxBits + 1;
}

int analytic_bits(int n, double x) { return static_cast<int>(std::ceil(std::log2(n / x))); }

}  // namespace brdf::cost
