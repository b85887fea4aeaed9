#pragma once
// The exhaustive check of a Verilated lanes model, shared by brdf-exhaustive
// (the block, tb/exhaustive/brdf_lanes.v) and brdf-pow-exhaustive (the pow
// unit, brdf_pow_lanes): the outputs of one cycle packed in one word, the
// in_valid_i pattern, the jobs of the threads, and check_lanes(), which
// clocks every unit of the model through every n of a job and compares each
// output with its golden value at the unit's latency.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "brdf/cli.h"
#include "brdf/format.h"
#include "brdf/parallel.h"
#include "brdf/stopwatch.h"
#include "brdf/verilated_block.h"

namespace brdf::exhaustive {

constexpr uint32_t kCosCodes = 1u << fmt::kCosBits;
constexpr uint32_t kCosMask = kCosCodes - 1;

// The three outputs of one cycle in one word, compared at once.
constexpr uint32_t pack(uint32_t spec, bool range_err, bool valid) {
  return spec | uint32_t{range_err} << fmt::kOutBits | uint32_t{valid} << (fmt::kOutBits + 1);
}
constexpr uint32_t packed_spec(uint32_t p) { return p & ((1u << fmt::kOutBits) - 1); }
constexpr bool packed_range_err(uint32_t p) { return (p >> fmt::kOutBits) & 1u; }
constexpr bool packed_valid(uint32_t p) { return (p >> (fmt::kOutBits + 1)) & 1u; }

inline std::string describe(uint32_t p) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "spec=0x%05x range_err=%d out_valid=%d", packed_spec(p),
                packed_range_err(p), packed_valid(p));
  return buf;
}

// in_valid_i for a vector: a fixed pseudo-random pattern, so that bubbles
// sit anywhere; the data path loads regardless, out_valid_o must follow.
constexpr bool in_valid_of(uint32_t n, uint32_t cos) {
  return (((cos * 2654435761u) >> 31) ^ (n & 1u)) == 0;
}

struct Mismatch {
  uint32_t n = 0;
  uint32_t cos = 0;
  uint32_t expected = 0;
  uint32_t got = 0;
  uint64_t cycle = 0;  // cycle of the output, counted from the end of reset
  int unit = -1;       // -1: a model of one unit
};

// One thread's share: n in [n_lo, n_hi] times every cos code of the run.
struct Job {
  uint32_t n_lo = 0;
  uint32_t n_hi = 0;
  uint64_t vectors = 0;
  std::optional<Mismatch> mismatch;
  std::string refused;  // why the job could not run
};

// The golden model alone over the jobs' ranges, one thread a job, for the
// runs' reference figure: run(n_lo, n_hi) returns a checksum of its outputs
// (so that the loop is not optimised away); the seconds and their sum.
struct GoldenAlone {
  double seconds = 0;
  uint32_t checksum = 0;
};
template <typename Run>
GoldenAlone time_golden_alone(const std::vector<Job>& jobs, Run run) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<uint32_t> sums(jobs.size());
  brdf::parallel_for(jobs.size(), jobs.size(),
                     [&](size_t i) { sums[i] = run(jobs[i].n_lo, jobs[i].n_hi); });
  GoldenAlone g;
  g.seconds = brdf::seconds_since(t0);
  for (uint32_t s : sums) g.checksum += s;
  return g;
}

// n_lo..n_hi in at most `threads` jobs of nearly equal size.
inline std::vector<Job> split_jobs(uint32_t n_lo, uint32_t n_hi, unsigned threads) {
  const uint32_t count = n_hi - n_lo + 1;
  const unsigned parts = std::max(1u, std::min<unsigned>(threads, count));
  std::vector<Job> jobs;
  for (uint32_t i = 0, start = n_lo; i < parts; ++i) {
    const uint32_t size = count / parts + (i < count % parts ? 1 : 0);
    jobs.push_back(Job{start, start + size - 1, 0, {}, {}});
    start += size;
  }
  return jobs;
}

// --n-range LO:HI into n_lo, n_hi (untouched when text is empty): "" or
// the line that refuses it.
inline std::string parse_n_range(const std::string& text, uint32_t& n_lo, uint32_t& n_hi) {
  if (text.empty()) return {};
  const auto r = cli::parse_unsigned_pair(text, ':', fmt::kPromDepth - 1);
  if (!r || r->first > r->second)
    return "--n-range: expected LO:HI with 0 <= LO <= HI <= " +
           std::to_string(fmt::kPromDepth - 1) + ", got '" + text + "'";
  n_lo = static_cast<uint32_t>(r->first);
  n_hi = static_cast<uint32_t>(r->second);
  return {};
}

// --n-range LO:HI, as every lanes tool takes it (parse_n_range reads it).
inline void add_n_range(cli::App& app, std::string& n_range) {
  app.add_option(
      "--n-range", n_range,
      "n codes LO:HI, inclusive (default 0:" + std::to_string(fmt::kPromDepth - 1) + ")");
}

// The options brdf-pow-exhaustive and brdf-seg-exhaustive share:
// --check-trace (what it takes: trace_help), --threads, --fault-lane
// (0..lanes - 1, the lane whose copy the option fault_option corrupts) and
// --time-golden.
struct LaneRunOptions {
  std::string check_trace;
  std::string n_range;
  std::string fault_text;  // of the option fault_option
  unsigned threads = 2;
  int fault_lane = 0;
  bool time_golden = false;

  // With --check-trace, "" or the line that refuses the options a trace
  // check does not take.
  std::string trace_conflict(const std::string& fault_option) const {
    if (check_trace.empty() || (fault_text.empty() && n_range.empty() && !time_golden)) return {};
    return "--check-trace: checks a trace alone; drop " + fault_option +
           ", --n-range and --time-golden";
  }
};
inline void add_lane_run_options(cli::App& app, LaneRunOptions& o, int lanes,
                                 const std::string& fault_option, const std::string& trace_help) {
  app.add_option("--check-trace", o.check_trace,
                 trace_help +
                     " (trace_check.h), against the golden model, instead of running "
                     "the RTL");
  cli::add_threads(app, o.threads, "worker threads, each with its own model");
  app.add_option("--fault-lane", o.fault_lane, "the lane whose copy " + fault_option + " corrupts")
      ->capture_default_str()
      ->check(cli::Range(0, lanes - 1));
  app.add_flag("--time-golden", o.time_golden,
               "then time the golden model(s) alone over the same codes, for the ratio");
}

// One flipped bit of one lane's copy of a PROM image: a planted fault.
struct LaneFault {
  int address = 0;
  int bit = 0;
  int lane = 0;  // with the lanes: the one lane whose PROM copy has it
};

// --fault-prom ADDR:BIT of an image of `depth` words of `word_bits` into
// fault (untouched when text is empty): "" or the line that refuses it.
inline std::string parse_lane_fault(const std::string& text, int lane, int depth, int word_bits,
                                    std::optional<LaneFault>& fault) {
  if (text.empty()) return {};
  const auto f = cli::parse_unsigned_pair(text, ':', INT32_MAX);
  if (!f || f->first >= static_cast<uint64_t>(depth) ||
      f->second >= static_cast<uint64_t>(word_bits))
    return "--fault-prom: expected ADDR:BIT with ADDR 0.." + std::to_string(depth - 1) +
           " and BIT 0.." + std::to_string(word_bits - 1) + ", got '" + text + "'";
  fault = LaneFault{static_cast<int>(f->first), static_cast<int>(f->second), lane};
  return {};
}

// The model's first evaluation and one clock of reset (brdf/verilated_block.h).
using verilated::start_model;

// The lane of a unit's PROM from the DPI scope that asks: "g_lane[L]" in
// every lanes model; -1 for none.
inline int lane_of_scope(const char* scope) {
  const char* at = std::strstr(scope, "g_lane[");
  return at != nullptr ? std::atoi(at + 7) : -1;
}

// Checks a lanes model that holds kUnits = kConfigs x kLanes units (unit u:
// configuration u / kLanes, lane u % kLanes), out of reset, for
// every n of the job: lane l takes the cos codes codes[l], codes[l + kLanes],
// ..., so that every lane reads every ROM word and sees cos codes across the
// whole range; past the last code (a count that kLanes does not divide) a
// lane repeats the last one, checked again but not counted. Each clock
// compares what every unit shows with what is due from the vector it took
// its configuration's latency[k] clocks earlier (a ring of kRing >= every
// latency rows, best kRing = the latency where all configurations share
// one; after reset every unit shows 0), then drives the next
// vectors; the last results are drained with n = 0, cos = 0, not valid.
// golden(n) gives a function (configuration, cos code) -> pack(spec,
// range_err, false).
template <int kLanes, int kConfigs, int kRing, typename Model, typename Golden>
void check_lanes(Model& m, const int (&latency)[kConfigs], const std::vector<uint32_t>& codes,
                 Golden&& golden, std::atomic<bool>& stop, Job& job) {
  constexpr int kUnits = kConfigs * kLanes;
  for (int k = 0; k < kConfigs; ++k)
    if (latency[k] < 1 || latency[k] > kRing) {
      job.refused =
          "a latency of " + std::to_string(latency[k]) + ", expected 1.." + std::to_string(kRing);
      return;
    }
  // Arrays of their own, so that the compiler sees they alias nothing of
  // the model's and can vectorize the loops over the lanes.
  uint32_t expected[kRing][kUnits] = {};  // pack(0, false, false): the reset's
  uint32_t input[kRing][kUnits] = {};     // n << kCosBits | cos, for the message
  uint32_t row = 0;
  uint64_t cycle = 0;

  // One clock: compare what every unit shows now with what is due, then
  // drive the next vectors (n is already on n_i; lane l's cos code cos[l],
  // unit (k, l)'s output want[k * stride + l]) and clock them in.
  auto step = [&](uint32_t n, const uint32_t* cos, const uint32_t* want, size_t stride) -> bool {
    uint32_t diff = 0;
    for (int u = 0; u < kUnits; ++u)
      diff |= pack(m.spec_o[u], m.range_err_o[u], m.out_valid_o[u]) ^ expected[row][u];
    if (diff != 0) {
      for (int u = 0; u < kUnits; ++u) {
        const uint32_t got = pack(m.spec_o[u], m.range_err_o[u], m.out_valid_o[u]);
        if (got == expected[row][u]) continue;
        const uint32_t in = input[row][u];
        job.mismatch =
            Mismatch{in >> fmt::kCosBits, in & kCosMask, expected[row][u], got, cycle, u};
        break;
      }
      return false;
    }
    for (int k = 0; k < kConfigs; ++k) {
      const uint32_t late = row + static_cast<uint32_t>(latency[k]);
      const uint32_t at = late >= kRing ? late - kRing : late;
      for (int l = 0; l < kLanes; ++l) {
        const int u = k * kLanes + l;
        const uint32_t w = want[k * stride + l];
        expected[at][u] = w;
        input[at][u] = n << fmt::kCosBits | cos[l];
        m.in_valid_i[u] = packed_valid(w);
        m.cos_i[u] = cos[l];
      }
    }
    row = row + 1 == kRing ? 0 : row + 1;
    ++cycle;
    m.clk_i = 0;
    m.eval();
    m.clk_i = 1;
    m.eval();
    return true;
  };

  // The golden outputs of a chunk of steps first, in one tight loop per
  // configuration (chunk_want: configuration k's from k * kChunkCodes on).
  const size_t steps = (codes.size() + kLanes - 1) / kLanes;
  constexpr size_t kChunk = 256;
  constexpr size_t kChunkCodes = kChunk * kLanes;
  std::vector<uint32_t> chunk_cos(kChunkCodes), chunk_want(kConfigs * kChunkCodes);
  bool ok = true;
  for (uint32_t n = job.n_lo; ok && n <= job.n_hi; ++n) {
    if (stop.load(std::memory_order_relaxed)) break;
    for (int u = 0; u < kUnits; ++u) m.n_i[u] = n;
    const auto at_n = golden(n);
    for (size_t s0 = 0; ok && s0 < steps; s0 += kChunk) {
      const size_t chunk = std::min(kChunk, steps - s0);
      for (size_t i = 0; i < chunk * kLanes; ++i) {
        const uint32_t cos = codes[std::min(s0 * kLanes + i, codes.size() - 1)];
        chunk_cos[i] = cos;
        chunk_want[i] = at_n(0, cos) | pack(0, false, in_valid_of(n, cos));
      }
      for (int k = 1; k < kConfigs; ++k) {
        uint32_t* want = &chunk_want[k * kChunkCodes];
        for (size_t i = 0; i < chunk * kLanes; ++i) {
          const uint32_t cos = chunk_cos[i];
          want[i] = at_n(k, cos) | pack(0, false, in_valid_of(n, cos));
        }
      }
      for (size_t s = 0; ok && s < chunk; ++s)
        ok = step(n, &chunk_cos[s * kLanes], &chunk_want[s * kLanes], kChunkCodes);
    }
    if (ok) job.vectors += codes.size();
  }
  // Drain the pipelines.
  const uint32_t idle_cos[kLanes] = {};
  uint32_t idle[kUnits];
  const auto at_0 = golden(0);
  for (int u = 0; u < kUnits; ++u) idle[u] = at_0(u / kLanes, 0);
  for (int u = 0; u < kUnits; ++u) m.n_i[u] = 0;
  for (int i = 0; ok && i < kRing && !stop.load(std::memory_order_relaxed); ++i)
    ok = step(0, idle_cos, idle, kLanes);
  if (!ok) stop = true;
}

}  // namespace brdf::exhaustive
