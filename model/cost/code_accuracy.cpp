#include "code_accuracy.h"

#include <algorithm>
#include <cmath>

#include "brdf/shading.h"

namespace brdf::cost {

std::vector<double> ideal_at(int cos_frac, int n) {
  const int32_t one = int32_t{1} << cos_frac;
  std::vector<double> x(static_cast<size_t>(one) + 1);
  for (int32_t c = 0; c <= one; ++c)
    x[static_cast<size_t>(c)] = ideal_spec(std::ldexp(c, -cos_frac), n);
  return x;
}

CodeAccuracy code_accuracy(const std::vector<uint32_t>& out, const std::vector<double>& ideal,
                           int cos_frac, int out_frac, int n, double ordinate) {
  const int32_t one = int32_t{1} << cos_frac;
  CodeAccuracy a;
  // The figures of brdf::code_errors, in its order and arithmetic.
  uint32_t prev = 0;
  for (int32_t c = 0; c <= one; ++c) {
    const uint32_t code = out[static_cast<size_t>(c)];
    if (c > 0 && code < prev && a.monotonic) a.monotonic = false, a.first_drop = c - 1;
    prev = code;
    const double got = std::ldexp(code, -out_frac);
    const double x = ideal[static_cast<size_t>(c)];
    const double abs = std::fabs(got - x);
    if (abs > a.abs) a.abs = abs, a.abs_code = c;
    if (x >= ordinate && abs / x > a.rel) a.rel = abs / x, a.rel_code = c;
  }
  // A real t lands on code c for t in [c - 1/2, c + 1/2] / 2^f (clipped to
  // [0, 1]); |y / t^n - 1| is monotonic in t there, so its largest value
  // lies at an end of the part where t^n >= ordinate. t0: the smallest such t.
  double t0 = std::exp(std::log(ordinate) / n);
  while (ideal_spec(t0, n) < ordinate) t0 = std::nextafter(t0, 2.0);
  const double half = std::ldexp(0.5, -cos_frac);
  const auto first = static_cast<int32_t>(std::max(0.0, std::floor(std::ldexp(t0, cos_frac)) - 1));
  for (int32_t c = first; c <= one; ++c) {
    const double t_mid = std::ldexp(c, -cos_frac);
    const double t_hi = std::min(1.0, t_mid + half);
    if (t_hi < t0) continue;
    const double got = std::ldexp(out[static_cast<size_t>(c)], -out_frac);
    for (const double t : {std::max(t_mid - half, t0), t_hi}) {
      const double x = ideal_spec(t, n);
      a.rel_rounded = std::max(a.rel_rounded, std::fabs(got - x) / x);
    }
  }
  const double floor_code = std::ldexp(ordinate, out_frac);
  for (int32_t c = 0; c < one; ++c) {
    const double y = out[static_cast<size_t>(c)];
    if (y < floor_code || y <= 0) continue;
    a.max_step = std::max(a.max_step, (out[static_cast<size_t>(c) + 1] - y) / y);
  }
  return a;
}

void accumulate(RangeAccuracy& r, int n, const CodeAccuracy& a) {
  if (n <= kSplitN) r.rel_512.take(a.rel, n), r.rel_rounded_512.take(a.rel_rounded, n);
  r.rel_1000.take(a.rel, n);
  r.rel_rounded_1000.take(a.rel_rounded, n);
  r.abs.take(a.abs, n);
  if (!a.monotonic && r.monotonic)
    r.monotonic = false, r.first_drop_n = n, r.first_drop_code = a.first_drop;
  r.ns.push_back(n);
  const std::vector<int>& steps = step_ns();
  if (std::find(steps.begin(), steps.end(), n) != steps.end()) r.max_step[n] = a.max_step;
}

}  // namespace brdf::cost
