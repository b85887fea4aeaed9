// The golden methods of brdf::methods::comparison_methods() at UQ1.16 in
// and out: their fixed-point accuracy over every cos code of every n, with
// the figures of code_accuracy.h.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "brdf/squarings.h"
#include "code_accuracy.h"

namespace brdf::cost {

// fits[n][j] of every n of ns and j = 0..kMaxSquarings, on `threads` threads.
SquaringsFits fit_squarings_parallel(const std::vector<int>& ns, unsigned threads);

struct MethodRow {
  std::string id, name, hardware;
  int k = -1;  // the quadratic with k squarings; -1 for the other methods
  RangeAccuracy accuracy;
};

// progress(done, total) after each n.
std::vector<MethodRow> software_accuracy(const std::vector<int>& ns, unsigned threads,
                                         const std::function<void(int, int)>& progress);

}  // namespace brdf::cost
