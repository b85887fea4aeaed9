// Google Benchmark of the golden models on one core: the bit-exact datapath
// (samples per second) against the double pow() of the ideal term, measured
// on the same inputs in the same run; and the squarings fit of every n for
// k <= 3, which every check of a k > 0 model runs at start-up, against the
// plain bisection it replaces (tb/unit/plain_squarings.h).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/prom.h"
#include "brdf/shading.h"
#include "brdf/squarings.h"
#include "plain_squarings.h"

namespace {

constexpr size_t kBatch = 1 << 14;

struct Inputs {
  std::vector<uint32_t> n, cos;
  Inputs() : n(kBatch), cos(kBatch) {
    std::mt19937 rng(1);
    for (size_t i = 0; i < kBatch; ++i) {
      n[i] = rng() & ((1u << brdf::fmt::kNBits) - 1);
      cos[i] = rng() & ((1u << brdf::fmt::kCosBits) - 1);
    }
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

void BM_GoldenFixed(benchmark::State& state) {
  const std::vector<uint32_t> prom = brdf::prom_table();
  const Inputs& in = inputs();
  std::vector<uint32_t> out(kBatch);
  for (auto _ : state) {
    for (size_t i = 0; i < kBatch; ++i) out[i] = brdf::fixed::spec(prom[in.n[i]], in.cos[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_GoldenFixed);

void BM_ReferencePow(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<double> out(kBatch);
  for (auto _ : state) {
    for (size_t i = 0; i < kBatch; ++i) {
      const double t = std::ldexp(brdf::fixed::decode_cos(in.cos[i]), -brdf::fmt::kCosFrac);
      out[i] = brdf::ideal_spec(t, in.n[i] == 0 ? 1 : in.n[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_ReferencePow);

void BM_SquaringsFit(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(brdf::fit_all_squarings(brdf::kMaxSquarings));
}
BENCHMARK(BM_SquaringsFit)->Unit(benchmark::kMillisecond);

void BM_SquaringsFitPlain(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(brdf::plain::fit_all(brdf::kMaxSquarings));
}
BENCHMARK(BM_SquaringsFitPlain)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
