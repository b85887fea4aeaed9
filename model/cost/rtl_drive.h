// What the cost sweep's RTL stages (rtl_cost.cpp for the block,
// rtl_pow_cost.cpp for the pow unit) do with a Verilated model of
// brdf_block's ports: the latency, every cos code of one n back to back,
// and a timed loop. Model is a Verilated top with those ports; tick clocks
// it once.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "brdf/cli.h"
#include "brdf/format.h"
#include "brdf/parallel.h"
#include "code_accuracy.h"
#include "config.h"
#include "results.h"

namespace brdf::cost {

// The options of every RTL stage (brdf-cost-rtl-<id>).
struct RtlStageOptions {
  std::string out_path;
  std::vector<int> ns;
  unsigned threads = 2;
  double bench_seconds = 1.0;
};

// Its command line: the exit codes, --out, --n-list, --threads, --bench-seconds.
inline void add_rtl_stage_options(cli::App& app, RtlStageOptions& o) {
  app.exit_codes("0 done, 1 the RTL differs from the golden model, 2 bad usage or output.");
  app.add_option("--out", o.out_path, "write the figures to this JSON file");
  cli::add_n_list(app, o.ns);
  cli::add_threads(app, o.threads, "threads for the accuracy run");
  app.add_option("--bench-seconds", o.bench_seconds,
                 "time each speed loop this long (0: no speed figures)")
      ->capture_default_str();
}

// What CLI11 does not check, and the output before the work: "" or why not.
inline std::string check_rtl_stage_options(const RtlStageOptions& o) {
  if (!(o.bench_seconds >= 0 && o.bench_seconds <= 60))
    return "--bench-seconds: expected 0..60, got " + std::to_string(o.bench_seconds);
  return check_json_output(o.out_path);
}


// Clock edges from one valid sample to its out_valid_o, the pipeline empty
// before; 0 when it never comes within `limit`.
template <typename Model, typename Tick>
int measure_latency(Model& top, Tick tick, int limit = 64) {
  top.in_valid_i = 1;
  top.n_i = 1;
  top.cos_i = 0;
  tick();
  top.in_valid_i = 0;
  for (int edges = 1; edges <= limit; ++edges) {
    if (top.out_valid_o) {
      for (int i = 0; i < limit; ++i) tick();  // drain
      return edges;
    }
    tick();
  }
  return 0;
}

// spec_o for n at cos codes 0 .. 2^cos_frac (0 .. 1.0), back to back;
// throws when out_valid_o does not follow in_valid_i at the given latency.
template <typename Model, typename Tick>
std::vector<uint32_t> every_code(Model& top, Tick tick, uint32_t n, int cos_frac, int latency) {
  const size_t codes = (size_t{1} << cos_frac) + 1;
  std::vector<uint32_t> out;
  out.reserve(codes);
  const size_t lat = static_cast<size_t>(latency);
  for (size_t i = 0; i < codes + lat; ++i) {
    const bool valid = i < codes;
    top.in_valid_i = valid;
    top.n_i = n;
    top.cos_i = valid ? static_cast<uint32_t>(i) : 0u;
    tick();
    const bool due = i + 1 >= lat && i + 1 - lat < codes;
    if (static_cast<bool>(top.out_valid_o) != due)
      throw std::runtime_error("out_valid_o is " + std::to_string(top.out_valid_o) + " at cycle " +
                               std::to_string(i) + " of n=" + std::to_string(n) + "; expected " +
                               std::to_string(due));
    if (due) out.push_back(top.spec_o);
  }
  return out;
}

// Runs batch() (`steps_per_batch` steps each) until `seconds` have passed:
// steps per second.
template <typename Batch>
double steps_per_second(double seconds, size_t steps_per_batch, Batch batch) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  size_t steps = 0;
  do {
    batch();
    steps += steps_per_batch;
  } while (elapsed() < seconds);
  return static_cast<double>(steps) / elapsed();
}

// The accuracy over every cos code of each n of ns, on `threads` workers.
// Each worker builds its model with make() and gets n's outputs from
// codes(model, n); mismatch(n, out) names the first output that differs
// from the golden model ("" if none). Empty, or the first failure: the
// model's, or a mismatch.
template <typename Make, typename Codes, typename Mismatch>
std::string accuracy_over_n(const std::string& tool, const std::vector<int>& ns, unsigned threads,
                            int cos_frac, int out_frac, Make make, Codes codes, Mismatch mismatch,
                            RangeAccuracy& acc) {
  std::vector<CodeAccuracy> per_n(fmt::kNMax + 1);
  std::atomic<int> done{0};
  std::mutex error_mutex;
  std::string first_mismatch, run_error;
  const auto t0 = std::chrono::steady_clock::now();
  parallel_workers(ns.size(), threads, [&](WorkQueue& queue) {
    try {
      auto model = make();
      while (const std::optional<size_t> i = queue.next()) {
        const int n = ns[*i];
        const std::vector<uint32_t> out = codes(*model, n);
        if (std::string why = mismatch(n, out); !why.empty()) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (first_mismatch.empty()) first_mismatch = std::move(why);
        }
        per_n[static_cast<size_t>(n)] =
            code_accuracy(out, ideal_at(cos_frac, n), cos_frac, out_frac, n);
        const int d = ++done;
        if (d % 100 == 0 || d == static_cast<int>(ns.size()))
          std::fprintf(
              stderr, "%s: %d of %zu n, %zu cos codes each, %.1f s\n", tool.c_str(), d, ns.size(),
              out.size(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (run_error.empty()) run_error = e.what();
    }
  });
  if (!run_error.empty()) return "RTL: " + run_error;
  if (!first_mismatch.empty()) return first_mismatch;
  for (const int n : ns) accumulate(acc, n, per_n[static_cast<size_t>(n)]);
  return {};
}

// The figures' line of an RTL stage.
inline void print_accuracy(const std::string& tool, int latency, const RangeAccuracy& acc) {
  std::printf(
      "%s: latency %d; worst rel %.4g %% (n <= 512), %.4g %% (n <= 1000, at n = %d), abs %.4g, "
      "%s; with the input rounded %.4g %%\n",
      tool.c_str(), latency, 100 * acc.rel_512.value, 100 * acc.rel_1000.value, acc.rel_1000.n,
      acc.abs.value, acc.monotonic ? "monotonic" : "NOT monotonic",
      100 * acc.rel_rounded_1000.value);
}

// The stage's JSON for brdf-cost report, written to path: empty, or why not.
inline std::string write_rtl_figures(const std::string& tool, const std::string& path,
                                     const HwConfig& cfg, int latency, bool golden_checked,
                                     const RangeAccuracy& acc, const nlohmann::json& speed) {
  const nlohmann::json j = {{"tool", "brdf-cost-rtl"},   {"config", to_json(cfg)},
                            {"latency_cycles", latency}, {"golden_checked", golden_checked},
                            {"accuracy", to_json(acc)},  {"speed", speed}};
  if (std::string why = write_json(path, j); !why.empty()) return why;
  std::fprintf(stderr, "%s: wrote %s\n", tool.c_str(), path.c_str());
  return {};
}

// A stage's run: the latency that latency_of() measures against the
// configuration's (exit 1 if it differs), accuracy(latency, acc) over every
// code (its exit status), speed() when --bench-seconds is above 0, then the
// figures into --out. The exit status.
template <typename LatencyOf, typename Accuracy, typename Speed>
int run_rtl_stage(const std::string& tool, const HwConfig& cfg, const RtlStageOptions& o,
                  bool golden_widths, LatencyOf&& latency_of, Accuracy&& accuracy,
                  Speed&& speed) {
  const int latency = latency_of();
  if (latency != cfg.latency())
    return cli::fail(tool, 1,
                     "latency: the RTL gives out_valid_o " + std::to_string(latency) +
                         " edges after in_valid_i; expected " + std::to_string(cfg.latency()));
  RangeAccuracy acc;
  if (const int rc = accuracy(latency, acc); rc != 0) return rc;
  const nlohmann::json figures = o.bench_seconds > 0 ? speed() : nlohmann::json(nullptr);
  if (o.out_path.empty()) return 0;
  if (const std::string why =
          write_rtl_figures(tool, o.out_path, cfg, latency, golden_widths, acc, figures);
      !why.empty())
    return cli::fail(tool, 2, why);
  return 0;
}

}  // namespace brdf::cost
