// brdf-accuracy: the accuracy summary of the model, per range of n: the
// worst relative error where cos^n >= the ordinate (the paper's Fig. 3
// figure) and the worst absolute error over cos in [0, 1], for the double
// model with the exact a(n) and for the bit-exact datapath with its PROM.
#include <cstdio>
#include <utility>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/cli.h"
#include "brdf/format.h"
#include "brdf/prom.h"

constexpr const char* kTool = "brdf-accuracy";

int main(int argc, char** argv) {
  brdf::cli::App app{"Accuracy summary of the quadratic BRDF approximation"};
  brdf::PromFormat format;
  double ordinate = brdf::kPaperOrdinate;
  app.add_option("--ordinate", ordinate, "relative error counted where cos^n >= this")
      ->check(brdf::cli::Range(1e-6, 1.0));
  app.add_option("--word-bits", format.word_bits, "PROM word width");
  app.add_option("--frac-bits", format.frac_bits, "PROM fraction bits");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  if (const std::string why = brdf::check_prom_format(format); !why.empty())
    return brdf::cli::fail(kTool, 2, why);
  const std::vector<uint32_t> prom = brdf::prom_table(format);

  const std::vector<std::pair<int, int>> ranges = {{1, 1},     {2, 2},     {3, 8},
                                                   {9, 64},    {65, 256},  {257, 512},
                                                   {513, 1000}, {2, 512},  {1, 1000}};
  std::printf("Worst relative error where cos^n >= %.2f, worst absolute error over cos in [0, 1]\n",
              ordinate);
  std::printf("double: exact a(n); fixed: PROM UQ%d.%d, every cos code 0..1.0, output UQ1.%d\n\n",
              format.word_bits - format.frac_bits, format.frac_bits, brdf::fmt::kOutFrac);
  std::printf("%-11s | %-21s %-21s | %-21s %-21s\n", "n", "double rel (at n)", "double abs (at n)",
              "fixed rel (at n)", "fixed abs (at n)");
  for (const auto& [lo, hi] : ranges) {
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
