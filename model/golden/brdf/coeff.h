// a(n): the coefficient of the paper's quadratic a*t^2 + (1 - a)*t, fitted at
// the inflection point of cos^n (formula (7)).
#pragma once

namespace brdf {

// Cosine of the inflection point of cos^n x: sqrt((n - 1) / n). n >= 1.
double inflection_cos(double n);

// a(n) by formula (7) for every real n >= 1, evaluated without cancellation:
//   a = (1 - t^(n-1)) / (1 - t),  t = sqrt((n - 1) / n)
//     = -expm1((n - 1) * ln t) * n * (1 + t)     since 1 - t = (1/n) / (1 + t)
// with ln t from log1p(-1/n) (n >= 2) or log(n - 1) - log1p(n - 1) (n < 2).
// a(1) = 0 (the limit of the 0/0), a(2) = 1 exactly. NaN or n < 1 gives NaN.
double a_of_n(double n);

}  // namespace brdf
