// The RTL stage of a rival to the block (brdf-cost-rtl-<id> of a pow or
// seg row: rtl_pow_cost.cpp, rtl_seg_cost.cpp): a Verilated unit with
// brdf_block's ports and a golden function it must equal bit for bit. The
// stage measures
//   - the latency in cycles, from in_valid_i to out_valid_o;
//   - the accuracy from the RTL's own output at every cos code of every n,
//     each output compared with the golden function: exit 1 on any
//     difference;
//   - Verilator cycles per second beside the golden function on the same
//     stimulus in the same run,
// and writes them as JSON for brdf-cost report (rtl_drive.h does the
// driving). Only the Verilated executables include it: it needs the
// Verilated model's headers.
#pragma once

#include <verilated.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "brdf/cli.h"
#include "brdf/format.h"
#include "code_accuracy.h"
#include "config.h"
#include "rtl_drive.h"

namespace brdf::cost {

// The Verilated unit Top, started (its ROMs named, reset) by start(top).
template <typename Top>
class UnitRtl {
 public:
  template <typename Start>
  explicit UnitRtl(Start&& start) : top_(&context_, "TOP") {
    start(top_);
  }
  UnitRtl(const UnitRtl&) = delete;
  UnitRtl& operator=(const UnitRtl&) = delete;
  ~UnitRtl() { top_.final(); }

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
  Top& top() { return top_; }

 private:
  VerilatedContext context_;
  Top top_;
};

// What a rival's stage is given: its tool name, the golden function's name
// in the messages ("the golden pow unit"), make() a new started UnitRtl (a
// std::unique_ptr), and golden(n_bits, cos_bits) the golden spec_o of the
// raw inputs (out-of-range values included).
template <typename Make, typename Golden>
struct UnitStage {
  std::string tool, golden_name;
  Make make;
  Golden golden;
};
template <typename Make, typename Golden>
UnitStage<Make, Golden> unit_stage(std::string tool, std::string golden_name, Make make,
                                   Golden golden) {
  return {std::move(tool), std::move(golden_name), std::move(make), std::move(golden)};
}

// Accuracy: every code of every n of o.ns, on o.threads models, each output
// against the golden function. 0, or the exit status after saying why.
template <typename Stage>
int measure_unit_accuracy(const Stage& s, const RtlStageOptions& o, int latency,
                          RangeAccuracy& acc) {
  const std::string why = accuracy_over_n(
      s.tool, o.ns, o.threads, fmt::kCosFrac, fmt::kOutFrac, s.make,
      [&](auto& rtl, int n) { return rtl.every_code(static_cast<uint32_t>(n), latency); },
      [&](int n, const std::vector<uint32_t>& out) -> std::string {
        for (uint32_t c = 0; c < out.size(); ++c) {
          const uint32_t g = s.golden(static_cast<uint32_t>(n), c);
          if (out[c] != g)
            return "at n=" + std::to_string(n) + ", cos code " + std::to_string(c) +
                   " the RTL gives " + std::to_string(out[c]) + ", " + s.golden_name + " " +
                   std::to_string(g);
        }
        return {};
      },
      acc);
  if (!why.empty()) return cli::fail(s.tool, 1, why);
  std::printf("%s: the RTL equals %s at every code of %zu n\n", s.tool.c_str(),
              s.golden_name.c_str(), o.ns.size());
  print_accuracy(s.tool, latency, acc);
  return 0;
}

// Speed: the Verilated unit alone, then the golden function, same inputs
// (raw n and cos bits, out-of-range values included). 2^12 of them stay in
// the L2 cache, as in rtl_cost.cpp.
template <typename Stage>
nlohmann::json measure_unit_speed(const Stage& s, double bench_seconds) {
  constexpr size_t kSize = 1 << 12;
  std::vector<uint32_t> n(kSize), cos(kSize);
  std::mt19937 rng(1);
  for (size_t i = 0; i < kSize; ++i) {
    n[i] = rng() & ((1u << fmt::kNBits) - 1);
    cos[i] = rng() & ((1u << fmt::kCosBits) - 1);
  }
  const auto rate = [&](auto batch) { return steps_per_second(bench_seconds, kSize, batch); };
  const auto rtl = s.make();
  auto& top = rtl->top();
  uint64_t sink = 0;
  const double cycles = rate([&] {
    top.in_valid_i = 1;
    for (size_t i = 0; i < kSize; ++i) {
      top.n_i = n[i];
      top.cos_i = cos[i];
      rtl->tick();
      sink += top.spec_o;
    }
  });
  std::vector<uint32_t> out(kSize);
  const double golden_rate = rate([&] {
    for (size_t i = 0; i < kSize; ++i) out[i] = s.golden(n[i], cos[i]);
    sink += out[n[0]];
  });
  volatile uint64_t keep = sink;
  (void)keep;
  std::printf("%s: Verilator %.3g cycles/s; %s %.3g samples/s, same run (ratio %.3g)\n",
              s.tool.c_str(), cycles, s.golden_name.c_str(), golden_rate, cycles / golden_rate);
  return {{"verilator_cycles_per_s", cycles},
          {"golden_samples_per_s", golden_rate},
          {"seconds_each", bench_seconds}};
}

// A stage's options of its own: add() puts them on the command line,
// check() runs after parsing and before the work, "" or why they are bad
// (exit 2).
struct StageExtras {
  std::function<void(cli::App&)> add;
  std::function<std::string()> check;
};

// The whole stage of cfg: its command line (about: the --help text), the
// latency, the accuracy, the speed, the JSON. The exit status.
template <typename Stage>
int run_unit_stage(const Stage& s, const HwConfig& cfg, const std::string& about, int argc,
                   char** argv, const StageExtras& extras = {}) {
  cli::App app{about};
  RtlStageOptions o;
  add_rtl_stage_options(app, o);
  if (extras.add) extras.add(app);
  if (const auto rc = cli::parse(app, argc, argv, s.tool)) return *rc;
  std::string why = check_rtl_stage_options(o);
  if (why.empty() && extras.check) why = extras.check();
  if (!why.empty()) return cli::fail(s.tool, 2, why);
  return run_rtl_stage(
      s.tool, cfg, o, true, [&] { return s.make()->measure_latency(); },
      [&](int latency, RangeAccuracy& acc) { return measure_unit_accuracy(s, o, latency, acc); },
      [&] { return measure_unit_speed(s, o.bench_seconds); });
}

}  // namespace brdf::cost
