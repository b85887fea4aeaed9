// The accuracy figures of the cost sweep, from a block's output at every cos
// code, for any cos and output width: the same arithmetic as
// brdf::code_errors (error_sweep.h), so at UQ1.16 both give the same
// figures bit for bit, plus what that function does not measure:
//   rel_rounded  the worst relative error when the true cos is a real number
//                rounded to the nearest code (the input's precision counted);
//   max_step     the largest relative change of the output from one code to
//                the next where the output is at least the ordinate.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/worst.h"

namespace brdf::cost {

// t^n at every code c = 0 .. 2^cos_frac, t = c / 2^cos_frac.
std::vector<double> ideal_at(int cos_frac, int n);

struct CodeAccuracy {
  double rel = 0.0;  // max |y - t^n| / t^n over codes with t^n >= ordinate
  int rel_code = 0;
  double abs = 0.0;  // max |y - t^n| over every code
  int abs_code = 0;
  double rel_rounded = 0.0;  // max over real t with t^n >= ordinate, t rounded to a code
  double max_step = 0.0;     // max (y[c+1] - y[c]) / y[c] where y[c] >= ordinate
  bool monotonic = true;
  int first_drop = -1;  // the first c with y[c] > y[c + 1]
};

// out[c] for c = 0 .. 2^cos_frac is the output code (UQ1.out_frac) of the
// block at n; ideal from ideal_at(cos_frac, n).
CodeAccuracy code_accuracy(const std::vector<uint32_t>& out, const std::vector<double>& ideal,
                           int cos_frac, int out_frac, int n, double ordinate = kPaperOrdinate);

// The n the input-precision section reports the step at.
inline const std::vector<int>& step_ns() {
  static const std::vector<int> ns{64, 128, 256, 512, 1000};
  return ns;
}

// The figures of one configuration over a set of n (1..1000 in the sweep).
struct RangeAccuracy {
  Worst rel_512, rel_1000, abs, rel_rounded_512, rel_rounded_1000;
  bool monotonic = true;
  int first_drop_n = 0, first_drop_code = -1;
  std::vector<int> ns;             // the n taken, in order
  std::map<int, double> max_step;  // at the n of step_ns() that were taken
};

// Adds n's figures; call in increasing n.
void accumulate(RangeAccuracy& r, int n, const CodeAccuracy& a);

// The paper's range ends at n = 512.
inline constexpr int kSplitN = 512;

}  // namespace brdf::cost
