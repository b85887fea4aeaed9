// How far any approximation of t^n lies from it: the double version
// maximised over t, the fixed-point version over every cos code 0 .. 1.0.
// The same figures as accuracy.h (worst relative error where t^n >= the
// ordinate, worst absolute error over t in [0, 1]), for any method.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/format.h"

namespace brdf {

// y(t) for t in [0, 1], against t^n. The relative error is maximised over
// `grid` points evenly spaced in ln t^n over [ln ordinate, 0] (so every n
// gets the same resolution of its highlight), the absolute over `grid`
// points evenly spaced in t and as many in t^n; then each by a
// golden-section search around its best point.
ErrorFigures approximation_errors(const std::function<double(double)>& y, double n,
                                  double ordinate = kPaperOrdinate, int grid = 2048);

// The same figures for many y at one n: the grid's t and t^n are computed
// once, so each further y costs its own evaluations only. errors(y) equals
// approximation_errors(y, n, ordinate, grid) bit for bit.
class ErrorSweep {
 public:
  explicit ErrorSweep(double n, double ordinate = kPaperOrdinate, int grid = 2048);
  // The same grids at another n, in the same storage.
  void set_n(double n);
  ErrorFigures errors(const std::function<double(double)>& y) const;

 private:
  struct Point {
    double t, x;  // x = t^n
  };
  double n_, ln_o_;
  int grid_;
  // Point i of each grid: p = i / grid as s (relative), t and u = t^n.
  std::vector<Point> rel_, abs_t_, abs_u_;
};

// The number of UQ1.16 cos codes from 0 to 1.0 inclusive.
inline constexpr int kCosCodes = fmt::kCosOne + 1;

// t^n at every cos code: ideal[c] = ideal_spec(c / 2^16, n), as
// fixed_model_errors computes it.
std::vector<double> ideal_at_codes(double n);

// A fixed-point output over every code, against t^n.
struct CodeFigures {
  ErrorFigures errors;
  bool monotonic = true;     // out[c] <= out[c + 1] for every code
  int first_drop = -1;       // the first c with out[c] > out[c + 1], or -1
  double max_dev_lsb = 0.0;  // max |out[c] - reference(c) * 2^16| when a reference is given
  int max_dev_code = 0;
  bool reference_monotonic = true;  // reference(c) <= reference(c + 1) for every code
};

// out(c) for c in 0 .. kCosOne gives a UQ1.16 code; ideal from
// ideal_at_codes. The error arithmetic is that of fixed_model_errors, so
// both give the same figures bit for bit for the same outputs. With a
// double reference(t) (the method's double version), max_dev_lsb is the
// largest distance of out from it, in output LSBs.
template <typename Out, typename Ref = std::nullptr_t>
CodeFigures code_errors(const std::vector<double>& ideal, Out&& out, Ref&& reference = nullptr,
                        double ordinate = kPaperOrdinate) {
  // Scaling by powers of two is exact: the same values as std::ldexp, faster.
  constexpr double kCosScale = 1.0 / fmt::kCosOne, kOutScale = 1.0 / fmt::kOutOne;
  CodeFigures f;
  uint32_t prev = 0;
  [[maybe_unused]] double prev_ref = 0.0;
  for (int32_t c = 0; c <= fmt::kCosOne; ++c) {
    const uint32_t code = out(static_cast<uint32_t>(c));
    if (c > 0 && code < prev && f.monotonic) f.monotonic = false, f.first_drop = c - 1;
    prev = code;
    const double t = c * kCosScale;
    const double got = code * kOutScale;
    const double x = ideal[static_cast<size_t>(c)];
    const double abs = std::fabs(got - x);
    if (abs > f.errors.worst_abs) f.errors.worst_abs = abs, f.errors.worst_abs_t = t;
    if (x >= ordinate && abs / x > f.errors.worst_rel)
      f.errors.worst_rel = abs / x, f.errors.worst_rel_t = t;
    if constexpr (!std::is_same_v<std::decay_t<Ref>, std::nullptr_t>) {
      const double ref = reference(t);
      const double dev = std::fabs(static_cast<double>(code) - ref * fmt::kOutOne);
      if (dev > f.max_dev_lsb) f.max_dev_lsb = dev, f.max_dev_code = c;
      if (ref < prev_ref) f.reference_monotonic = false;
      prev_ref = ref;
    }
  }
  return f;
}

}  // namespace brdf
