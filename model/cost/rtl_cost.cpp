// brdf-cost-rtl-<id>: one hardware configuration of the cost sweep, the
// Verilated brdf_block built with that configuration's parameters
// (tb/cost/CMakeLists.txt). It measures
//   - the latency in cycles, from in_valid_i to out_valid_o;
//   - the accuracy from the RTL's own output at every cos code of every n
//     (bit-exact by construction; at UQ1.16 also compared with the golden
//     datapath, brdf::fixed::spec_squarings, at every code: exit 1 on any
//     difference);
//   - Verilator cycles per second (a bare --cc loop, one random input per
//     clock) beside the golden function on the same stimulus in the same
//     run,
// and writes them as JSON for brdf-cost report.
//
// The configuration is compiled in: BRDF_COST_ID, BRDF_COST_K,
// BRDF_COST_COS_FRAC, BRDF_COST_A_WORD, BRDF_COST_A_FRAC, BRDF_COST_PIPELINE.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "Vbrdf_block.h"
#include "brdf/cli.h"
#include "brdf/fixed.h"
#include "brdf/parallel.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"
#include "brdf/stopwatch.h"
#include "brdf/verilated_block.h"
#include "code_accuracy.h"
#include "config.h"
#include "results.h"
#include "rtl_drive.h"

namespace {

namespace fmt = brdf::fmt;
using brdf::cost::HwConfig;

const std::string kTool = std::string("brdf-cost-rtl-") + BRDF_COST_ID;
// A constant, so that the golden reference is compiled for this k alone.
constexpr int kK = BRDF_COST_K;

int fail(int rc, const std::string& what) { return brdf::cli::fail(kTool, rc, what); }

HwConfig compiled_config() {
  HwConfig c;
  c.id = BRDF_COST_ID;
  c.k = kK;
  c.cos_frac = BRDF_COST_COS_FRAC;
  c.a_word = BRDF_COST_A_WORD;
  c.a_frac = BRDF_COST_A_FRAC;
  c.pipeline = BRDF_COST_PIPELINE;
  return c;
}

// The Verilated block of this configuration, through the driver of
// model/verilated, reset once.
class Rtl {
 public:
  explicit Rtl(const std::vector<uint32_t>& words) : words_(words) { build(); }
  Rtl(const Rtl&) = delete;
  Rtl& operator=(const Rtl&) = delete;

  // The PROM reads its image when the model is built: the block is built and
  // reset anew with the flipped copy.
  void flip_prom_bit(int address, int bit) {
    words_.at(static_cast<size_t>(address)) ^= 1u << bit;
    build();
  }

  void tick() { block_->tick(); }

  int measure_latency() {
    return brdf::cost::measure_latency(*top_, [this] { tick(); });
  }
  std::vector<uint32_t> every_code(uint32_t n, int cos_frac, int latency) {
    return brdf::cost::every_code(
        *top_, [this] { tick(); }, n, cos_frac, latency);
  }

  Vbrdf_block& top() { return block_->top(); }

 private:
  void build() {
    block_.reset();  // one model at a time
    block_ = std::make_unique<brdf::verilated::VerilatedBlock<Vbrdf_block>>(
        brdf::verilated::PromImage::of_words(words_), "brdf_block");
    block_->reset();
    top_ = &block_->top();
  }

  std::vector<uint32_t> words_;
  std::unique_ptr<brdf::verilated::VerilatedBlock<Vbrdf_block>> block_;
  Vbrdf_block* top_ = nullptr;  // block_'s ports, for the loops below
};

// Random inputs for the speed loops: raw n_i (10 bits, out-of-range values
// included) and raw cos_i bits of the configuration's width and of the
// golden model's, from the same draws.
struct Stimulus {
  // Small enough to stay in the L2 cache: with 2^16 entries the golden loop
  // runs an order of magnitude slower on this machine class.
  static constexpr size_t kSize = 1 << 12;
  std::vector<uint32_t> n, cos, cos_golden;
  explicit Stimulus(int cos_bits) : n(kSize), cos(kSize), cos_golden(kSize) {
    std::mt19937 rng(1);
    for (size_t i = 0; i < kSize; ++i) {
      n[i] = rng() & ((1u << fmt::kNBits) - 1);
      const uint32_t r = rng();
      cos[i] = r & ((1u << cos_bits) - 1);
      cos_golden[i] = r & ((1u << fmt::kCosBits) - 1);
    }
  }
};

template <typename Batch>
double rate(double seconds, Batch batch) {
  return brdf::cost::steps_per_second(seconds, Stimulus::kSize, batch);
}

struct Options : brdf::cost::RtlStageOptions {
  std::string fault;
  int fault_addr = -1, fault_bit = -1;
};

// The PROM of this configuration and of the default widths (the speed
// loop's golden reference), from one plan.
void build_proms(const HwConfig& cfg, std::vector<uint32_t>& words,
                 std::vector<uint32_t>& golden_words) {
  const auto t0 = std::chrono::steady_clock::now();
  if (cfg.k == 0) {
    words = brdf::prom_table(cfg.prom_format());
    golden_words = brdf::prom_table();
  } else {
    const brdf::SquaringsPlan plan = brdf::plan_squarings(cfg.k, brdf::fit_all_squarings(cfg.k));
    words = brdf::prom_table_squarings(plan, cfg.prom_format());
    golden_words = brdf::prom_table_squarings(plan);
  }
  std::fprintf(stderr, "%s: PROM of k = %d, %d-bit a, in %.1f s\n", kTool.c_str(), cfg.k,
               cfg.a_word, brdf::seconds_since(t0));
}

// At UQ1.16, the first code where the RTL's output differs from the golden
// datapath, described; else "".
std::string golden_mismatch(const HwConfig& cfg, const std::vector<uint32_t>& words, int n,
                            const std::vector<uint32_t>& out) {
  if (!cfg.golden_widths()) return {};
  const uint32_t word = words[static_cast<size_t>(n)];
  for (uint32_t c = 0; c < out.size(); ++c) {
    const uint32_t g = brdf::fixed::spec_squarings(cfg.k, word, c, cfg.a_word, cfg.a_frac);
    if (out[c] != g)
      return "at n=" + std::to_string(n) + ", cos code " + std::to_string(c) + " the RTL gives " +
             std::to_string(out[c]) + ", the golden datapath " + std::to_string(g);
  }
  return {};
}

// Accuracy: every code of every n, on `threads` models. Returns 0, or the
// exit status after saying why.
int measure_accuracy(const HwConfig& cfg, const Options& o, const std::vector<uint32_t>& words,
                     int latency, brdf::cost::RangeAccuracy& acc) {
  const std::string why = brdf::cost::accuracy_over_n(
      kTool, o.ns, o.threads, cfg.cos_frac, cfg.out_frac(),
      [&] {
        auto rtl = std::make_unique<Rtl>(words);
        if (o.fault_addr >= 0) rtl->flip_prom_bit(o.fault_addr, o.fault_bit);
        return rtl;
      },
      [&](Rtl& rtl, int n) {
        return rtl.every_code(static_cast<uint32_t>(n), cfg.cos_frac, latency);
      },
      [&](int n, const std::vector<uint32_t>& out) { return golden_mismatch(cfg, words, n, out); },
      acc);
  if (!why.empty()) return fail(1, why);
  if (cfg.golden_widths())
    std::printf("%s: the RTL equals the golden datapath at every code of %zu n\n", kTool.c_str(),
                o.ns.size());
  brdf::cost::print_accuracy(kTool, latency, acc);
  return 0;
}

// Speed: the Verilated block alone, then the golden function, same inputs.
nlohmann::json measure_speed(const HwConfig& cfg, double bench_seconds,
                             const std::vector<uint32_t>& words,
                             const std::vector<uint32_t>& golden_words) {
  const Stimulus st(cfg.cos_bits());
  Rtl rtl(words);
  Vbrdf_block& top = rtl.top();
  uint64_t sink = 0;
  const double cycles = rate(bench_seconds, [&] {
    top.in_valid_i = 1;
    for (size_t i = 0; i < Stimulus::kSize; ++i) {
      top.n_i = st.n[i];
      top.cos_i = st.cos[i];
      rtl.tick();
      sink += top.spec_o;
    }
  });
  volatile uint64_t keep = sink;
  // Into an array, as golden_bench does: the loop then vectorises.
  std::vector<uint32_t> out(Stimulus::kSize);
  const double golden = rate(bench_seconds, [&] {
    const uint32_t* words_p = golden_words.data();
    for (size_t i = 0; i < Stimulus::kSize; ++i)
      out[i] = brdf::fixed::spec_squarings(kK, words_p[st.n[i]], st.cos_golden[i]);
    keep = keep + out[st.n[0]];
  });
  std::printf(
      "%s: Verilator %.3g cycles/s; golden spec_squarings(k = %d) %.3g samples/s, same run "
      "(ratio %.3g)\n",
      kTool.c_str(), cycles, cfg.k, golden, cycles / golden);
  return {{"verilator_cycles_per_s", cycles},
          {"golden_samples_per_s", golden},
          {"seconds_each", bench_seconds}};
}

// The checks of the options that CLI11 does not make: 0, or 2 after saying why.
int check_options(const HwConfig& cfg, Options& o) {
  if (const std::string why = brdf::cost::check_rtl_stage_options(o); !why.empty())
    return fail(2, why);
  if (!o.fault.empty()) {
    const int word_bits = brdf::squarings_word_bits(cfg.k, cfg.prom_format());
    const auto fault = brdf::cli::parse_unsigned_pair(o.fault, ':', INT32_MAX);
    o.fault_addr = fault ? static_cast<int>(fault->first) : -1;
    o.fault_bit = fault ? static_cast<int>(fault->second) : -1;
    if (!fault || o.fault_addr >= fmt::kPromDepth || o.fault_bit >= word_bits)
      return fail(2, "--fault-prom: expected ADDR:BIT, ADDR 0..1023, BIT 0.." +
                         std::to_string(word_bits - 1) + ", got '" + o.fault + "'");
  }
  if (const std::string why = brdf::cost::check_config(cfg); !why.empty()) return fail(2, why);
  return 0;
}

int run(const HwConfig& cfg, const Options& o) {
  std::vector<uint32_t> words, golden_words;
  build_proms(cfg, words, golden_words);
  return brdf::cost::run_rtl_stage(
      kTool, cfg, o, cfg.golden_widths(), [&] { return Rtl(words).measure_latency(); },
      [&](int latency, brdf::cost::RangeAccuracy& acc) {
        return measure_accuracy(cfg, o, words, latency, acc);
      },
      [&] { return measure_speed(cfg, o.bench_seconds, words, golden_words); });
}

}  // namespace

int main(int argc, char** argv) {
  // Progress and results in order when stdout is a pipe.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const HwConfig cfg = compiled_config();
  brdf::cli::App app{"The cost sweep's configuration " + cfg.id +
                     " in the Verilated RTL (k = " + std::to_string(cfg.k) + ", cos SQ1." +
                     std::to_string(cfg.cos_frac) + ", a UQ" +
                     std::to_string(cfg.a_word - cfg.a_frac) + "." + std::to_string(cfg.a_frac) +
                     "): latency, accuracy over every cos code of every n, Verilator cycles/s."};
  Options o;
  brdf::cost::add_rtl_stage_options(app, o);
  app.add_option("--fault-prom", o.fault, "flip bit BIT of the RTL's PROM word ADDR (ADDR:BIT)");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  if (const int rc = check_options(cfg, o); rc != 0) return rc;
  return run(cfg, o);
}
