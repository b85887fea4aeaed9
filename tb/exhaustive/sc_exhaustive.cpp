// brdf-sc-exhaustive: the SystemC model's datapath against the golden one at
// every (n, cos) input code, for every image given (default: the committed
// images of k = 0 .. 3, 2^28 codes each), for the paper's block or, with
// --pipeline 1, the pipelined one (its own parts, the same results).
//
// The SystemC side is BrdfBlock::evaluate: the parts' eval()s that the
// model's SC_METHOD calls, chained without the kernel, so that 2^30 samples
// take seconds; the lockstep checks the same parts under the kernel,
// cycle by cycle. The golden side is fixed::spec_squarings on the image's
// word for n. Both read one image; that the image is what the generator
// gives is the PROM tests' job.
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
#include "brdf/squarings.h"
#include "brdf/stopwatch.h"
#include "brdf_sc/brdf_block.h"

#ifndef BRDF_ROM_DIR
#error "BRDF_ROM_DIR: the directory of the committed PROM images, set by CMake"
#endif

namespace {

namespace fmt = brdf::fmt;
namespace fixed = brdf::fixed;
using brdf::parallel_for;

constexpr const char* kTool = "brdf-sc-exhaustive";
constexpr uint32_t kCosCodes = 1u << fmt::kCosBits;

struct Mismatch {
  uint32_t n = 0, cos = 0;
  brdf::sc::BrdfBlock::Result sc{}, golden{};
};

brdf::sc::BrdfBlock::Result golden(const brdf::LoadedProm& img, uint32_t n, uint32_t cos) {
  return {fixed::spec_squarings(img.squarings, img.words[n], cos), fixed::range_error(n)};
}

// One image: the model against the golden datapath over n in [lo, hi] and
// every cos code. Returns the exit status.
int check_image(const std::string& path, int pipeline, uint32_t lo, uint32_t hi,
                unsigned threads) {
  const brdf::LoadedProm img = brdf::load_checked_prom(path);
  if (!img.error.empty()) {
    std::fprintf(stderr, "%s: %s\n", kTool, img.error.c_str());
    return 2;
  }
  std::optional<brdf::sc::BrdfBlock> model;
  try {
    model.emplace(("sc_p" + std::to_string(pipeline) + "_k" + std::to_string(img.squarings)).c_str(),
                  img, pipeline);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s: %s\n", kTool, path.c_str(), e.what());
    return 2;
  }

  std::vector<std::optional<Mismatch>> found(hi - lo + 1);
  const auto t0 = std::chrono::steady_clock::now();
  parallel_for(hi - lo + 1, threads, [&](size_t i) {
    const uint32_t n = lo + static_cast<uint32_t>(i);
    for (uint32_t cos = 0; cos < kCosCodes; ++cos) {
      const auto sc = model->evaluate(n, cos);
      const auto want = golden(img, n, cos);
      if (sc.spec != want.spec || sc.range_err != want.range_err) {
        found[n - lo] = Mismatch{n, cos, sc, want};
        return false;
      }
    }
    return true;
  });
  const double sc_s = brdf::seconds_since(t0);
  // The configuration: k, and the pipeline where it is not the paper's.
  const std::string config =
      "k=" + std::to_string(img.squarings) + (pipeline == 0 ? "" : " pipeline=" + std::to_string(pipeline));
  for (const auto& m : found) {
    if (!m) continue;
    std::fprintf(stderr,
                 "%s: %s: mismatch at %s n=%u cos=0x%05x: systemc spec=0x%05x range_err=%d, "
                 "golden spec=0x%05x range_err=%d\n",
                 kTool, path.c_str(), config.c_str(), m->n, m->cos, m->sc.spec, m->sc.range_err,
                 m->golden.spec, m->golden.range_err);
    return 1;
  }

  // The reference: the golden datapath alone over the same codes.
  std::atomic<uint32_t> checksum{0};
  const auto t1 = std::chrono::steady_clock::now();
  parallel_for(hi - lo + 1, threads, [&](size_t i) {
    const uint32_t n = lo + static_cast<uint32_t>(i);
    uint32_t sum = 0;
    for (uint32_t cos = 0; cos < kCosCodes; ++cos) sum += golden(img, n, cos).spec;
    checksum += sum;
  });
  const double golden_s = brdf::seconds_since(t1);
  const uint64_t vectors = uint64_t{hi - lo + 1} * kCosCodes;
  std::printf(
      "%s: %s %s: %llu vectors (n %u..%u x %u cos codes), all equal; systemc + golden %.2f s, "
      "golden alone %.2f s (checksum %08x), ratio %.1f\n",
      kTool, config.c_str(), path.c_str(), static_cast<unsigned long long>(vectors), lo, hi,
      kCosCodes, sc_s, golden_s, checksum.load(), sc_s / golden_s);
  return 0;
}

}  // namespace

int sc_main(int argc, char** argv) {
  brdf::cli::App app{"Compares the SystemC model's datapath with the golden one at every (n, cos) code."};
  app.exit_codes("0 all equal, 1 a mismatch, 2 bad usage or an unreadable image.");
  std::vector<std::string> images;
  for (int k = 0; k <= fmt::kMaxSquarings; ++k)
    images.push_back(std::string(BRDF_ROM_DIR) + "/" + brdf::prom_basename(k) + ".hex");
  unsigned threads = 2;
  int pipeline = 0;
  uint32_t n_lo = 0, n_hi = fmt::kPromDepth - 1;
  app.add_option("images", images, "PROM images (default: the committed ones, k = 0..3)");
  brdf::cli::add_threads(app, threads, "worker threads");
  app.add_option("--pipeline", pipeline,
                 "the block's Pipeline, 0 (the paper's) or 1 (registers inside the arithmetic, "
                 "docs/pipeline.md)")
      ->check(brdf::cli::Range(0, fmt::kMaxPipeline))
      ->capture_default_str();
  app.add_option("--n-lo", n_lo, "first n code")->check(brdf::cli::Range(0, fmt::kPromDepth - 1));
  app.add_option("--n-hi", n_hi, "last n code")->check(brdf::cli::Range(0, fmt::kPromDepth - 1));
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  if (n_lo > n_hi) {
    std::fprintf(stderr, "%s: --n-lo %u above --n-hi %u\n", kTool, n_lo, n_hi);
    return 2;
  }
  for (const std::string& path : images)
    if (const int rc = check_image(path, pipeline, n_lo, n_hi, threads); rc != 0) return rc;
  return 0;
}

// No SystemC banner in the output.
int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  return sc_core::sc_elab_and_sim(argc, argv);
}
