// brdf-exhaustive: every (n, cos) input code through the Verilated
// brdf_block, one per clock, compared bit for bit with the golden datapath
// (brdf::fixed::spec with a from brdf::prom_table()) at the fixed latency.
// An image of a block with k squaring stages (its manifest says k) runs the
// RTL Verilated with Squarings = k against fixed::spec_squarings and
// prom_table_squarings(k), at latency 4 + k: one Verilated class per k.
//
// The PROM image is checked first (brdf::load_checked_prom, then equal to
// prom_table()) and handed to the model's driver (model/verilated/brdf), whose
// RTL reads it at run time, so that a fault can be injected into the RTL's
// copy alone (--fault-prom).
//
// --trace FILE writes the RTL's waveform (FST or VCD, docs/waveforms.md; one
// thread; meant for a few n with --n-range: about 50 bytes of FST a cycle,
// 2^18 cycles per n), that of a failing run too.
//
// Exit: 0 all equal, 1 a mismatch (or an image that differs from
// prom_table()), 2 bad usage or an unreadable/malformed image.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Vbrdf_block.h"
#include "Vbrdf_block_k1.h"
#include "Vbrdf_block_k2.h"
#include "Vbrdf_block_k3.h"
#if BRDF_CASE_LANES > 0
#include "Vbrdf_lanes_case_k0.h"
#if BRDF_CASE_ALL_K
#include "Vbrdf_lanes_case_k1.h"
#include "Vbrdf_lanes_case_k2.h"
#include "Vbrdf_lanes_case_k3.h"
#endif
#endif
#include "Vbrdf_lanes_k0.h"
#include "Vbrdf_lanes_k1.h"
#include "Vbrdf_lanes_k2.h"
#include "Vbrdf_lanes_k3.h"
#include "Vbrdf_lanes_p1_k0.h"
#if BRDF_PIPELINED_ALL_K
#include "Vbrdf_lanes_p1_k1.h"
#include "Vbrdf_lanes_p1_k2.h"
#include "Vbrdf_lanes_p1_k3.h"
#endif
#include "brdf/cli.h"
#include "brdf/datapath.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/parallel.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"
#include "brdf/verilated_block.h"
#include "lane_check.h"
#include "wave_io.h"

namespace {

namespace fmt = brdf::fmt;
namespace fixed = brdf::fixed;

using namespace brdf::exhaustive;  // NOLINT: the checks' shared vocabulary

constexpr const char* kTool = "brdf-exhaustive";

// The lanes of tb/exhaustive/brdf_lanes.v: blocks clocked by one eval(),
// for the "file" PROM and the case ROM (0: not built).
constexpr int kLanes = BRDF_LANES;
constexpr int kCaseLanes = BRDF_CASE_LANES;

using Fault = LaneFault;

enum class Driven { kLanesFile, kLanesCase, kSingleBlock, kLanesPipelined };

struct Shared {
  int squarings;                           // of the block and the image
  Driven driven;                           // which Verilated model
  int pipeline;                            // its Pipeline: 1 for kLanesPipelined
  const std::vector<uint32_t>* table;      // golden words, prom_table_squarings()
  const std::vector<uint32_t>* image;      // the checked image, for the RTL
  const std::vector<uint32_t>* cos_codes;  // the cos_i codes driven per n
  std::optional<Fault> fault;
  std::string fst_path;  // "": no waveform; else the one thread writes it
  std::atomic<bool> stop{false};
};

// The waveform's time base, ps: a clock of 10 ns, as in brdf-lockstep's.
using brdf::verilated::kPeriodPs;

// The golden datapath of the block under test.
uint32_t golden_spec(const Shared& sh, uint32_t word, uint32_t cos) {
  return fixed::spec_squarings(sh.squarings, word, cos);
}

// Model: the Verilated class of the block's Squarings, kLatency its latency.
template <typename Model, int kLatency>
void run_rtl(Shared& sh, Job& job) {
  namespace vl = brdf::verilated;
  std::optional<vl::PromFault> fault;
  if (sh.fault) fault = vl::PromFault{sh.fault->address, sh.fault->bit};
  vl::VerilatedBlock<Model> block(vl::PromImage::of_words(*sh.image, fault));
  if (!block.prom_loaded() && sh.fault) {
    job.refused = "--fault-prom: this netlist has its image built in";
    return;
  }
  // Closed on every way out, a mismatch's included.
  if (!sh.fst_path.empty()) block.open_trace(sh.fst_path);
  Model& m = block.top();

  // Cycle k >= 1 after the reset drives its inputs at k * 10 ns + 5 ns and
  // clocks them in 5 ns later.
  block.reset();

  // expected[k]: the outputs due kLatency cycles after the input stored at
  // k; until then the reset values (0, not valid, no range error).
  uint32_t expected[kLatency] = {};
  uint32_t input[kLatency] = {};  // n << kCosBits | cos, for the message
  int k = 0;
  uint64_t cycle = 0;
  const std::vector<uint32_t>& codes = *sh.cos_codes;

  // One clock: compare what the outputs show now, then drive and clock.
  auto step = [&](uint32_t n, uint32_t cos, uint32_t want) -> bool {
    const uint32_t got = pack(m.spec_o, m.range_err_o, m.out_valid_o);
    if (got != expected[k]) {
      job.mismatch =
          Mismatch{input[k] >> fmt::kCosBits, input[k] & kCosMask, expected[k], got, cycle};
      return false;
    }
    expected[k] = want;
    input[k] = n << fmt::kCosBits | cos;
    k = k + 1 == kLatency ? 0 : k + 1;
    ++cycle;
    m.in_valid_i = packed_valid(want);
    m.n_i = n;
    m.cos_i = cos;
    m.clk_i = 0;
    block.eval_at(cycle * kPeriodPs + kPeriodPs / 2);
    m.clk_i = 1;
    block.eval_at((cycle + 1) * kPeriodPs);
    return true;
  };

  for (uint32_t n = job.n_lo; n <= job.n_hi; ++n) {
    if (sh.stop.load(std::memory_order_relaxed)) return;
    const uint32_t a = (*sh.table)[n];
    const bool range_err = fixed::range_error(n);
    for (const uint32_t cos : codes) {
      const uint32_t want = pack(golden_spec(sh, a, cos), range_err, in_valid_of(n, cos));
      if (!step(n, cos, want)) {
        sh.stop = true;
        return;
      }
    }
    job.vectors += codes.size();
  }
  // Drain the pipeline: the last kLatency results.
  for (int i = 0; i < kLatency; ++i) {
    if (!step(0, 0, pack(golden_spec(sh, (*sh.table)[0], 0), fixed::range_error(0), false))) {
      sh.stop = true;
      return;
    }
  }
}

// The lanes' first evaluation (clock low, out of reset, inputs 0), which
// runs the initial blocks: each "file" PROM reads its lane's own copy of the
// image (a pipe is read once), the fault in its lane's. Then the reset.
// False: no PROM asked for an image (the case ROM, a mutant netlist).
template <typename Model, int kLaneCount>
bool start_lanes(const Shared& sh, Model& m) {
  namespace vl = brdf::verilated;
  std::vector<vl::PromImage> images;
  for (int l = 0; l < kLaneCount; ++l) {
    std::optional<vl::PromFault> fault;
    if (sh.fault && sh.fault->lane == l) fault = vl::PromFault{sh.fault->address, sh.fault->bit};
    images.push_back(vl::PromImage::of_words(*sh.image, fault));
  }
  return start_model(m, [&images](const char* scope) {
           const int lane = lane_of_scope(scope);
           return lane >= 0 && lane < kLaneCount ? images[lane].path() : std::string();
         }) > 0;
}

// The lanes model (brdf_lanes.v, kLaneCount blocks of one Squarings),
// checked by check_lanes (lane_check.h) against the golden datapath.
template <typename Model, int kLatency, int kLaneCount>
void run_lanes(Shared& sh, Job& job) {
  VerilatedContext context;
  Model m(&context, "TOP");
  if (!start_lanes<Model, kLaneCount>(sh, m) && sh.fault) {
    job.refused = "--fault-prom: this model's PROMs have their words built in";
    m.final();
    return;
  }
  // The latency the datapath description gives (the ring holds the
  // format's, kLatency): the run proves it.
  const int latency[1] = {brdf::find_datapath("block")
                              .configuration(brdf::block_configuration(sh.squarings, sh.pipeline))
                              .latency};
  // k by value: a store to the chunk's words could alias sh.squarings.
  const auto golden = [&sh, k = sh.squarings](uint32_t n) {
    const uint32_t a = (*sh.table)[n];
    const bool range_err = fixed::range_error(n);
    return [k, a, range_err](int, uint32_t cos) {
      return pack(fixed::spec_squarings(k, a, cos), range_err, false);
    };
  };
  check_lanes<kLaneCount, 1, kLatency>(m, latency, *sh.cos_codes, golden, sh.stop, job);
  m.final();
}

// The golden function alone over the same codes: the reference speed.
uint32_t run_golden(const Shared& sh, uint32_t n_lo, uint32_t n_hi) {
  uint32_t sum = 0;
  for (uint32_t n = n_lo; n <= n_hi; ++n) {
    const uint32_t a = (*sh.table)[n];
    const bool range_err = fixed::range_error(n);
    for (const uint32_t cos : *sh.cos_codes)
      sum += pack(golden_spec(sh, a, cos), range_err, in_valid_of(n, cos));
  }
  return sum;
}

const char* table_name(int k) { return k == 0 ? "prom_table()" : "prom_table_squarings()"; }


// The Verilated class of each k, with its latency and lanes, for a generic
// lambda.
template <typename M, int L, int N>
struct ModelOf {
  using Model = M;
  static constexpr int kLatency = L;
  static constexpr int kLaneCount = N;
};

template <typename M0, typename M1, typename M2, typename M3, int kLaneCount, int kPipeline = 0,
          typename F>
void with_model_of_k(int k, F&& run) {
  switch (k) {
    case 0:
      return run(ModelOf<M0, fmt::latency(0, kPipeline), kLaneCount>{});
    case 1:
      return run(ModelOf<M1, fmt::latency(1, kPipeline), kLaneCount>{});
    case 2:
      return run(ModelOf<M2, fmt::latency(2, kPipeline), kLaneCount>{});
    default:
      return run(ModelOf<M3, fmt::latency(3, kPipeline), kLaneCount>{});
  }
}

void run_block(Shared& sh, Job& job) {
  auto single = [&](auto m) { run_rtl<typename decltype(m)::Model, decltype(m)::kLatency>(sh, job); };
  auto lanes = [&](auto m) {
    using M = decltype(m);
    run_lanes<typename M::Model, M::kLatency, M::kLaneCount>(sh, job);
  };
  switch (sh.driven) {
    case Driven::kSingleBlock:
      return with_model_of_k<Vbrdf_block, Vbrdf_block_k1, Vbrdf_block_k2, Vbrdf_block_k3, 1>(
          sh.squarings, single);
    case Driven::kLanesFile:
      return with_model_of_k<Vbrdf_lanes_k0, Vbrdf_lanes_k1, Vbrdf_lanes_k2, Vbrdf_lanes_k3,
                             kLanes>(sh.squarings, lanes);
    case Driven::kLanesPipelined:
#if BRDF_PIPELINED_ALL_K
      return with_model_of_k<Vbrdf_lanes_p1_k0, Vbrdf_lanes_p1_k1, Vbrdf_lanes_p1_k2,
                             Vbrdf_lanes_p1_k3, kLanes, 1>(sh.squarings, lanes);
#else
      if (sh.squarings == 0) return lanes(ModelOf<Vbrdf_lanes_p1_k0, fmt::latency(0, 1), kLanes>{});
      job.refused = "--pipeline 1: this build has the pipelined lanes of k = 0 only "
                    "(BRDF_EXHAUSTIVE_PIPELINED_ALL_K=ON builds every k)";
      return;
#endif
    case Driven::kLanesCase:
#if BRDF_CASE_LANES > 0 && BRDF_CASE_ALL_K
      return with_model_of_k<Vbrdf_lanes_case_k0, Vbrdf_lanes_case_k1, Vbrdf_lanes_case_k2,
                             Vbrdf_lanes_case_k3, kCaseLanes>(sh.squarings, lanes);
#elif BRDF_CASE_LANES > 0
      if (sh.squarings == 0) return lanes(ModelOf<Vbrdf_lanes_case_k0, fmt::latency(0), kCaseLanes>{});
      job.refused = "--prom-style case: this build has the case-ROM lanes of k = 0 only "
                    "(BRDF_EXHAUSTIVE_CASE_ALL_K=ON builds every k)";
      return;
#else
      job.refused = "--prom-style case: this build has no case-ROM lanes (BRDF_EXHAUSTIVE_CASE_LANES=0)";
      return;
#endif
  }
}

int usage_error(const std::string& what) { return brdf::cli::fail(kTool, 2, what); }

struct Options {
  std::string prom = std::string(BRDF_ROM_DIR) + "/a_coeffs.hex";
  bool prom_given = false;
  bool all_k = false;
  std::string manifest;
  std::string n_range;
  unsigned threads = 2;
  bool threads_given = false;
  bool in_range_only = false;
  std::string prom_style = "file";
  bool single_block = false;
  int pipeline = 0;
  std::string fault_text;
  int fault_lane = 0;
  bool fault_lane_given = false;
  std::string trace, trace_format;
  bool trace_given = false;
};

std::optional<int> parse_options(int argc, char** argv, Options& o) {
  brdf::cli::App app{
      "Drives every (n, cos) code through the Verilated brdf_block and compares each "
      "output with the golden datapath at latency " +
      std::to_string(fmt::kLatency) + " (" + std::to_string(fmt::kLatency) +
      " + k for an image of k squaring stages)."};
  app.exit_codes(
      "0 all equal, 1 a mismatch (or an image that differs from its table), 2 bad usage or an "
      "unreadable or malformed image.");
  brdf::cli::Option* prom =
      app.add_option("--prom", o.prom, "PROM image ($readmemh hex) checked and loaded into the RTL")
          ->capture_default_str();
  app.add_flag("--all-k", o.all_k,
               "every configuration in one run: the committed images of k = 0..3 (rom/), each "
               "over all codes, with each k's times and their sum");
  app.add_option("--manifest", o.manifest, "its JSON manifest (default: the image's .json)");
  add_n_range(app, o.n_range);
  brdf::cli::Option* threads =
      brdf::cli::add_threads(app, o.threads, "worker threads, each with its own model");
  app.add_flag("--in-range-only", o.in_range_only,
               "only n in " + std::to_string(fmt::kNMin) + ".." + std::to_string(fmt::kNMax) +
                   " and cos codes 0..1.0 plus a few outside");
  app.add_option("--prom-style", o.prom_style,
                 "the RTL's PROM: file ($readmemh of the image) or case (the generated "
                 "rom/a_coeffs*.v, its words built in)")
      ->capture_default_str()
      ->check(brdf::cli::IsMember({"file", "case"}));
  app.add_option("--pipeline", o.pipeline,
                 "the block's Pipeline: 1 runs the lanes of the pipelined block (docs/pipeline.md), "
                 "file PROM, at its latency")
      ->capture_default_str()
      ->check(brdf::cli::Range(0, fmt::kMaxPipeline));
  app.add_flag("--single-block", o.single_block,
               "drive one Verilated brdf_block (the model of the other benches) instead of " +
                   std::to_string(kLanes) + " lanes of it in one model");
  app.add_option("--fault-prom", o.fault_text,
                 "ADDR:BIT: flip that bit of the RTL's PROM word after the image check "
                 "(shows that a corrupted word is caught)");
  brdf::cli::Option* fault_lane =
      app.add_option("--fault-lane", o.fault_lane,
                     "the lane whose PROM copy --fault-prom corrupts (the others keep the image)")
          ->capture_default_str()
          ->check(brdf::cli::Range(0, kLanes - 1));
  brdf::cli::Option* trace = app.add_option(
      "--trace", o.trace,
      "write the RTL's waveform to this file (off by default; one thread; use --n-range)");
  app.add_option("--trace-format", o.trace_format, brdf::wave::kTraceFormatHelp)
      ->check(brdf::cli::IsMember({"vcd", "fst"}));
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return rc;
  o.threads_given = threads->count() > 0;
  o.trace_given = trace->count() > 0;
  o.prom_given = prom->count() > 0;
  o.fault_lane_given = fault_lane->count() > 0;
  return std::nullopt;
}

// The model the options ask for: 0, or 2 after saying why they conflict.
int choose_model(const Options& o, Driven& driven) {
  const bool single = o.single_block || o.trace_given;
  if (o.all_k && o.prom_given) return usage_error("--all-k runs the committed images; drop --prom");
  if (o.all_k && !o.manifest.empty())
    return usage_error("--all-k runs the committed images; drop --manifest");
  if (o.fault_lane_given && o.fault_text.empty())
    return usage_error("--fault-lane: names the lane of --fault-prom; expected --fault-prom too");
  if (single && o.fault_lane_given)
    return usage_error("--fault-lane: the single block has no lanes");
  if (single && o.prom_style == "case")
    return usage_error("--prom-style case: runs on the lanes; the single block (--single-block, "
                       "--trace) has the file PROM");
  if (o.pipeline != 0 && (single || o.prom_style == "case"))
    return usage_error("--pipeline 1: runs on the lanes of the file PROM; drop --single-block, "
                       "--trace and --prom-style case");
  driven = single                   ? Driven::kSingleBlock
           : o.prom_style == "case" ? Driven::kLanesCase
           : o.pipeline != 0        ? Driven::kLanesPipelined
                                    : Driven::kLanesFile;
  return 0;
}

// The n codes of the run, from --n-range and --in-range-only: 0, or 2 after saying why.
int n_bounds(const Options& o, uint32_t& n_lo, uint32_t& n_hi) {
  n_lo = 0, n_hi = fmt::kPromDepth - 1;
  if (const std::string why = parse_n_range(o.n_range, n_lo, n_hi); !why.empty())
    return usage_error(why);
  if (o.in_range_only) {
    n_lo = std::max<uint32_t>(n_lo, fmt::kNMin);
    n_hi = std::min<uint32_t>(n_hi, fmt::kNMax);
    if (n_lo > n_hi)
      return usage_error("--n-range: '" + o.n_range + "' holds no n in " +
                         std::to_string(fmt::kNMin) + ".." + std::to_string(fmt::kNMax) +
                         " for --in-range-only");
  }
  return 0;
}

// The image, checked and equal to the golden table of its k: 0, else the
// exit status after saying why.
int check_image(const std::string& prom, const std::string& manifest, brdf::LoadedProm& img,
                std::vector<uint32_t>& table) {
  img = brdf::load_checked_prom(prom, manifest);
  if (!img.error.empty()) return usage_error(img.error);
  const brdf::PromFormat rtl_format{};  // the RTL is Verilated with its default widths
  if (img.format.word_bits != rtl_format.word_bits || img.format.frac_bits != rtl_format.frac_bits)
    return usage_error(prom + ": format " + std::to_string(img.format.word_bits) + " bits, " +
                       std::to_string(img.format.frac_bits) + " fraction bits; expected " +
                       std::to_string(rtl_format.word_bits) + ", " +
                       std::to_string(rtl_format.frac_bits) + " as the Verilated RTL");
  const int k = img.squarings;
  table = brdf::prom_table_squarings(k, rtl_format);
  const int word_bits = brdf::squarings_word_bits(k, img.format);
  for (int a = 0; a < fmt::kPromDepth; ++a) {
    if (img.words[a] != table[a]) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "word at address %d is 0x%0*x, %s gives 0x%0*x", a,
                    (word_bits + 3) / 4, img.words[a], table_name(k), (word_bits + 3) / 4,
                    table[a]);
      std::fprintf(stderr, "%s: %s: %s\n", kTool, prom.c_str(), buf);
      return 1;
    }
  }
  return 0;
}

// --fault-prom: 0, or 2 after saying why.
int parse_fault(const std::string& text, int lane, int word_bits, std::optional<Fault>& fault) {
  const std::string why = parse_lane_fault(text, lane, fmt::kPromDepth, word_bits, fault);
  return why.empty() ? 0 : usage_error(why);
}

std::vector<uint32_t> cos_codes_for(bool in_range_only) {
  std::vector<uint32_t> cos_codes;
  if (in_range_only) {
    for (uint32_t c = 0; c <= static_cast<uint32_t>(fmt::kCosOne); ++c) cos_codes.push_back(c);
    // Just above 1.0, the largest positive code, the most negative, -1 LSB.
    for (uint32_t c : {uint32_t(fmt::kCosOne) + 1, kCosCodes / 2 - 1, kCosCodes / 2, kCosMask})
      cos_codes.push_back(c);
  } else {
    for (uint32_t c = 0; c < kCosCodes; ++c) cos_codes.push_back(c);
  }
  return cos_codes;
}

// The RTL's run, one job (its own model) per thread, then the golden
// function alone over the same shares: the exit status.
struct Timing {
  double rtl_s = 0;
  double golden_s = 0;
};

int run_jobs(Shared& sh, std::vector<Job>& jobs, std::optional<brdf::wave::TraceOutput>& trace_out,
             const std::string& trace, Timing& timing) {
  const auto t0 = std::chrono::steady_clock::now();
  brdf::parallel_for(jobs.size(), jobs.size(), [&](size_t i) { run_block(sh, jobs[i]); });
  const double rtl_s = brdf::seconds_since(t0);
  if (trace_out) {
    if (const std::string err = trace_out->finish(); !err.empty()) return usage_error(err);
    std::printf("%s: waveform %s\n", kTool, trace.c_str());
  }

  for (const Job& j : jobs)
    if (!j.refused.empty()) return usage_error(j.refused);
  // The first mismatch in n order, if any thread found one.
  for (const Job& j : jobs) {
    if (!j.mismatch) continue;
    const Mismatch& mm = *j.mismatch;
    const std::string lane = mm.unit < 0 ? "" : " in lane " + std::to_string(mm.unit);
    std::fprintf(stderr,
                 "%s: mismatch at n=%u cos=0x%05x%s (output cycle %llu of n %u..%u): "
                 "expected %s, got %s\n",
                 kTool, mm.n, mm.cos, lane.c_str(), static_cast<unsigned long long>(mm.cycle),
                 j.n_lo, j.n_hi, describe(mm.expected).c_str(), describe(mm.got).c_str());
    return 1;
  }

  uint64_t vectors = 0;
  for (const Job& j : jobs) vectors += j.vectors;
  const GoldenAlone golden =
      time_golden_alone(jobs, [&](uint32_t lo, uint32_t hi) { return run_golden(sh, lo, hi); });
  const double golden_s = golden.seconds;

  std::printf("%s: %llu vectors (n %u..%u x %zu cos codes), all equal, %u thread(s)\n", kTool,
              static_cast<unsigned long long>(vectors), jobs.front().n_lo, jobs.back().n_hi,
              sh.cos_codes->size(), static_cast<unsigned>(jobs.size()));
  std::printf("%s: RTL + golden: %.2f s, %.3g vectors/s\n", kTool, rtl_s, vectors / rtl_s);
  std::printf("%s: golden alone: %.2f s, %.3g vectors/s (checksum %08x); RTL run / golden = %.1f\n",
              kTool, golden_s, vectors / golden_s, golden.checksum, rtl_s / golden_s);
  timing.rtl_s += rtl_s;
  timing.golden_s += golden_s;
  return 0;
}

// In the order of Driven.
const char* model_name(Driven d) {
  constexpr const char* kNames[] = {"lanes of brdf_block, file PROM",
                                    "lanes of brdf_block, case PROM", "one brdf_block, file PROM",
                                    "lanes of brdf_block Pipeline = 1, file PROM"};
  return kNames[static_cast<int>(d)];
}

// One image through the model: the exit status.
int run_image(const Options& o, const std::string& prom, const std::string& manifest,
              Driven driven, uint32_t n_lo, uint32_t n_hi, Timing& timing) {
  brdf::LoadedProm img;
  std::vector<uint32_t> table;
  if (const int rc = check_image(prom, manifest, img, table); rc != 0) return rc;
  const int k = img.squarings;
  std::optional<Fault> fault;
  if (const int rc = parse_fault(o.fault_text, o.fault_lane,
                                 brdf::squarings_word_bits(k, img.format), fault);
      rc != 0)
    return rc;
  const std::vector<uint32_t> cos_codes = cos_codes_for(o.in_range_only);

  // Verilator writes FST; a .vcd is converted when the run ends.
  std::optional<brdf::wave::TraceOutput> trace_out;
  if (o.trace_given) {
    std::string why;
    const auto as = brdf::wave::format_for(o.trace, o.trace_format, why);
    trace_out.emplace(o.trace, *as, brdf::wave::Format::kFst);
  }
  Shared sh{k,          driven, driven == Driven::kLanesPipelined ? 1 : 0,
            &table,     &img.words, &cos_codes, fault, trace_out ? trace_out->writer_path() : "",
            {}};
  std::vector<Job> jobs = split_jobs(n_lo, n_hi, o.threads);
  std::printf("%s: image %s: %d words, UQ%d.%d, %d squarings, equal to %s%s\n", kTool,
              prom.c_str(), fmt::kPromDepth, img.format.word_bits - img.format.frac_bits,
              img.format.frac_bits, k, table_name(k),
              fault ? " (fault injected into the RTL's copy)" : "");
  if (driven == Driven::kSingleBlock)
    std::printf("%s: RTL: %s\n", kTool, model_name(driven));
  else
    std::printf("%s: RTL: %d %s\n", kTool, driven == Driven::kLanesCase ? kCaseLanes : kLanes,
                model_name(driven));
  std::fflush(stdout);
  return run_jobs(sh, jobs, trace_out, o.trace, timing);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto rc = parse_options(argc, argv, o)) return *rc;
  if (o.trace_given) {
    std::string why;
    if (!brdf::wave::format_for(o.trace, o.trace_format, why)) return usage_error("--trace " + why);
    if (o.threads_given && o.threads != 1)
      return usage_error("--trace: one waveform, one thread; expected --threads 1");
    o.threads = 1;
  }
  Driven driven = Driven::kLanesFile;
  if (const int rc = choose_model(o, driven); rc != 0) return rc;
  uint32_t n_lo = 0, n_hi = 0;
  if (const int rc = n_bounds(o, n_lo, n_hi); rc != 0) return rc;

  if (!o.all_k) {
    Timing timing;
    return run_image(o, o.prom, o.manifest, driven, n_lo, n_hi, timing);
  }
  // Every configuration: each k's own lines, then the sums.
  Timing total;
  for (int k = 0; k <= 3; ++k) {
    const std::string prom = std::string(BRDF_ROM_DIR) + "/" + brdf::prom_basename(k) + ".hex";
    if (const int rc = run_image(o, prom, "", driven, n_lo, n_hi, total); rc != 0) return rc;
  }
  std::printf("%s: all k = 0..3: RTL + golden %.2f s, golden alone %.2f s; RTL run / golden = %.2f\n",
              kTool, total.rtl_s, total.golden_s, total.rtl_s / total.golden_s);
  return 0;
}
