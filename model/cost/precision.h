// The input-precision hard case: how many fraction bits cos needs for a
// given largest n. Near the highlight t^n changes by d(t^n)/dt = n t^(n-1),
// i.e. by n dt / t relative: one LSB (2^-f) moves the output by about
// n 2^-f (1.5 % at n = 1000, f = 16), whatever the method, since even an
// exact pow sees the input only at its codes.
#pragma once

#include "brdf/accuracy.h"

namespace brdf::cost {

// The first-order figure: n 2^-f.
double analytic_step(int n, int f);

// The exact largest relative change of t^n from one code c to c + 1 where
// t^n >= ordinate: (1 + 1/c0)^n - 1 at c0, the smallest code in that range
// (the change falls with c). Infinity when the range holds no pair of codes.
double exact_step(int n, int f, double ordinate = kPaperOrdinate);

// The worst relative error of an exact pow fed with the real t rounded to
// the nearest code, where t^n >= ordinate: (c0 / (c0 - 1/2))^n - 1, about
// half a step.
double rounding_error(int n, int f, double ordinate = kPaperOrdinate);

// The smallest f (up to kMaxBits) with figure(n, f) <= x; kMaxBits + 1
// when none.
inline constexpr int kMaxBits = 40;
int bits_needed(int n, double x, double (*figure)(int, int, double),
                double ordinate = kPaperOrdinate);
// From the first-order figure: ceil(log2(n / x)).
int analytic_bits(int n, double x);

}  // namespace brdf::cost
