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
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Vbrdf_block.h"
#include "Vbrdf_block_k1.h"
#include "Vbrdf_block_k2.h"
#include "Vbrdf_block_k3.h"
#include "brdf/cli.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/parallel.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"
#include "brdf/verilated_block.h"
#include "wave_io.h"

namespace {

namespace fmt = brdf::fmt;
namespace fixed = brdf::fixed;

constexpr const char* kTool = "brdf-exhaustive";
constexpr uint32_t kCosCodes = 1u << fmt::kCosBits;
constexpr uint32_t kCosMask = kCosCodes - 1;

// The three outputs of one cycle in one word, compared at once.
constexpr uint32_t pack(uint32_t spec, bool range_err, bool valid) {
  return spec | uint32_t{range_err} << fmt::kOutBits | uint32_t{valid} << (fmt::kOutBits + 1);
}
constexpr uint32_t packed_spec(uint32_t p) { return p & ((1u << fmt::kOutBits) - 1); }
constexpr bool packed_range_err(uint32_t p) { return (p >> fmt::kOutBits) & 1u; }
constexpr bool packed_valid(uint32_t p) { return (p >> (fmt::kOutBits + 1)) & 1u; }

// in_valid_i for a vector: a fixed pseudo-random pattern, so that bubbles
// sit anywhere; the data path loads regardless, out_valid_o must follow.
constexpr bool in_valid_of(uint32_t n, uint32_t cos) {
  return (((cos * 2654435761u) >> 31) ^ (n & 1u)) == 0;
}

struct Fault {
  int address = 0;
  int bit = 0;
};

struct Mismatch {
  uint32_t n = 0;
  uint32_t cos = 0;
  uint32_t expected = 0;
  uint32_t got = 0;
  uint64_t cycle = 0;  // cycle of the output, counted from the end of reset
};

// One thread's share: n in [n_lo, n_hi] times every code of cos_codes.
struct Job {
  uint32_t n_lo = 0;
  uint32_t n_hi = 0;
  uint64_t vectors = 0;
  std::optional<Mismatch> mismatch;
  std::string refused;  // why the job could not run
};

struct Shared {
  int squarings;                           // of the block and the image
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

std::string describe(uint32_t p) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "spec=0x%05x range_err=%d out_valid=%d", packed_spec(p),
                packed_range_err(p), packed_valid(p));
  return buf;
}

// "LO:HI" with both in [min, max]; nullopt if malformed.
std::optional<std::pair<int, int>> parse_pair(const std::string& s) {
  const size_t colon = s.find(':');
  if (colon == std::string::npos) return std::nullopt;
  try {
    size_t used1 = 0, used2 = 0;
    const int lo = std::stoi(s.substr(0, colon), &used1, 0);
    const int hi = std::stoi(s.substr(colon + 1), &used2, 0);
    if (used1 != colon || used2 != s.size() - colon - 1) return std::nullopt;
    return std::make_pair(lo, hi);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::vector<std::pair<uint32_t, uint32_t>> split(uint32_t lo, uint32_t hi, unsigned parts) {
  const uint32_t count = hi - lo + 1;
  parts = std::max(1u, std::min<unsigned>(parts, count));
  std::vector<std::pair<uint32_t, uint32_t>> out;
  uint32_t start = lo;
  for (unsigned i = 0; i < parts; ++i) {
    const uint32_t size = count / parts + (i < count % parts ? 1 : 0);
    out.emplace_back(start, start + size - 1);
    start += size;
  }
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_block(Shared& sh, Job& job) {
  switch (sh.squarings) {
    case 0:
      return run_rtl<Vbrdf_block, fmt::latency(0)>(sh, job);
    case 1:
      return run_rtl<Vbrdf_block_k1, fmt::latency(1)>(sh, job);
    case 2:
      return run_rtl<Vbrdf_block_k2, fmt::latency(2)>(sh, job);
    default:
      return run_rtl<Vbrdf_block_k3, fmt::latency(3)>(sh, job);
  }
}

int usage_error(const std::string& what) { return brdf::cli::fail(kTool, 2, what); }

struct Options {
  std::string prom = BRDF_DEFAULT_PROM;
  std::string manifest;
  std::string n_range;
  unsigned threads = 2;
  bool threads_given = false;
  bool in_range_only = false;
  std::string fault_text;
  std::string trace, trace_format;
  bool trace_given = false;
};

std::optional<int> parse_options(int argc, char** argv, Options& o) {
  brdf::cli::App app{
      "Drives every (n, cos) code through the Verilated brdf_block and compares each "
      "output with the golden datapath at latency " +
      std::to_string(fmt::kLatency) + " (" + std::to_string(fmt::kLatency) +
      " + k for an image of k squaring stages)."};
  app.add_option("--prom", o.prom, "PROM image ($readmemh hex) checked and loaded into the RTL")
      ->capture_default_str();
  app.add_option("--manifest", o.manifest, "its JSON manifest (default: the image's .json)");
  app.add_option(
      "--n-range", o.n_range,
      "n codes LO:HI, inclusive (default 0:" + std::to_string(fmt::kPromDepth - 1) + ")");
  brdf::cli::Option* threads =
      brdf::cli::add_threads(app, o.threads, "worker threads, each with its own model");
  app.add_flag("--in-range-only", o.in_range_only,
               "only n in " + std::to_string(fmt::kNMin) + ".." + std::to_string(fmt::kNMax) +
                   " and cos codes 0..1.0 plus a few outside");
  app.add_option("--fault-prom", o.fault_text,
                 "ADDR:BIT: flip that bit of the RTL's PROM word after the image check "
                 "(shows that a corrupted word is caught)");
  brdf::cli::Option* trace = app.add_option(
      "--trace", o.trace,
      "write the RTL's waveform to this file (off by default; one thread; use --n-range)");
  app.add_option("--trace-format", o.trace_format, brdf::wave::kTraceFormatHelp)
      ->check(brdf::cli::IsMember({"vcd", "fst"}));
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return rc;
  o.threads_given = threads->count() > 0;
  o.trace_given = trace->count() > 0;
  return std::nullopt;
}

// The n codes of the run, from --n-range and --in-range-only: 0, or 2 after saying why.
int n_bounds(const Options& o, uint32_t& n_lo, uint32_t& n_hi) {
  n_lo = 0, n_hi = fmt::kPromDepth - 1;
  if (!o.n_range.empty()) {
    const auto r = parse_pair(o.n_range);
    if (!r || r->first < 0 || r->first > r->second || r->second >= fmt::kPromDepth)
      return usage_error("--n-range: expected LO:HI with 0 <= LO <= HI <= " +
                         std::to_string(fmt::kPromDepth - 1) + ", got '" + o.n_range + "'");
    n_lo = static_cast<uint32_t>(r->first);
    n_hi = static_cast<uint32_t>(r->second);
  }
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
int check_image(const Options& o, brdf::LoadedProm& img, std::vector<uint32_t>& table) {
  img = brdf::load_checked_prom(o.prom, o.manifest);
  if (!img.error.empty()) return usage_error(img.error);
  const brdf::PromFormat rtl_format{};  // the RTL is Verilated with its default widths
  if (img.format.word_bits != rtl_format.word_bits || img.format.frac_bits != rtl_format.frac_bits)
    return usage_error(o.prom + ": format " + std::to_string(img.format.word_bits) + " bits, " +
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
      std::fprintf(stderr, "%s: %s: %s\n", kTool, o.prom.c_str(), buf);
      return 1;
    }
  }
  return 0;
}

// --fault-prom: 0, or 2 after saying why.
int parse_fault(const std::string& text, int word_bits, std::optional<Fault>& fault) {
  if (text.empty()) return 0;
  const auto f = parse_pair(text);
  if (!f || f->first < 0 || f->first >= fmt::kPromDepth || f->second < 0 || f->second >= word_bits)
    return usage_error("--fault-prom: expected ADDR:BIT with ADDR 0.." +
                       std::to_string(fmt::kPromDepth - 1) + " and BIT 0.." +
                       std::to_string(word_bits - 1) + ", got '" + text + "'");
  fault = Fault{f->first, f->second};
  return 0;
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
int run_jobs(Shared& sh, std::vector<Job>& jobs, std::optional<brdf::wave::TraceOutput>& trace_out,
             const std::string& trace) {
  const auto t0 = std::chrono::steady_clock::now();
  brdf::parallel_for(jobs.size(), jobs.size(), [&](size_t i) { run_block(sh, jobs[i]); });
  const double rtl_s = seconds_since(t0);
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
    std::fprintf(stderr,
                 "%s: mismatch at n=%u cos=0x%05x (output cycle %llu of n %u..%u): "
                 "expected %s, got %s\n",
                 kTool, mm.n, mm.cos, static_cast<unsigned long long>(mm.cycle), j.n_lo, j.n_hi,
                 describe(mm.expected).c_str(), describe(mm.got).c_str());
    return 1;
  }

  uint64_t vectors = 0;
  for (const Job& j : jobs) vectors += j.vectors;
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<uint32_t> sums(jobs.size());
  brdf::parallel_for(jobs.size(), jobs.size(),
                     [&](size_t i) { sums[i] = run_golden(sh, jobs[i].n_lo, jobs[i].n_hi); });
  const double golden_s = seconds_since(t1);
  uint32_t checksum = 0;
  for (uint32_t s : sums) checksum += s;

  std::printf("%s: %llu vectors (n %u..%u x %zu cos codes), all equal, %u thread(s)\n", kTool,
              static_cast<unsigned long long>(vectors), jobs.front().n_lo, jobs.back().n_hi,
              sh.cos_codes->size(), static_cast<unsigned>(jobs.size()));
  std::printf("%s: RTL + golden: %.2f s, %.3g vectors/s\n", kTool, rtl_s, vectors / rtl_s);
  std::printf("%s: golden alone: %.2f s, %.3g vectors/s (checksum %08x); RTL run / golden = %.1f\n",
              kTool, golden_s, vectors / golden_s, checksum, rtl_s / golden_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto rc = parse_options(argc, argv, o)) return *rc;
  std::optional<brdf::wave::Format> trace_as;
  if (o.trace_given) {
    std::string why;
    trace_as = brdf::wave::format_for(o.trace, o.trace_format, why);
    if (!trace_as) return usage_error("--trace " + why);
    if (o.threads_given && o.threads != 1)
      return usage_error("--trace: one waveform, one thread; expected --threads 1");
    o.threads = 1;
  }
  uint32_t n_lo = 0, n_hi = 0;
  if (const int rc = n_bounds(o, n_lo, n_hi); rc != 0) return rc;
  brdf::LoadedProm img;
  std::vector<uint32_t> table;
  if (const int rc = check_image(o, img, table); rc != 0) return rc;
  const int k = img.squarings;
  std::optional<Fault> fault;
  if (const int rc = parse_fault(o.fault_text, brdf::squarings_word_bits(k, img.format), fault);
      rc != 0)
    return rc;
  const std::vector<uint32_t> cos_codes = cos_codes_for(o.in_range_only);

  // Verilator writes FST; a .vcd is converted when the run ends.
  std::optional<brdf::wave::TraceOutput> trace_out;
  if (trace_as) trace_out.emplace(o.trace, *trace_as, brdf::wave::Format::kFst);
  Shared sh{k, &table, &img.words, &cos_codes, fault, trace_out ? trace_out->writer_path() : "",
            {}};
  std::vector<Job> jobs;
  for (const auto& [lo, hi] : split(n_lo, n_hi, o.threads)) jobs.push_back(Job{lo, hi, 0, {}, {}});
  std::printf("%s: image %s: %d words, UQ%d.%d, %d squarings, equal to %s%s\n", kTool,
              o.prom.c_str(), fmt::kPromDepth, img.format.word_bits - img.format.frac_bits,
              img.format.frac_bits, k, table_name(k),
              fault ? " (fault injected into the RTL's copy)" : "");
  std::fflush(stdout);
  return run_jobs(sh, jobs, trace_out, o.trace);
}
