#include "brdf/coeff.h"

#include <cmath>
#include <limits>

namespace brdf {

double inflection_cos(double n) { return std::sqrt((n - 1.0) / n); }

double a_of_n(double n) {
  if (!(n >= 1.0)) return std::numeric_limits<double>::quiet_NaN();
  if (n == 1.0) return 0.0;
  if (std::isinf(n)) return std::numeric_limits<double>::infinity();
  const double m = n - 1.0;  // exact (Sterbenz) for n in [1, 2], else tiny error
  const double ln_t = 0.5 * (n < 2.0 ? std::log(m) - std::log1p(m) : std::log1p(-1.0 / n));
  const double t = inflection_cos(n);
  return -std::expm1(m * ln_t) * n * (1.0 + t);
}

}  // namespace brdf
