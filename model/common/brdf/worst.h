#pragma once
// The worst of an error figure over n, for the accuracy sweeps (brdf-methods,
// brdf-cost), which report it with the n where it lies.

namespace brdf {

// Ties go to the larger n when take() is called in increasing n, as
// brdf-methods reports them.
struct Worst {
  double value = 0.0;
  int n = 0;
  void take(double v, int at) {
    if (v >= value) value = v, n = at;
  }
};

}  // namespace brdf
