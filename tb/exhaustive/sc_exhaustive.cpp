// brdf-sc-exhaustive: the SystemC model's datapath against the golden one at
// every (n, cos) input code, for every image given (default: the committed
// images of k = 0 .. 3, 2^28 codes each), for the paper's block or, with
// --pipeline 1, the pipelined one (its own parts, the same results); with
// --seg, the segmented quadratic (BrdfSeg, docs/seg.md) against
// seg::seg_unit on the image of rom/seg.
//
// The SystemC side is BrdfBlock::evaluate: the parts' eval()s that the
// model's SC_METHOD calls, chained without the kernel, so that 2^30 samples
// take seconds; the lockstep checks the same parts under the kernel,
// cycle by cycle. The golden side is fixed::spec_squarings on the image's
// word for n (seg::seg_unit on the table with --seg). Both read one image; that the image is what
// the generator gives is the PROM tests' job.
//
// Exit: 0 all equal, 1 a mismatch, 2 bad usage or an unreadable image.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "brdf/cli.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/parallel.h"
#include "brdf/prom_image.h"
#include "brdf/seg_image.h"
#include "brdf/seg_unit.h"
#include "brdf/squarings.h"
#include "brdf/stopwatch.h"
#include "brdf_sc/brdf_block.h"
#include "brdf_sc/brdf_seg.h"

#ifndef BRDF_ROM_DIR
#error "BRDF_ROM_DIR: the directory of the committed PROM images, set by CMake"
#endif

namespace {

namespace fmt = brdf::fmt;
namespace fixed = brdf::fixed;
using brdf::parallel_for;

constexpr const char* kTool = "brdf-sc-exhaustive";
constexpr uint32_t kCosCodes = 1u << fmt::kCosBits;

struct Result {
  uint32_t spec = 0;
  bool range_err = false;
};

struct Mismatch {
  uint32_t n = 0, cos = 0;
  Result sc{}, golden{};
};

// What one sweep over n in [lo, hi] and every cos code found.
struct Sweep {
  std::optional<Mismatch> mismatch;
  double sc_s = 0, golden_s = 0;
  uint32_t checksum = 0;
};

// The model (sc(n, cos)) against the golden datapath (golden(n, cos)) at
// every code, then the golden datapath alone over the same codes, timed.
template <typename Sc, typename Golden>
Sweep sweep(uint32_t lo, uint32_t hi, unsigned threads, const Sc& sc, const Golden& golden) {
  std::vector<std::optional<Mismatch>> found(hi - lo + 1);
  const auto t0 = std::chrono::steady_clock::now();
  parallel_for(hi - lo + 1, threads, [&](size_t i) {
    const uint32_t n = lo + static_cast<uint32_t>(i);
    for (uint32_t cos = 0; cos < kCosCodes; ++cos) {
      const Result got = sc(n, cos);
      const Result want = golden(n, cos);
      if (got.spec != want.spec || got.range_err != want.range_err) {
        found[n - lo] = Mismatch{n, cos, got, want};
        return false;
      }
    }
    return true;
  });
  Sweep r;
  r.sc_s = brdf::seconds_since(t0);
  for (const auto& m : found)
    if (m) {
      r.mismatch = m;
      return r;
    }
  std::atomic<uint32_t> checksum{0};
  const auto t1 = std::chrono::steady_clock::now();
  parallel_for(hi - lo + 1, threads, [&](size_t i) {
    const uint32_t n = lo + static_cast<uint32_t>(i);
    uint32_t sum = 0;
    for (uint32_t cos = 0; cos < kCosCodes; ++cos) sum += golden(n, cos).spec;
    checksum += sum;
  });
  r.golden_s = brdf::seconds_since(t1);
  r.checksum = checksum.load();
  return r;
}

// The sweep's report: exit 1 after the mismatch, else 0 after the figures.
int report(const Sweep& r, const std::string& config, const std::string& path, uint32_t lo,
           uint32_t hi) {
  if (const auto& m = r.mismatch) {
    std::fprintf(stderr,
                 "%s: %s: mismatch at %s n=%u cos=0x%05x: systemc spec=0x%05x range_err=%d, "
                 "golden spec=0x%05x range_err=%d\n",
                 kTool, path.c_str(), config.c_str(), m->n, m->cos, m->sc.spec, m->sc.range_err,
                 m->golden.spec, m->golden.range_err);
    return 1;
  }
  const uint64_t vectors = uint64_t{hi - lo + 1} * kCosCodes;
  std::printf(
      "%s: %s %s: %llu vectors (n %u..%u x %u cos codes), all equal; systemc + golden %.2f s, "
      "golden alone %.2f s (checksum %08x), ratio %.1f\n",
      kTool, config.c_str(), path.c_str(), static_cast<unsigned long long>(vectors), lo, hi,
      kCosCodes, r.sc_s, r.golden_s, r.checksum, r.sc_s / r.golden_s);
  return 0;
}

// --fault-prom ADDR:BIT: a bit flipped in the SystemC model's copy of the
// image alone, to show that the check bites.
struct PromFault {
  bool set = false;
  uint32_t address = 0, bit = 0;
};

// The model that make(model) emplaces (a bad image: its constructor's
// std::invalid_argument, exit 2) against golden(n, cos), swept and reported.
template <typename Model, typename Make, typename Golden>
int check_model(const std::string& path, const std::string& config, uint32_t lo, uint32_t hi,
                unsigned threads, const Make& make, const Golden& golden) {
  std::optional<Model> model;
  try {
    make(model);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s: %s\n", kTool, path.c_str(), e.what());
    return 2;
  }
  const auto sc = [&](uint32_t n, uint32_t cos) {
    const auto got = model->evaluate(n, cos);
    return Result{got.spec, got.range_err};
  };
  return report(sweep(lo, hi, threads, sc, golden), config, path, lo, hi);
}

// One image: the model against the golden datapath over n in [lo, hi] and
// every cos code. Returns the exit status.
int check_image(const std::string& path, int pipeline, uint32_t lo, uint32_t hi, unsigned threads,
                const PromFault& fault) {
  const brdf::LoadedProm img = brdf::load_checked_prom(path);
  if (!img.error.empty()) return brdf::cli::fail(kTool, 2, img.error);
  brdf::LoadedProm sc_img = img;
  if (fault.set)
    sc_img.words[fault.address % sc_img.words.size()] ^= uint32_t{1} << (fault.bit % 32);
  const std::string name = "sc_p" + std::to_string(pipeline) + "_k" + std::to_string(img.squarings);
  // The configuration: k, and the pipeline where it is not the paper's.
  const std::string config = "k=" + std::to_string(img.squarings) +
                             (pipeline == 0 ? "" : " pipeline=" + std::to_string(pipeline));
  return check_model<brdf::sc::BrdfBlock>(
      path, config, lo, hi, threads,
      [&](auto& model) { model.emplace(name.c_str(), sc_img, pipeline); },
      [&](uint32_t n, uint32_t cos) {
        return Result{fixed::spec_squarings(img.squarings, img.words[n], cos),
                      fixed::range_error(n)};
      });
}

// The segmented quadratic (--seg): BrdfSeg against seg::seg_unit on the
// image of dir. Returns the exit status.
int check_seg(const std::string& dir, uint32_t lo, uint32_t hi, unsigned threads,
              const PromFault& fault) {
  brdf::seg::LoadedSegTable img = brdf::seg::load_checked_seg_table(dir);
  if (!img.error.empty()) return brdf::cli::fail(kTool, 2, img.error);
  const std::vector<uint64_t> table = img.words;
  if (fault.set) img.words[fault.address % img.words.size()] ^= uint64_t{1} << (fault.bit % 64);
  return check_model<brdf::sc::BrdfSeg>(
      img.path, std::string("seg=") + brdf::seg::kConfigId, lo, hi, threads,
      [&](auto& model) { model.emplace("sc_seg", img); },
      [&](uint32_t n, uint32_t cos) {
        const auto want = brdf::seg::seg_unit(table, n, cos);
        return Result{want.spec, want.range_err};
      });
}

}  // namespace

int sc_main(int argc, char** argv) {
  brdf::cli::App app{
      "Compares the SystemC model's datapath with the golden one at every (n, cos) code."};
  app.exit_codes("0 all equal, 1 a mismatch, 2 bad usage or an unreadable image.");
  std::vector<std::string> images;
  unsigned threads = 2;
  int pipeline = 0;
  bool seg = false;
  std::string fault_text;
  uint32_t n_lo = 0, n_hi = fmt::kPromDepth - 1;
  app.add_option("images", images,
                 "PROM images (default: the committed ones, k = 0..3); with --seg, directories "
                 "of the segmented quadratic's image (default: rom/seg)");
  brdf::cli::add_threads(app, threads, "worker threads");
  app.add_option("--pipeline", pipeline,
                 "the block's Pipeline, 0 (the paper's) or 1 (registers inside the arithmetic, "
                 "docs/pipeline.md)")
      ->check(brdf::cli::Range(0, fmt::kMaxPipeline))
      ->capture_default_str();
  app.add_flag("--seg", seg,
               "the segmented quadratic (BrdfSeg against seg::seg_unit, docs/seg.md) instead of "
               "the block");
  app.add_option("--fault-prom", fault_text,
                 "ADDR:BIT: flip one bit of one word of the SystemC model's copy of the image "
                 "(the golden side keeps the image), to show that the check bites");
  app.add_option("--n-lo", n_lo, "first n code")->check(brdf::cli::Range(0, fmt::kPromDepth - 1));
  app.add_option("--n-hi", n_hi, "last n code")->check(brdf::cli::Range(0, fmt::kPromDepth - 1));
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  if (n_lo > n_hi) {
    std::fprintf(stderr, "%s: --n-lo %u above --n-hi %u\n", kTool, n_lo, n_hi);
    return 2;
  }
  if (seg && pipeline != 0) return brdf::cli::fail(kTool, 2, "--seg: no --pipeline");
  PromFault fault;
  if (!fault_text.empty()) {
    const int word_bits = seg ? brdf::seg::kWordBits : 32;
    const auto pair = brdf::cli::parse_unsigned_pair(fault_text, ':', fmt::kPromDepth - 1);
    if (!pair || pair->second >= static_cast<uint64_t>(word_bits))
      return brdf::cli::fail(kTool, 2,
                             "--fault-prom " + fault_text + ": expected ADDR:BIT, ADDR 0.." +
                                 std::to_string(fmt::kPromDepth - 1) + ", BIT 0.." +
                                 std::to_string(word_bits - 1));
    fault = {true, static_cast<uint32_t>(pair->first), static_cast<uint32_t>(pair->second)};
  }
  if (images.empty()) {
    if (seg) images.push_back(std::string(BRDF_ROM_DIR) + "/seg");
    for (int k = 0; !seg && k <= fmt::kMaxSquarings; ++k)
      images.push_back(std::string(BRDF_ROM_DIR) + "/" + brdf::prom_basename(k) + ".hex");
  }
  for (const std::string& path : images) {
    const int rc = seg ? check_seg(path, n_lo, n_hi, threads, fault)
                       : check_image(path, pipeline, n_lo, n_hi, threads, fault);
    if (rc != 0) return rc;
  }
  return 0;
}

// No SystemC banner in the output.
int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  return sc_core::sc_elab_and_sim(argc, argv);
}
