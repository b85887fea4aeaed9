// brdf-accuracy: the accuracy summary of the model, per range of n: the
// worst relative error where cos^n >= the ordinate (the paper's Fig. 3
// figure) and the worst absolute error over cos in [0, 1], for the double
// model with the exact a(n) and for the bit-exact datapath with its PROM.
// --pow ID (or all) prints the same figures for the log2/exp2 pow unit
// (docs/pow.md) over every cos code of every n, with its error bound; --seg
// those of the segmented quadratic (docs/seg.md).
#include "brdf/accuracy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "brdf/cli.h"
#include "brdf/error_sweep.h"
#include "brdf/format.h"
#include "brdf/parallel.h"
#include "brdf/pow_unit.h"
#include "brdf/prom.h"
#include "brdf/seg_unit.h"

constexpr const char* kTool = "brdf-accuracy";

namespace {

// The ranges of n of the README's tables.
const std::vector<std::pair<int, int>> kRanges = {{1, 1},     {2, 2},     {3, 8},
                                                  {9, 64},    {65, 256},  {257, 512},
                                                  {513, 1000}, {2, 512},  {1, 1000}};

// One n of a pow configuration: the accuracy figures over every cos code,
// the largest |spec - t^n 2^16| in LSBs and the bound there.
struct PowAtN {
  brdf::CodeFigures fig;
  double bound_lsb = 0;
};

// The figures of one pow configuration, per n, on `threads` threads.
std::vector<PowAtN> pow_figures(const brdf::pow::PowConfig& cfg, double ordinate,
                                unsigned threads) {
  const brdf::pow::PowTables tables = brdf::pow::pow_tables(cfg);
  std::vector<PowAtN> at(brdf::fmt::kNMax + 1);
  brdf::parallel_for(brdf::fmt::kNMax, threads, [&](size_t i) {
    const int n = static_cast<int>(i) + 1;
    const std::vector<double> ideal = brdf::ideal_at_codes(n);
    at[n].fig = brdf::code_errors(
        ideal, [&](uint32_t c) { return brdf::pow::pow_spec(cfg, tables, c, n); },
        [n](double t) { return std::pow(t, n); }, ordinate);
    at[n].bound_lsb = brdf::pow::error_bound_lsb(cfg, n);
  });
  return at;
}

int print_pow(const std::string& which, double ordinate, unsigned threads) {
  std::string error;
  const std::vector<brdf::pow::PowConfig> configs = brdf::pow::pow_configs_named(which, error);
  if (configs.empty()) return brdf::cli::fail(kTool, 2, error);
  std::printf("The log2/exp2 pow unit (docs/pow.md), every cos code 0..1.0 of every n 1..1000\n");
  std::printf(
      "rel: worst relative error where cos^n >= %.2f; abs: worst absolute error; "
      "LSB: worst |spec - t^n 2^16| (bound)\n\n",
      ordinate);
  std::printf("%-6s %-3s %-4s %-4s | %-22s %-22s %-20s %-10s %s\n", "config", "deg", "S_L", "S_E",
              "rel, n <= 512 (at n)", "rel, n <= 1000 (at n)", "abs (at n)", "monotonic",
              "LSB (bound)");
  for (const brdf::pow::PowConfig& cfg : configs) {
    const std::vector<PowAtN> at = pow_figures(cfg, ordinate, threads);
    double rel512 = 0, rel = 0, abs = 0, lsb = 0, bound = 0;
    int rel512_n = 0, rel_n = 0, abs_n = 0, lsb_n = 0;
    bool monotonic = true, within = true;
    for (int n = brdf::fmt::kNMin; n <= brdf::fmt::kNMax; ++n) {
      const brdf::ErrorFigures& e = at[n].fig.errors;
      if (n <= 512 && e.worst_rel > rel512) rel512 = e.worst_rel, rel512_n = n;
      if (e.worst_rel > rel) rel = e.worst_rel, rel_n = n;
      if (e.worst_abs > abs) abs = e.worst_abs, abs_n = n;
      if (at[n].fig.max_dev_lsb > lsb) lsb = at[n].fig.max_dev_lsb, lsb_n = n;
      bound = std::max(bound, at[n].bound_lsb);
      monotonic = monotonic && at[n].fig.monotonic;
      within = within && at[n].fig.max_dev_lsb <= at[n].bound_lsb;
    }
    std::printf(
        "%-6s %-3d %-4d %-4d | %9.5f %% (%4d)       %9.5f %% (%4d)       %9.4g (%4d)      "
        "%-10s %.2f (%.2f) at n = %d%s\n",
        cfg.id, cfg.degree, cfg.log2_index, cfg.exp2_index, 100 * rel512, rel512_n, 100 * rel,
        rel_n, abs, abs_n, monotonic ? "yes" : "NO", lsb, bound, lsb_n,
        within ? "" : "  ABOVE THE BOUND");
    if (!monotonic || !within) return 1;
  }
  return 0;
}

// --seg: the segmented quadratic (docs/seg.md) per range of n, its real
// model (the PROM's coefficients in real arithmetic) beside the bit-exact
// unit over every cos code. Exit 1 if the unit is not monotonic somewhere.
int print_seg(double ordinate, unsigned threads) {
  const std::vector<uint64_t> table = brdf::seg::seg_table();
  std::vector<brdf::ErrorFigures> real(brdf::fmt::kNMax + 1);
  std::vector<brdf::CodeFigures> fixed(brdf::fmt::kNMax + 1);
  brdf::parallel_for(brdf::fmt::kNMax, threads, [&](size_t i) {
    const int n = static_cast<int>(i) + 1;
    real[n] = brdf::approximation_errors(
        [&](double t) { return brdf::seg::seg_real(table, n, t); }, n, ordinate);
    fixed[n] = brdf::code_errors(
        brdf::ideal_at_codes(n),
        [&](uint32_t c) { return brdf::seg::seg_spec(table, static_cast<uint32_t>(n), c); },
        nullptr, ordinate);
  });
  std::printf("The segmented quadratic (docs/seg.md): real model and every cos code 0..1.0\n");
  std::printf("rel: worst relative error where cos^n >= %.2f; abs: worst absolute error\n\n",
              ordinate);
  std::printf("%-11s | %-21s %-21s | %-21s %-21s\n", "n", "real rel (at n)", "real abs (at n)",
              "fixed rel (at n)", "fixed abs (at n)");
  bool monotonic = true;
  for (const auto& [lo, hi] : kRanges) {
    double rr = 0, ra = 0, fr = 0, fa = 0;
    int rr_n = lo, ra_n = lo, fr_n = lo, fa_n = lo;
    for (int n = lo; n <= hi; ++n) {
      if (real[n].worst_rel > rr) rr = real[n].worst_rel, rr_n = n;
      if (real[n].worst_abs > ra) ra = real[n].worst_abs, ra_n = n;
      if (fixed[n].errors.worst_rel > fr) fr = fixed[n].errors.worst_rel, fr_n = n;
      if (fixed[n].errors.worst_abs > fa) fa = fixed[n].errors.worst_abs, fa_n = n;
      monotonic = monotonic && fixed[n].monotonic;
    }
    char label[32];
    std::snprintf(label, sizeof label, lo == hi ? "%d" : "%d..%d", lo, hi);
    std::printf("%-11s | %8.4f %% (%4d)      %8.5f (%4d)       | %8.4f %% (%4d)      %8.5f (%4d)\n",
                label, 100 * rr, rr_n, ra, ra_n, 100 * fr, fr_n, fa, fa_n);
  }
  std::printf("\nmonotonic in cos at every code of every n: %s\n", monotonic ? "yes" : "NO");
  return monotonic ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  brdf::cli::App app{"Accuracy summary of the quadratic BRDF approximation"};
  app.exit_codes(
      "0 done, 1 with --pow: a configuration not monotonic or above its bound, with --seg: not "
      "monotonic, 2 bad usage.");
  brdf::PromFormat format;
  double ordinate = brdf::kPaperOrdinate;
  app.add_option("--ordinate", ordinate, "relative error counted where cos^n >= this")
      ->check(brdf::cli::Range(1e-6, 1.0));
  app.add_option("--word-bits", format.word_bits, "PROM word width");
  app.add_option("--frac-bits", format.frac_bits, "PROM fraction bits");
  std::string pow_id;
  unsigned threads = 2;
  app.add_option("--pow", pow_id,
                 "instead: the log2/exp2 pow unit's figures, configuration ID or all (exit 1 "
                 "if one is not monotonic or exceeds its bound)");
  bool seg = false;
  app.add_flag("--seg", seg,
               "instead: the segmented quadratic's figures (docs/seg.md; exit 1 if not monotonic)");
  brdf::cli::add_threads(app, threads, "worker threads for --pow and --seg");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  if (!pow_id.empty()) return print_pow(pow_id, ordinate, threads);
  if (seg) return print_seg(ordinate, threads);
  if (const std::string why = brdf::check_prom_format(format); !why.empty())
    return brdf::cli::fail(kTool, 2, why);
  const std::vector<uint32_t> prom = brdf::prom_table(format);

  std::printf("Worst relative error where cos^n >= %.2f, worst absolute error over cos in [0, 1]\n",
              ordinate);
  std::printf("double: exact a(n); fixed: PROM UQ%d.%d, every cos code 0..1.0, output UQ1.%d\n\n",
              format.word_bits - format.frac_bits, format.frac_bits, brdf::fmt::kOutFrac);
  std::printf("%-11s | %-21s %-21s | %-21s %-21s\n", "n", "double rel (at n)", "double abs (at n)",
              "fixed rel (at n)", "fixed abs (at n)");
  for (const auto& [lo, hi] : kRanges) {
    const brdf::RangeFigures d = brdf::double_range_errors(lo, hi, ordinate);
    const brdf::RangeFigures f = brdf::fixed_range_errors(lo, hi, prom, format.frac_bits, ordinate);
    char label[32];
    std::snprintf(label, sizeof label, lo == hi ? "%d" : "%d..%d", lo, hi);
    std::printf("%-11s | %8.4f %% (%4d)      %8.5f (%4d)       | %8.4f %% (%4d)      %8.5f (%4d)\n",
                label, 100 * d.worst.worst_rel, d.worst_rel_n, d.worst.worst_abs, d.worst_abs_n,
                100 * f.worst.worst_rel, f.worst_rel_n, f.worst.worst_abs, f.worst_abs_n);
  }
  std::printf("\nThe paper claims <= 4 %% for n in (1, 512].\n");
  return 0;
}
