// brdf-cost-rtl-<id> for a pow row of the cost sweep: the Verilated
// brdf_pow (rtl/brdf_pow.v) of one configuration of brdf::pow::pow_configs(),
// with that configuration's tables (computed, as brdf-promgen --pow writes
// them). As rtl_cost.cpp does for the block, it measures
//   - the latency in cycles, from in_valid_i to out_valid_o;
//   - the accuracy from the RTL's own output at every cos code of every n,
//     each output compared with the golden pow unit (brdf::pow::PowEvaluator):
//     exit 1 on any difference;
//   - Verilator cycles per second beside the golden function on the same
//     stimulus in the same run,
// and writes them as JSON for brdf-cost report.
//
// The configuration is compiled in: BRDF_COST_ID, BRDF_COST_POW_ID.
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <vector>

#include "Vbrdf_pow.h"
#include "brdf/cli.h"
#include "brdf/fixed.h"
#include "brdf/pow_image.h"
#include "brdf/prom_image.h"
#include "brdf/pow_unit.h"
#include "brdf/verilated_block.h"
#include "brdf/verilated_pow.h"
#include "code_accuracy.h"
#include "config.h"
#include "results.h"
#include "rtl_drive.h"

namespace {

namespace fmt = brdf::fmt;
namespace pw = brdf::pow;
namespace vl = brdf::verilated;
using brdf::cost::HwConfig;

const std::string kTool = std::string("brdf-cost-rtl-") + BRDF_COST_ID;

int fail(int rc, const std::string& what) { return brdf::cli::fail(kTool, rc, what); }

// The unit's two tables as image text. Every model reads images of its own:
// a PromImage is a pipe, read once.
struct Tables {
  explicit Tables(const pw::PowConfig& cfg, const pw::PowTables& t)
      : log2(pw::table_hex(pw::log2_fields(cfg), t.log2)),
        exp2(pw::table_hex(pw::exp2_fields(cfg), t.exp2)) {}
  std::string log2, exp2;
};

// The Verilated unit, its tables read at the first evaluation, reset once.
class PowRtl {
 public:
  explicit PowRtl(const Tables& tables) : top_(&context_, "TOP") {
    vl::start_pow_unit(top_, vl::PromImage::of_text(tables.log2),
                       vl::PromImage::of_text(tables.exp2));
  }
  PowRtl(const PowRtl&) = delete;
  PowRtl& operator=(const PowRtl&) = delete;
  ~PowRtl() { top_.final(); }

  void tick() {
    top_.clk_i = 1;
    top_.eval();
    top_.clk_i = 0;
    top_.eval();
  }

  int measure_latency() {
    return brdf::cost::measure_latency(top_, [this] { tick(); });
  }
  std::vector<uint32_t> every_code(uint32_t n, int latency) {
    return brdf::cost::every_code(
        top_, [this] { tick(); }, n, fmt::kCosFrac, latency);
  }

  Vbrdf_pow& top() { return top_; }

 private:
  VerilatedContext context_;
  Vbrdf_pow top_;
};

using Options = brdf::cost::RtlStageOptions;

// Accuracy: every code of every n, on `threads` models, each output against
// the golden unit. Returns 0, or the exit status after saying why.
int measure_accuracy(const pw::PowEvaluator& golden, const Tables& tables, const Options& o,
                     int latency, brdf::cost::RangeAccuracy& acc) {
  const std::string why = brdf::cost::accuracy_over_n(
      kTool, o.ns, o.threads, fmt::kCosFrac, fmt::kOutFrac,
      [&] { return std::make_unique<PowRtl>(tables); },
      [&](PowRtl& rtl, int n) { return rtl.every_code(static_cast<uint32_t>(n), latency); },
      [&](int n, const std::vector<uint32_t>& out) -> std::string {
        for (uint32_t c = 0; c < out.size(); ++c) {
          const uint32_t g = golden.spec(c, static_cast<uint32_t>(n));
          if (out[c] != g)
            return "at n=" + std::to_string(n) + ", cos code " + std::to_string(c) +
                   " the RTL gives " + std::to_string(out[c]) + ", the golden pow unit " +
                   std::to_string(g);
        }
        return {};
      },
      acc);
  if (!why.empty()) return fail(1, why);
  std::printf("%s: the RTL equals the golden pow unit at every code of %zu n\n", kTool.c_str(),
              o.ns.size());
  brdf::cost::print_accuracy(kTool, latency, acc);
  return 0;
}

// Speed: the Verilated unit alone, then the golden function, same inputs
// (raw n and cos bits, out-of-range values included). 2^12 of them stay in
// the L2 cache, as in rtl_cost.cpp.
nlohmann::json measure_speed(const pw::PowEvaluator& golden, const Tables& tables,
                             double bench_seconds) {
  constexpr size_t kSize = 1 << 12;
  std::vector<uint32_t> n(kSize), cos(kSize);
  std::mt19937 rng(1);
  for (size_t i = 0; i < kSize; ++i) {
    n[i] = rng() & ((1u << fmt::kNBits) - 1);
    cos[i] = rng() & ((1u << fmt::kCosBits) - 1);
  }
  const auto rate = [&](auto batch) {
    return brdf::cost::steps_per_second(bench_seconds, kSize, batch);
  };
  PowRtl rtl(tables);
  Vbrdf_pow& top = rtl.top();
  uint64_t sink = 0;
  const double cycles = rate([&] {
    top.in_valid_i = 1;
    for (size_t i = 0; i < kSize; ++i) {
      top.n_i = n[i];
      top.cos_i = cos[i];
      rtl.tick();
      sink += top.spec_o;
    }
  });
  std::vector<uint32_t> out(kSize);
  const double golden_rate = rate([&] {
    for (size_t i = 0; i < kSize; ++i) out[i] = golden(n[i], cos[i]).spec;
    sink += out[n[0]];
  });
  volatile uint64_t keep = sink;
  (void)keep;
  std::printf(
      "%s: Verilator %.3g cycles/s; golden pow unit %.3g samples/s, same run (ratio %.3g)\n",
      kTool.c_str(), cycles, golden_rate, cycles / golden_rate);
  return {{"verilator_cycles_per_s", cycles},
          {"golden_samples_per_s", golden_rate},
          {"seconds_each", bench_seconds}};
}

int run(const HwConfig& cfg, const pw::PowConfig& pc, const Options& o) {
  const pw::PowEvaluator golden(pc, pw::pow_tables(pc));
  const Tables tables(pc, golden.tables());
  return brdf::cost::run_rtl_stage(
      kTool, cfg, o, true, [&] { return PowRtl(tables).measure_latency(); },
      [&](int latency, brdf::cost::RangeAccuracy& acc) {
        return measure_accuracy(golden, tables, o, latency, acc);
      },
      [&] { return measure_speed(golden, tables, o.bench_seconds); });
}

}  // namespace

int main(int argc, char** argv) {
  // Progress and results in order when stdout is a pipe.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  HwConfig cfg;
  cfg.id = BRDF_COST_ID;
  cfg.design = brdf::cost::Design::kPow;
  cfg.pow_id = BRDF_COST_POW_ID;
  const pw::PowConfig* pc = pw::find_pow_config(cfg.pow_id);
  if (!pc) return fail(2, "no pow configuration '" + cfg.pow_id + "' (rebuild)");
  brdf::cli::App app{"The cost sweep's configuration " + cfg.id + " in the Verilated RTL: the " +
                     "log2/exp2 pow unit " + cfg.pow_id +
                     ": latency, accuracy over every cos code of every n, Verilator cycles/s."};
  Options o;
  brdf::cost::add_rtl_stage_options(app, o);
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  if (const std::string why = brdf::cost::check_rtl_stage_options(o); !why.empty())
    return fail(2, why);
  return run(cfg, *pc, o);
}
