#include "software.h"

#include <atomic>

#include "brdf/methods.h"
#include "brdf/parallel.h"

namespace brdf::cost {

SquaringsFits fit_squarings_parallel(const std::vector<int>& ns, unsigned threads) {
  SquaringsFits fits(fmt::kNMax + 1);
  parallel_for(ns, threads, [&](int n) {
    for (int j = 0; j <= kMaxSquarings; ++j) fits[n][j] = fit_squarings(n, j);
  });
  return fits;
}

std::vector<MethodRow> software_accuracy(const std::vector<int>& ns, unsigned threads,
                                         const std::function<void(int, int)>& progress) {
  const SquaringsFits fits = fit_squarings_parallel(ns, threads);
  std::vector<SquaringsPlan> plans;
  for (int k = 0; k <= kMaxSquarings; ++k) plans.push_back(plan_squarings(k, fits));
  const std::vector<methods::Method> methods = methods::comparison_methods(plans);

  std::vector<std::vector<CodeAccuracy>> per_n(methods.size(),
                                               std::vector<CodeAccuracy>(fmt::kNMax + 1));
  std::atomic<int> done{0};
  parallel_for(ns, threads, [&](int n) {
    const std::vector<double> ideal = ideal_at(fmt::kCosFrac, n);
    std::vector<uint32_t> out(ideal.size());
    for (size_t m = 0; m < methods.size(); ++m) {
      const methods::MethodAtN at = methods[m].at(n);
      for (uint32_t c = 0; c < out.size(); ++c) out[c] = at.fixed(c);
      per_n[m][static_cast<size_t>(n)] = code_accuracy(out, ideal, fmt::kCosFrac, fmt::kOutFrac, n);
    }
    progress(++done, static_cast<int>(ns.size()));
  });

  std::vector<MethodRow> rows;
  for (size_t m = 0; m < methods.size(); ++m) {
    MethodRow r;
    r.id = methods[m].id;
    r.name = methods[m].name;
    r.hardware = methods[m].hardware;
    if (m < plans.size()) r.k = plans[m].k;  // the first methods are the quadratic, k = 0..3
    for (const int n : ns) accumulate(r.accuracy, n, per_n[m][static_cast<size_t>(n)]);
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace brdf::cost
