// brdf-render: renders a scene through the block (docs/render.md).
//
// An sc_main program, since the systemc engine elaborates SystemC; the
// kernel starts only when that engine runs, and at most once.
#include "render.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <systemc>
#include <thread>

#include "brdf/cli.h"
#include "brdf/fields.h"
#include "brdf/format.h"

namespace {

constexpr const char* kProg = "brdf-render";

int run(int argc, char** argv) {
  brdf::render::Options opt;
  std::string engine = "golden", size;
  std::vector<std::string> faults;
  opt.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  brdf::cli::App app{
      "Renders a JSON scene (docs/render.md) to a PNG image: ray casting in double, the specular "
      "term of each lit fragment through the chosen engine."};
  app.exit_codes("0 done, 1 the engines differ (printed), 2 bad usage or input.");
  app.add_option("scene", opt.scene, "scene file (JSON), or an OBJ file to render alone")
      ->required();
  app.add_option("--engine", engine,
                 "exact (pow in double), golden (the bit-exact model), systemc, rtl (Verilated) or "
                 "all (golden, systemc and rtl, compared at every fragment)")
      ->check(brdf::cli::IsMember({"exact", "golden", "systemc", "rtl", "all"}))
      ->capture_default_str();
  app.add_option("-o,--output", opt.output, "PNG image (default: the scene's name with .png)");
  app.add_option("--heatmap", opt.heatmap, "also write a PNG of |spec - cos^n| per pixel");
  app.add_flag(
      "--no-cull", [&](int64_t) { opt.cull = false; },
      "send every fragment to the engine (the image must not change)");
  app.add_option("--size", size, "WxH: override the scene's image size");
  app.add_option("--wave", opt.wave,
                 "write a VCD of the SystemC engine's ports (name ending .vcd)");
  app.add_option("--squarings", opt.squarings,
                 "K: the block with K squaring stages, 0 (the paper's) .. 3, and its committed "
                 "PROM image rom/a_coeffs_kK.hex")
      ->check(brdf::cli::Range(0, brdf::fmt::kMaxSquarings));
  app.add_option("--prom", opt.prom,
                 "FILE.hex: the block's PROM image, checked against its manifest FILE.json (its "
                 "squarings from there)");
  app.add_option("--pow", opt.pow,
                 "ID: the log2/exp2 pow unit of that configuration (docs/pow.md) in place of the "
                 "block; engines golden, rtl or all");
  app.add_flag("--seg", opt.seg,
               "the segmented quadratic seg8 (docs/seg.md) in place of the block; engines golden, "
               "rtl or all");
  std::string compare;
  app.add_option("--compare", compare,
                 "LIST: the contact sheet to -o: the exact image and one per configuration of "
                 "LIST (paper, k1, k2, k3, a pow id or seg8, separated by commas), each beside its heat "
                 "map and captioned with its figures (docs/render.md)");
  app.add_option("--csv", opt.csv, "with --compare: also a CSV of the sheet's figures");
  brdf::cli::add_threads(app, opt.threads, "threads for ray casting");
  app.add_option("--test-cull-offset", opt.test_cull_offset,
                 "test only: add CODES to every zero threshold c0 (culls too much)")
      ->check(brdf::cli::Range(0, 1 << 17));
  app.add_option("--fault", faults,
                 "test only: ENGINE:X:Y:LIGHT flips bit 0 of that engine's result (golden, "
                 "systemc or rtl) for that fragment");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kProg)) return *rc;
  opt.engine = *brdf::render::parse_engine(engine);
  if (!size.empty()) {
    const auto wh = brdf::cli::parse_unsigned_pair(size, 'x', 999999);
    if (!wh) {
      std::fprintf(stderr, "%s: --size %s: expected WxH, e.g. 64x64\n", kProg, size.c_str());
      return 2;
    }
    opt.width = static_cast<int>(wh->first);
    opt.height = static_cast<int>(wh->second);
    if (opt.width == 0 || opt.height == 0) {
      std::fprintf(stderr, "%s: --size %s: expected a width and height of at least 1\n", kProg,
                   size.c_str());
      return 2;
    }
  }
  if (!compare.empty()) {
    opt.compare = brdf::cli::split_fields(compare, ',');
    for (const std::string& name : opt.compare)
      if (name.empty()) {
        std::fprintf(stderr, "%s: --compare %s: expected names separated by commas, no empty one\n",
                     kProg, compare.c_str());
        return 2;
      }
  } else if (!opt.csv.empty()) {
    std::fprintf(stderr, "%s: --csv %s: only the sheet writes a CSV (--compare)\n", kProg,
                 opt.csv.c_str());
    return 2;
  }
  for (const std::string& text : faults) {
    brdf::render::Fault f{};
    if (const std::string why = brdf::render::parse_fault(text, f); !why.empty()) {
      std::fprintf(stderr, "%s: %s\n", kProg, why.c_str());
      return 2;
    }
    opt.faults.push_back(f);
  }
  return brdf::render::render(opt);
}

}  // namespace

int sc_main(int argc, char** argv) {
  // No note on sc_stop(): the engine stops the kernel when the stream is done.
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO,
                                          sc_core::SC_DO_NOTHING);
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", kProg, e.what());
    return 2;
  }
}

// SystemC prints its banner on entry to sc_elab_and_sim unless told not to.
int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  return sc_core::sc_elab_and_sim(argc, argv);
}
