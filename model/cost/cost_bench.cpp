// brdf-cost-bench: software nanoseconds per evaluation of every method of
// the comparison (brdf::methods::comparison_methods), in fixed point and in
// double, beside std::pow measured in the same run (reference/std_pow).
// Google Benchmark; scripts/cost runs it with --benchmark_format=json and
// brdf-cost report turns items_per_second into ns per evaluation.
//
// Each benchmark evaluates one method over the same 4096 random (n, cos)
// pairs, n in 1..1000 and cos code in 0 .. 1.0 (UQ1.16), with the per-n data
// (PROM words, scales, tables) prepared beforehand, as a PROM would hold it.
// The quadratic's fixed point (fixed::spec_squarings) is inline; the other
// methods are calls into brdf_golden.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "brdf/methods.h"
#include "brdf/squarings.h"
#include "config.h"
#include "software.h"

namespace {

namespace fmt = brdf::fmt;
namespace m = brdf::methods;

constexpr size_t kBatch = 4096;

struct Samples {
  std::vector<int> n;
  std::vector<uint32_t> c;
  std::vector<double> t;
  Samples() : n(kBatch), c(kBatch), t(kBatch) {
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> dn(fmt::kNMin, fmt::kNMax);
    std::uniform_int_distribution<uint32_t> dc(0, fmt::kCosOne);
    for (size_t i = 0; i < kBatch; ++i) {
      n[i] = dn(rng);
      c[i] = dc(rng);
      t[i] = std::ldexp(c[i], -fmt::kCosFrac);
    }
  }
};

// f(i) for every sample i into an array, as golden_bench does: no chain of
// dependent additions bounds the rate, and nothing is optimised away.
template <typename F>
void add(const std::string& name, F f) {
  benchmark::RegisterBenchmark(name.c_str(), [f](benchmark::State& state) {
    std::vector<decltype(f(0))> out(kBatch);
    for (auto _ : state) {
      for (size_t i = 0; i < kBatch; ++i) out[i] = f(i);
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBatch));
  });
}

// A method of a parameter k, named <stem>_k<K> for a fixed k and
// <stem>_per_n for k_of_n[n]: its two benchmarks, Fixed over the codes and
// Double over the cosines. False, and nothing added, when id is neither.
template <uint32_t (*Fixed)(uint32_t, int, int), double (*Double)(double, double, int)>
bool add_k_method(const std::string& id, const std::string& stem, const Samples& s,
                  const std::vector<int>& k_of_n) {
  const std::string fx = "fixed/" + id, db = "double/" + id;
  int k = -1;
  if (std::sscanf(id.c_str(), (stem + "_k%d").c_str(), &k) == 1) {
    add(fx, [&s, k](size_t i) { return Fixed(s.c[i], s.n[i], k); });
    add(db, [&s, k](size_t i) { return Double(s.t[i], s.n[i], k); });
  } else if (id == stem + "_per_n") {
    add(fx, [&s, &k_of_n](size_t i) { return Fixed(s.c[i], s.n[i], k_of_n[s.n[i]]); });
    add(db, [&s, &k_of_n](size_t i) { return Double(s.t[i], s.n[i], k_of_n[s.n[i]]); });
  } else {
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;

  static const Samples s;
  std::vector<int> all_n;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) all_n.push_back(n);
  const brdf::SquaringsFits fits =
      brdf::cost::fit_squarings_parallel(all_n, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<brdf::SquaringsPlan> plans;
  for (int k = 0; k <= brdf::kMaxSquarings; ++k) plans.push_back(brdf::plan_squarings(k, fits));

  // Per-n data, indexed by n.
  static std::vector<std::vector<uint32_t>> words(plans.size()), tables(fmt::kNMax + 1);
  static std::vector<std::vector<double>> a(plans.size());
  static std::vector<std::vector<int>> j(plans.size());
  static std::vector<int> lyon_k(fmt::kNMax + 1), ref4_k(fmt::kNMax + 1);
  for (size_t k = 0; k < plans.size(); ++k) {
    words[k].resize(fmt::kNMax + 1), a[k].resize(fmt::kNMax + 1), j[k].resize(fmt::kNMax + 1);
    for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) {
      words[k][n] = brdf::squarings_word(static_cast<int>(k), plans[k].per_n[n]);
      a[k][n] = plans[k].per_n[n].a;
      j[k][n] = plans[k].per_n[n].j;
    }
  }
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) {
    tables[n] = m::shine_table(n);
    lyon_k[n] = m::lyon_k_of_n(n);
    ref4_k[n] = m::ref4_k_of_n(n);
  }

  add("reference/std_pow", [](size_t i) { return std::pow(s.t[i], static_cast<double>(s.n[i])); });
  for (const m::Method& method : m::comparison_methods(plans)) {
    const std::string& id = method.id;
    const std::string fx = "fixed/" + id, db = "double/" + id;
    int k = -1;
    for (int q = 0; q <= brdf::kMaxSquarings; ++q)
      if (id == brdf::cost::quadratic_method_id(q)) k = q;
    if (k >= 0) {
      add(fx, [k](size_t i) { return brdf::fixed::spec_squarings(k, words[k][s.n[i]], s.c[i]); });
      add(db,
          [k](size_t i) { return brdf::squared_quadratic(s.t[i], a[k][s.n[i]], j[k][s.n[i]]); });
    } else if (id == "pow") {
      add(fx, [](size_t i) { return m::pow_fixed(s.c[i], s.n[i]); });
      add(db, [](size_t i) { return m::pow_double(s.t[i], s.n[i]); });
    } else if (id == "exp2_log2") {
      add(fx, [](size_t i) { return m::exp2_log2_fixed(s.c[i], s.n[i]); });
      add(db, [](size_t i) { return m::exp2_log2_double(s.t[i], s.n[i]); });
    } else if (id == "schlick") {
      add(fx, [](size_t i) { return m::schlick_fixed(s.c[i], s.n[i]); });
      add(db, [](size_t i) { return m::schlick_double(s.t[i], s.n[i]); });
    } else if (id == "table256") {
      add(fx, [](size_t i) { return m::table_fixed(s.c[i], tables[s.n[i]]); });
      add(db, [](size_t i) { return m::table_double(s.t[i], s.n[i]); });
    } else if (!add_k_method<m::lyon_fixed, m::lyon_double>(id, "lyon", s, lyon_k) &&
               !add_k_method<m::ref4_fixed, m::ref4_double>(id, "ref4", s, ref4_k)) {
      std::fprintf(stderr,
                   "brdf-cost-bench: method '%s': no benchmark for it; expected one "
                   "for every method of comparison_methods()\n",
                   id.c_str());
      return 2;
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
