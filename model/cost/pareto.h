// The Pareto front of points (cost, error), both to be minimised.
#pragma once

#include <utility>
#include <vector>

namespace brdf::cost {

// front[i] is true when no other point beats it: at most as costly, at most
// as wrong, and better in one of the two. Errors within `tolerance` of each
// other (relative) count as equal, so that a difference in the fourth digit
// (which code of the sweep happens to be worst) does not put a costlier
// point on the front. Equal points are all on it.
inline std::vector<bool> pareto_front(const std::vector<std::pair<double, double>>& points,
                                      double tolerance = 0.0) {
  std::vector<bool> front(points.size(), true);
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = 0; j < points.size(); ++j) {
      const auto& [ci, ei] = points[i];
      const auto& [cj, ej] = points[j];
      const bool no_worse = cj <= ci && ej <= ei * (1 + tolerance);
      const bool better = cj < ci || ej < ei * (1 - tolerance);
      if (j != i && no_worse && better) front[i] = false;
    }
  return front;
}

}  // namespace brdf::cost
