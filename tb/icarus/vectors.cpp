// brdf-vectors: the stimulus of icarus_matches_verilator, and its run
// through the Verilated brdf_block.
//
//   brdf-vectors gen --out stim.txt [--seed S] [--random N]
//       directed hard cases, seeded random cases with bubbles, and resets
//       mid-stream, one line per cycle: "rst_n in_valid n cos" in hex.
//   brdf-vectors run --stim stim.txt --out out.txt [--trace wave.fst|wave.vcd]
//       drives them into the Verilated block (loaded with the committed image)
//       and writes, per cycle, "out_valid spec range_err" in hex, sampled
//       as brdf_block_tb.v does; every line is also checked against the
//       golden datapath with a reset-aware delay line. --trace writes a
//       waveform (off by default; FST or VCD by the name or --trace-format),
//       that of a failing run too.
//
// brdf-vectors-k<K> (K = 1..3) is the same tool for K squaring stages
// (Squarings = K, the image rom/a_coeffs_k<K>.hex, latency 4 + K): its
// stimulus drains 4 + K cycles and its golden is spec_squarings. This file
// is compiled once; vectors_main.cpp gives each executable its k.
//
// Exit: 0 done, 1 the Verilated output differs from the golden (or the
// image from prom_table() / prom_table_squarings(K)), 2 bad usage or input
// (an image for another number of squarings included).
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "brdf/cli.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"
#include "brdf/of_squarings.h"
#include "brdf/verilated_block.h"
#include "wave_io.h"

// The block of the build's Squarings (CMake links its library, brdf_rtl_k<K>).
#include "Vbrdf_block.h"
#include "Vbrdf_block_k1.h"
#include "Vbrdf_block_k2.h"
#include "Vbrdf_block_k3.h"
#include "vectors.h"

namespace {

namespace fmt = brdf::fmt;
namespace fixed = brdf::fixed;

// What the executable was built for (vectors_main.cpp): its squaring
// stages, its name and its image.
using Build = brdf::vectors::Build;
constexpr uint32_t kCosCodes = 1u << fmt::kCosBits;

// The PROM words the golden expects: the paper's table for k = 0, else the
// k-stage one (j above a, fitted).
std::vector<uint32_t> golden_table(const Build& b) {
  return b.squarings == 0 ? brdf::prom_table() : brdf::prom_table_squarings(b.squarings);
}
const char* golden_table_name(const Build& b) {
  return b.squarings == 0 ? "prom_table()" : "prom_table_squarings()";
}

// A cycle of the stimulus is the driver's inputs; a line of the output its outputs.
using Cycle = brdf::verilated::BlockInputs;
using Outputs = brdf::verilated::BlockOutputs;

bool same(const Outputs& a, const Outputs& b) {
  return a.out_valid == b.out_valid && a.spec == b.spec && a.range_err == b.range_err;
}

std::string format_cycle(const Cycle& c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%x %x %03x %05x\n", c.rst_n, c.in_valid, c.n, c.cos);
  return buf;
}

// The %h widths of brdf_block_tb.v: 1, 5 and 1 hex digits.
std::string format_outputs(const Outputs& o) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%x %05x %x\n", o.out_valid, o.spec, o.range_err);
  return buf;
}

int fail(const Build& b, int code, const std::string& what) {
  return brdf::cli::fail(b.tool, code, what);
}

// ---------------------------------------------------------------- gen

// The sum before the clamp, to find where the clamp starts to bite.
int64_t sum_of(uint32_t a, uint32_t c) {
  return fixed::add2(fixed::mul2(a, fixed::add1(fixed::mul1(c), c)), c, fmt::kAFracDefault);
}

std::vector<Cycle> directed(const Build& b, const std::vector<uint32_t>& table) {
  const uint32_t one = fmt::kCosOne;
  const uint32_t neg = kCosCodes / 2;  // the most negative code
  // 0, 1 LSB, 1/2 (where c^2 - c is most negative), just below, at and
  // just above 1.0, the largest positive code, the most negative codes, -1 LSB.
  const std::vector<uint32_t> cos_codes = {
      0, 1, one / 2, one / 2 + 1, one - 1, one, one + 1, neg - 1, neg, neg + 1, kCosCodes - 1};
  const std::vector<uint32_t> ns = {0, 1, 2, 3, 10, 100, 511, 512, 999, 1000, 1001, 1022, 1023};
  std::vector<Cycle> out;
  for (uint32_t n : ns) {
    std::vector<uint32_t> codes = cos_codes;
    // Per n: the last c whose sum is negative (clamped) and the first that
    // is not; the last c that gives 0 and the first that gives more; the
    // first rounding tie (the bits below the output LSB exactly one half).
    // With squarings: the a field, and the last c whose squared result is 0.
    const uint32_t a = fixed::squarings_a(table[n]);
    bool seen_tie = false;
    for (uint32_t c = 0; c < one; ++c) {
      const int64_t s0 = sum_of(a, c), s1 = sum_of(a, c + 1);
      if (s0 < 0 && s1 >= 0) codes.insert(codes.end(), {c, c + 1});
      if (fixed::spec_squarings(b.squarings, table[n], c) == 0 &&
          fixed::spec_squarings(b.squarings, table[n], c + 1) != 0)
        codes.insert(codes.end(), {c, c + 1});
      const int shift = fmt::kAFracDefault + fmt::kCosFrac;
      if (!seen_tie && s0 >= 0 && (s0 & ((int64_t{1} << shift) - 1)) == 0) {
        codes.push_back(c);
        seen_tie = true;
      }
    }
    for (uint32_t c : codes) out.push_back(Cycle{true, true, n, c});
  }
  return out;
}

std::vector<Cycle> random_cycles(uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  auto below = [&rng](uint32_t n) { return static_cast<uint32_t>(rng() % n); };
  std::vector<Cycle> out;
  int bubble_run = 0;
  for (int i = 0; i < count; ++i) {
    Cycle c;
    // Bubbles: single ones (1 in 8) and runs of up to 5 (1 in 64).
    if (bubble_run == 0 && below(64) == 0) bubble_run = 1 + static_cast<int>(below(5));
    c.in_valid = bubble_run > 0 ? false : below(8) != 0;
    if (bubble_run > 0) --bubble_run;
    c.n = below(4) == 0 ? below(fmt::kPromDepth) : fmt::kNMin + below(fmt::kNMax - fmt::kNMin + 1);
    c.cos = below(2) == 0 ? below(fmt::kCosOne + 1) : below(kCosCodes);
    out.push_back(c);
  }
  return out;
}

int gen(const Build& b, const std::string& out_path, uint64_t seed, int random_count) {
  if (const std::string err = brdf::check_writable({out_path}); !err.empty())
    return fail(b, 2, err);
  const std::vector<uint32_t> table = golden_table(b);
  std::vector<Cycle> cycles;
  // Reset with busy inputs: the reset must win over them.
  for (int i = 0; i < 3; ++i) cycles.push_back(Cycle{false, true, 1000, fmt::kCosOne});
  const std::vector<Cycle> dir = directed(b, table);
  cycles.insert(cycles.end(), dir.begin(), dir.end());
  std::vector<Cycle> rnd = random_cycles(seed, random_count);
  // Resets mid-stream, one of one cycle and one of three, inputs still busy.
  std::mt19937_64 rng(seed ^ 0x5eedu);
  for (int len : {1, 3}) {
    const size_t at = rnd.size() / 4 + rng() % (rnd.size() / 2 + 1);
    for (int i = 0; i < len && at + i < rnd.size(); ++i) rnd[at + i].rst_n = false;
  }
  cycles.insert(cycles.end(), rnd.begin(), rnd.end());
  // Drain the pipeline.
  for (int i = 0; i < fmt::latency(b.squarings); ++i) cycles.push_back(Cycle{true, false, 0, 0});

  std::string text = "# " + std::string(b.tool) + " gen --seed " + std::to_string(seed) +
                     " --random " + std::to_string(random_count) + "\n" +
                     "# one cycle per line: rst_n in_valid n cos (hex; cos: 18-bit SQ1.16 code)\n";
  for (const Cycle& c : cycles) text += format_cycle(c);
  if (const std::string err = brdf::write_files_atomically({{out_path, text}}); !err.empty())
    return fail(b, 2, err);
  std::printf("%s: %zu cycles (%zu directed, %d random) to %s\n", b.tool, cycles.size(), dir.size(),
              random_count, out_path.c_str());
  return 0;
}

// ---------------------------------------------------------------- run

// The stimulus file, strictly: a bad line is named and refused.
bool read_stim(const std::string& path, std::vector<Cycle>& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot read";
    return false;
  }
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line[0] == '#') continue;
    std::istringstream ss(line);
    unsigned r = 0, v = 0, n = 0, c = 0;
    std::string extra;
    if (!(ss >> std::hex >> r >> v >> n >> c) || (ss >> extra) || r > 1 || v > 1 ||
        n >= static_cast<unsigned>(fmt::kPromDepth) || c >= kCosCodes) {
      error = path + ": line " + std::to_string(line_no) +
              ": expected 'rst_n in_valid n cos' in hex: 0/1, 0/1, n < 2^" +
              std::to_string(fmt::kNBits) + ", cos < 2^" + std::to_string(fmt::kCosBits);
      return false;
    }
    out.push_back(Cycle{r != 0, v != 0, n, c});
  }
  if (out.empty()) {
    error = path + ": no cycles; expected one line per cycle";
    return false;
  }
  return true;
}

// The cycles through the Verilated block of the build's Squarings, checked
// against the golden, the outputs to out_path.
template <typename VerilatedRtl>
int simulate(const Build& b, const std::vector<Cycle>& cycles, const std::vector<uint32_t>& table,
             const std::string& stim_path, const std::string& out_path,
             const std::string& trace_path, std::optional<brdf::wave::Format> trace_as) {
  const int latency = fmt::latency(b.squarings);
  brdf::verilated::VerilatedBlock<VerilatedRtl> block(brdf::verilated::PromImage::of_file(b.prom));
  // The waveform goes to a temporary name (FST, Verilator's format), then is
  // converted if need be and renamed: on success and on a mismatch alike.
  std::optional<brdf::wave::TraceOutput> trace_out;
  if (trace_as) {
    trace_out.emplace(trace_path, *trace_as, brdf::wave::Format::kFst);
    if (!block.open_trace(trace_out->writer_path()))
      return fail(b, 2, trace_path + ": cannot create");
  }
  auto close_trace = [&]() -> std::string {
    if (!block.tracing()) return {};
    block.close_trace();
    return trace_out->finish();
  };
  // 10 ns a cycle, as brdf-lockstep's: inputs at 0, rising edge at 5 ns.
  using brdf::verilated::kPeriodPs;
  uint64_t time = 0;
  // The driver's first evaluation had rst_ni high, so that a first rst_n = 0
  // is an edge, as in Icarus.

  // Golden: the expected outputs of the last `latency` cycles' inputs, the
  // oldest first; a reset clears them to the reset values.
  std::vector<Outputs> pipe(latency);
  std::string text;
  for (size_t i = 0; i < cycles.size(); ++i) {
    const Cycle& c = cycles[i];
    block.drive(c, false);
    time += kPeriodPs;
    block.eval_at(time);
    const Outputs got = block.outputs();
    text += format_outputs(got);

    if (!c.rst_n) pipe.assign(latency, Outputs{});
    const Outputs want = pipe.front();
    if (!same(got, want)) {
      std::string w = format_outputs(want), g = format_outputs(got);
      w.pop_back();
      g.pop_back();
      if (const std::string err = close_trace(); !err.empty()) return fail(b, 2, err);
      return fail(b, 1, stim_path + ": cycle " + std::to_string(i) + " (n=" + std::to_string(c.n) +
                         "): Verilated outputs '" + g + "', golden '" + w + "'");
    }
    if (c.rst_n) {
      pipe.erase(pipe.begin());
      pipe.push_back(Outputs{c.in_valid, fixed::spec_squarings(b.squarings, table[c.n], c.cos),
                             fixed::range_error(c.n)});
    }
    block.set_clk(true);
    block.eval_at(time + kPeriodPs / 2);
  }
  if (const std::string err = close_trace(); !err.empty()) return fail(b, 2, err);
  if (const std::string err = brdf::write_files_atomically({{out_path, text}}); !err.empty())
    return fail(b, 2, err);
  std::printf("%s: %zu cycles through the Verilated block, equal to the golden, to %s\n", b.tool,
              cycles.size(), out_path.c_str());
  return 0;
}

int run(const Build& b, const std::string& stim_path, const std::string& out_path,
        const std::string& trace_path, const std::string& trace_format) {
  std::optional<brdf::wave::Format> trace_as;
  if (!trace_path.empty()) {
    std::string why;
    trace_as = brdf::wave::format_for(trace_path, trace_format, why);
    if (!trace_as) return fail(b, 2, "--trace " + why);
  }
  if (const std::string err = brdf::check_writable({out_path, trace_path}); !err.empty())
    return fail(b, 2, err);
  // Verilator reads a missing image as zeros with only a warning: check it.
  const brdf::LoadedProm img = brdf::load_checked_prom(b.prom);
  if (!img.error.empty()) return fail(b, 2, img.error);
  if (img.squarings != b.squarings)
    return fail(b, 2, b.prom + ": an image for " + std::to_string(img.squarings) +
                          " squarings (its manifest); expected " + std::to_string(b.squarings) +
                          " (the build's Squarings)");
  const std::vector<uint32_t> table = golden_table(b);
  if (img.words != table) return fail(b, 1, b.prom + ": differs from " + golden_table_name(b));

  std::vector<Cycle> cycles;
  std::string error;
  if (!read_stim(stim_path, cycles, error)) return fail(b, 2, error);

  const auto with = [&](auto model) {
    using Model = typename decltype(model)::type;
    return simulate<Model>(b, cycles, table, stim_path, out_path, trace_path, trace_as);
  };
  return brdf::verilated::with_class_of_squarings<Vbrdf_block, Vbrdf_block_k1, Vbrdf_block_k2,
                                                  Vbrdf_block_k3>(b.squarings, with);
}

}  // namespace

int brdf::vectors::main(int argc, char** argv, const Build& b) {
  if (b.squarings < 0 || b.squarings > fmt::kMaxSquarings) return fail(b, 2, "Squarings: 0..3");
  brdf::cli::App app{"Stimulus for brdf_block_tb.v (Icarus) and its run through the Verilated block."};
  app.exit_codes(
      "0 done, 1 the Verilated output differs from the golden (or the image from its table), 2 "
      "bad usage or input.");
  app.require_subcommand(1);

  std::string gen_out;
  uint64_t seed = 1;
  int random_count = 50000;
  brdf::cli::App* g =
      app.add_subcommand("gen", "write directed + random stimuli with bubbles and resets");
  g->add_option("--out", gen_out, "stimulus file")->required();
  g->add_option("--seed", seed, "random seed")->capture_default_str();
  g->add_option("--random", random_count, "random cycles")
      ->capture_default_str()
      ->check(brdf::cli::Range(1, 100000000));

  std::string stim, run_out, trace, trace_format;
  brdf::cli::App* r = app.add_subcommand(
      "run", "run stimuli through the Verilated block (" + b.prom + ")");
  r->add_option("--stim", stim, "stimulus file")->required();
  r->add_option("--out", run_out, "output file")->required();
  r->add_option("--trace", trace, "waveform file, .fst or .vcd (off by default)");
  r->add_option("--trace-format", trace_format, brdf::wave::kTraceFormatHelp)
      ->check(brdf::cli::IsMember({"vcd", "fst"}));

  if (const auto rc = brdf::cli::parse(app, argc, argv, b.tool)) return *rc;
  if (g->parsed()) return gen(b, gen_out, seed, random_count);
  return run(b, stim, run_out, trace, trace_format);
}
