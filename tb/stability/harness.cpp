// brdf-stability: the hard-case cos codes of docs/stability.md, for every
// n_i code (0..1023), through the SystemC model and the Verilated RTL of each
// squarings count k = 0..3, compared bit for bit with the golden datapath
// (fixed::spec_squarings on the committed image of that k).
//
// The codes per n: 0, 1 and 2 LSB, 1/2 and its neighbours, 1.0 - 2 LSB,
// 1.0 - 1 LSB, 1.0, 1.0 + 1 LSB, the most positive code, -1, -2, -1.0, the
// most negative code and the one above it, and for every k whose a(n) > 1
// the four codes around the zero crossing 1 - 1/a.
//
// Checks that the checker bites:
//   --fault MODEL:K:N:BIT    flips bit BIT of PROM word N in MODEL's (rtl or
//                            sc) copy for the k = K block only
//   --plant-range SIGNAL     writes an out-of-range value into the RTL
//                            register SIGNAL (sq_q: above 1.0, prod_q:
//                            positive, spec_q: above 1.0, the first
//                            squarer's input) of the block --plant-k K (default 0)
//                            mid-run: the RTL's range check must stop it.
//
// Exit: 0 all equal, 1 a mismatch or a failed RTL range check, 2 bad usage
// or an unreadable image (one line on stderr).

// The Verilated headers first: included after SystemC's they would
// expect sc_time_stamp() in the global namespace (the --sc build).
// clang-format off
#include "Vbrdf_block.h"
#include "Vbrdf_block___024root.h"
#include "Vbrdf_block_k1.h"
#include "Vbrdf_block_k1___024root.h"
#include "Vbrdf_block_k2.h"
#include "Vbrdf_block_k2___024root.h"
#include "Vbrdf_block_k3.h"
#include "Vbrdf_block_k3___024root.h"
#include "brdf/verilated_block.h"
// clang-format on

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/cli.h"
#include "brdf/fields.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"
#include "brdf_sc/brdf_block.h"

namespace {

namespace fmt = brdf::fmt;
namespace fixed = brdf::fixed;

constexpr const char* kTool = "brdf-stability";
constexpr int kKs = fmt::kMaxSquarings + 1;

struct Vector {
  uint32_t n;
  uint32_t cos;  // the 18 input bits
};

struct Fault {
  bool rtl = false;
  int k = 0, address = 0, bit = 0;
};

struct Outputs {
  uint32_t spec = 0;
  bool range_err = false;
  bool valid = false;
};

uint32_t bits_of(int32_t code) { return static_cast<uint32_t>(code) & ((1u << fmt::kCosBits) - 1); }

// The smallest code at which the quadratic of a word a > 2^AF is >= 0.
int32_t zero_crossing(uint32_t a) {
  const int64_t num = (int64_t{a} - (int64_t{1} << fmt::kAFracDefault)) * fmt::kCosOne;
  return static_cast<int32_t>((num + a - 1) / a);
}

std::vector<Vector> hard_cases(const std::vector<uint32_t> (&words)[kKs]) {
  constexpr int32_t one = fmt::kCosOne;
  const int32_t fixed_codes[] = {-131072, -131071, -one, -2, -1, 0, 1, 2, one / 2 - 1, one / 2,
                                 one / 2 + 1, one - 2, one - 1, one, one + 1, 131071};
  std::vector<Vector> v;
  for (uint32_t n = 0; n < fmt::kPromDepth; ++n) {
    std::vector<int32_t> codes(std::begin(fixed_codes), std::end(fixed_codes));
    for (int k = 0; k < kKs; ++k) {
      const uint32_t a = fixed::squarings_a(words[k][n]);
      if (a <= (1u << fmt::kAFracDefault)) continue;
      const int32_t z = zero_crossing(a);
      for (int32_t c = z - 2; c <= z + 1; ++c) codes.push_back(std::clamp(c, 0, one));
    }
    std::sort(codes.begin(), codes.end());
    codes.erase(std::unique(codes.begin(), codes.end()), codes.end());
    for (const int32_t c : codes) v.push_back({n, bits_of(c)});
  }
  return v;
}

// Compares one output cycle; prints the mismatch and returns false.
bool check(const char* model, int k, const Vector* in, const Outputs& got,
           const std::vector<uint32_t>& golden_words) {
  if (!in) return true;  // still filling the pipeline after the reset
  const uint32_t want = fixed::spec_squarings(k, golden_words[in->n], in->cos);
  const bool want_range = fixed::range_error(in->n);
  if (got.valid && got.spec == want && got.range_err == want_range) return true;
  std::printf("%s: mismatch in %s, k=%d: n=%u cos=0x%05x: expected spec=0x%05x range_err=%d, "
              "got spec=0x%05x range_err=%d valid=%d\n",
              kTool, model, k, in->n, in->cos, want, want_range, got.spec, got.range_err,
              got.valid);
  return false;
}

// The Verilated block of one k, driven directly: one eval per clock edge.
// Returns 0, or 1 after a mismatch or a failed range check of the RTL.
template <typename Model>
int run_rtl(int k, const std::vector<uint32_t>& rtl_words, const std::vector<uint32_t>& golden_words,
            const std::vector<Vector>& vectors, const std::string& plant) {
  namespace vl = brdf::verilated;
  vl::VerilatedBlock<Model> block(vl::PromImage::of_words(rtl_words));
  // A failed $error check ends the run here, reported below.
  block.context().fatalOnError(false);
  block.reset();
  std::optional<vl::RangePlant> planted;
  if (plant == "sq_q") planted = vl::RangePlant::kSqAboveOne;
  if (plant == "prod_q") planted = vl::RangePlant::kProdPositive;
  if (plant == "spec_q") planted = vl::RangePlant::kSpecAboveOne;
  const int latency = fmt::latency(k);
  const size_t cycles = vectors.size() + latency - 1;
  for (size_t e = 0; e < cycles; ++e) {
    const bool driving = e < vectors.size();
    block.drive({true, driving, driving ? vectors[e].n : 0, driving ? vectors[e].cos : 0}, false);
    block.eval();
    block.set_clk(true);
    block.eval();
    if (block.context().gotError()) {
      std::printf("%s: rtl, k=%d: a range check of the RTL failed at cycle %zu (message above)\n",
                  kTool, k, e);
      return 1;
    }
    // A fault planted in the register loaded on this edge, seen by the
    // range check on the next one.
    if (e == 100 && planted) block.plant(*planted);
    const Vector* in = e + 1 >= static_cast<size_t>(latency) ? &vectors[e + 1 - latency] : nullptr;
    const vl::BlockOutputs out = block.outputs();
    if (!check("rtl", k, in, {out.spec, out.range_err, out.out_valid}, golden_words)) return 1;
  }
  return 0;
}

// The four SystemC blocks on one set of input signals, one clock edge at a time.
struct ScBench {
  sc_core::sc_signal<bool> clk{"clk"}, rst_n{"rst_n"}, in_valid{"in_valid"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kNBits>> n{"n"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kCosBits>> cos{"cos"};
  sc_core::sc_signal<bool> out_valid[kKs], range_err[kKs];
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> spec[kKs];
  std::vector<std::unique_ptr<brdf::sc::BrdfBlock>> dut;

  explicit ScBench(const brdf::LoadedProm (&images)[kKs]) {
    for (int k = 0; k < kKs; ++k) {
      dut.push_back(std::make_unique<brdf::sc::BrdfBlock>(("dut_k" + std::to_string(k)).c_str(),
                                                          images[k]));
      brdf::sc::BrdfBlock& d = *dut.back();
      d.clk(clk);
      d.rst_n(rst_n);
      d.in_valid(in_valid);
      d.n(n);
      d.cos(cos);
      d.out_valid(out_valid[k]);
      d.spec(spec[k]);
      d.range_err(range_err[k]);
    }
  }
  static void settle() { sc_core::sc_start(1, sc_core::SC_NS); }
  void edge() {
    clk.write(true);
    settle();
    clk.write(false);
    settle();
  }
};

int run_sc(const brdf::LoadedProm (&images)[kKs], const std::vector<uint32_t> (&golden)[kKs],
           const std::vector<Vector>& vectors) {
  ScBench b(images);
  b.rst_n.write(false);
  b.settle();
  b.edge();
  b.rst_n.write(true);
  b.settle();
  const size_t cycles = vectors.size() + fmt::kLatencyMax - 1;
  for (size_t e = 0; e < cycles; ++e) {
    const bool driving = e < vectors.size();
    b.in_valid.write(driving);
    b.n.write(driving ? vectors[e].n : 0);
    b.cos.write(driving ? vectors[e].cos : 0);
    b.edge();
    for (int k = 0; k < kKs; ++k) {
      const size_t latency = static_cast<size_t>(fmt::latency(k));
      if (e + 1 < latency || e + 1 - latency >= vectors.size()) continue;
      const Outputs got{static_cast<uint32_t>(b.spec[k].read()), b.range_err[k].read(),
                        b.out_valid[k].read()};
      if (!check("sc", k, &vectors[e + 1 - latency], got, golden[k])) return 1;
    }
  }
  return 0;
}

std::optional<Fault> parse_fault(const std::string& s, std::string& error) {
  Fault f;
  const std::vector<std::string> parts = brdf::cli::split_fields(s, ':');
  const std::string model = parts[0];
  const auto number = [&parts](size_t i) {
    const auto v = parts.size() == 4 ? brdf::cli::parse_unsigned(parts[i], INT32_MAX) : std::nullopt;
    return v ? static_cast<int>(*v) : -1;
  };
  f.k = number(1);
  f.address = number(2);
  f.bit = number(3);
  if (parts.size() != 4 || (model != "rtl" && model != "sc")) {
    error = "--fault " + s + ": expected MODEL:K:N:BIT with MODEL rtl or sc";
  } else if (f.k < 0 || f.k >= kKs) {
    error = "--fault " + s + ": K: expected 0..3";
  } else if (f.address < 0 || f.address >= fmt::kPromDepth) {
    error = "--fault " + s + ": N: expected 0..1023";
  } else if (f.bit < 0 || f.bit >= brdf::squarings_word_bits(f.k)) {
    error = "--fault " + s + ": BIT: expected 0.." + std::to_string(brdf::squarings_word_bits(f.k) - 1);
  } else {
    f.rtl = model == "rtl";
    return f;
  }
  return std::nullopt;
}

}  // namespace

int sc_main(int argc, char** argv) {
  brdf::cli::App app{"The hard-case codes through the SystemC model and the RTL, every k, against the golden"};
  app.exit_codes(
      "0 all equal, 1 a mismatch or a failed RTL range check, 2 bad usage or an unreadable "
      "image.");
  std::string fault_arg, plant;
  int plant_k = 0;
  app.add_option("--fault", fault_arg, "MODEL:K:N:BIT: flip a bit of PROM word N in one model's copy");
  app.add_option("--plant-range", plant, "sq_q, prod_q or spec_q: an out-of-range value in that RTL register")
      ->check(brdf::cli::IsMember({"sq_q", "prod_q", "spec_q"}));
  app.add_option("--plant-k", plant_k, "the block --plant-range acts on")->check(brdf::cli::Range(0, 3));
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  std::optional<Fault> fault;
  if (!fault_arg.empty()) {
    std::string error;
    fault = parse_fault(fault_arg, error);
    if (!fault) {
      std::fprintf(stderr, "%s: %s\n", kTool, error.c_str());
      return 2;
    }
  }

  brdf::LoadedProm images[kKs];
  std::vector<uint32_t> golden[kKs];
  for (int k = 0; k < kKs; ++k) {
    const std::string path = std::string(BRDF_ROM_DIR "/") + brdf::prom_basename(k) + ".hex";
    images[k] = brdf::load_checked_prom(path);
    if (!images[k].error.empty()) {
      std::fprintf(stderr, "%s: %s\n", kTool, images[k].error.c_str());
      return 2;
    }
    if (images[k].squarings != k) {
      std::fprintf(stderr, "%s: %s: squarings: expected %d\n", kTool, path.c_str(), k);
      return 2;
    }
    golden[k] = images[k].words;
  }
  const std::vector<Vector> vectors = hard_cases(golden);

  // Each model gets its own copy of the image, the fault in one of them.
  std::vector<uint32_t> rtl_words[kKs];
  brdf::LoadedProm sc_images[kKs];
  for (int k = 0; k < kKs; ++k) {
    rtl_words[k] = golden[k];
    sc_images[k] = images[k];
  }
  if (fault) {
    auto& w = fault->rtl ? rtl_words[fault->k] : sc_images[fault->k].words;
    w[fault->address] ^= 1u << fault->bit;
  }

  const std::string plant_of[kKs] = {plant_k == 0 ? plant : "", plant_k == 1 ? plant : "",
                                     plant_k == 2 ? plant : "", plant_k == 3 ? plant : ""};
  if (run_rtl<Vbrdf_block>(0, rtl_words[0], golden[0], vectors, plant_of[0]) ||
      run_rtl<Vbrdf_block_k1>(1, rtl_words[1], golden[1], vectors, plant_of[1]) ||
      run_rtl<Vbrdf_block_k2>(2, rtl_words[2], golden[2], vectors, plant_of[2]) ||
      run_rtl<Vbrdf_block_k3>(3, rtl_words[3], golden[3], vectors, plant_of[3]))
    return 1;
  if (run_sc(sc_images, golden, vectors)) return 1;
  std::printf("%s: %zu vectors (n 0..1023 x the hard-case cos codes) for each k of 0..3: "
              "rtl and sc equal to the golden\n",
              kTool, vectors.size());
  return 0;
}

// SystemC prints its banner on entry to sc_elab_and_sim unless told not to.
int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  return sc_core::sc_elab_and_sim(argc, argv);
}
