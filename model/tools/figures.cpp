// brdf-figures: the paper's figures, from the golden model and from the
// Verilated RTL's output (not the golden function's), as CSV and PNG.
//
//   fig2a.csv  n,x,cos,cos_n,quadratic,rtl        n = 2, 10, 100, 1000
//   fig2b.csv  n,x,rel_err_double,rel_err_rtl     signed, where cos^n x > 0
//   fig3.csv   n,max_rel_err_double,max_rel_err_rtl   n = 2 .. 512, ordinate >= 0.56
//
// x is the angle (rad) of the cos code the RTL was driven with; "double"
// is the clamped quadratic with the exact a(n), "rtl" the block's output
// for that code. Fig. 3's RTL column is the worst over every cos code 0 ..
// 1.0; the tool checks it against the golden datapath (fixed_model_errors)
// and fails rather than write figures the two models disagree on.
//
// --check-fig3 FILE checks a fig3.csv (the committed one in CI): columns,
// rows, the double column recomputed, the RTL column equal to the golden.
//
// Exit: 0 done, 1 a check failed, 2 bad usage, input or environment.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/cli.h"
#include "brdf/coeff.h"
#include "brdf/error_sweep.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/shading.h"
#include "brdf/stopwatch.h"
#include "plot.h"
#include "rtl_sweep.h"

namespace {

namespace fmt = brdf::fmt;
using brdf::sweep::csv_number;

constexpr const char* kTool = "brdf-figures";
constexpr const char* kFig3Header = "n,max_rel_err_double,max_rel_err_rtl";
constexpr int kFig3NLo = 2;  // the paper's n in (1, 512]
constexpr int kFig3NHi = 512;
constexpr int kFig2Ns[] = {2, 10, 100, 1000};
constexpr int kFig2Points = 600;

constexpr double kPi = 3.14159265358979323846;

int fail(int rc, const std::string& what) { return brdf::cli::fail(kTool, rc, what); }

std::vector<uint32_t> all_codes() {
  std::vector<uint32_t> codes;
  for (uint32_t c = 0; c <= static_cast<uint32_t>(fmt::kCosOne); ++c) codes.push_back(c);
  return codes;
}

// The golden figures of one n for Fig. 3.
struct Fig3Row {
  int n = 0;
  double rel_double = 0.0;
  double rel_golden = 0.0;  // fixed_model_errors: the bit-exact datapath
};

Fig3Row fig3_golden(int n, const std::vector<uint32_t>& prom) {
  return {n, brdf::double_model_errors(n).worst_rel,
          brdf::fixed_model_errors(n, prom[n], fmt::kAFracDefault).worst_rel};
}

std::string fig3_line(int n, double rel_double, double rel_rtl) {
  return std::to_string(n) + "," + csv_number(rel_double) + "," + csv_number(rel_rtl) + "\n";
}

// The paper's claim over Fig. 3's rows: <= 4 % for n in (1, 512].
constexpr double kPaperClaim = 0.04;
struct Claim {
  double worst_double = 0.0, worst_rtl = 0.0;
  int n_double = 0, n_rtl = 0;
  void take(int n, double rel_double, double rel_rtl) {
    if (rel_double > worst_double) worst_double = rel_double, n_double = n;
    if (rel_rtl > worst_rtl) worst_rtl = rel_rtl, n_rtl = n;
  }
  bool holds() const { return worst_double <= kPaperClaim && worst_rtl <= kPaperClaim; }
  std::string line() const {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the paper's claim (<= 4 %% for n in (1, 512]) %s: worst %.4g %% (double, n = "
                  "%d), %.4g %% (RTL, n = %d)",
                  holds() ? "holds" : "FAILS", 100 * worst_double, n_double, 100 * worst_rtl,
                  n_rtl);
    return buf;
  }
};

// Fig. 3 through the RTL. Empty optional and a message on a disagreement.
std::optional<std::string> fig3(brdf::sweep::RtlSweep& rtl, const std::vector<uint32_t>& prom,
                                std::string& error) {
  const std::vector<uint32_t> codes = all_codes();
  std::string csv = std::string(kFig3Header) + "\n";
  Claim claim;
  const auto t0 = std::chrono::steady_clock::now();
  for (int n = kFig3NLo; n <= kFig3NHi; ++n) {
    const std::vector<uint32_t> out = rtl.run(static_cast<uint32_t>(n), codes);
    const std::vector<double> ideal = brdf::ideal_at_codes(n);
    const double rel_rtl =
        brdf::code_errors(ideal, [&](uint32_t c) { return out[c]; }).errors.worst_rel;
    const Fig3Row g = fig3_golden(n, prom);
    // Bit for bit at every code, then the figure (the same arithmetic).
    int c = 0;
    while (c <= fmt::kCosOne && out[c] == brdf::fixed::spec(prom[n], c)) ++c;
    if (c <= fmt::kCosOne || rel_rtl != g.rel_golden) {
      error = "fig3: at n=" + std::to_string(n) + " the RTL's worst relative error is " +
              csv_number(rel_rtl) + ", the golden datapath's " + csv_number(g.rel_golden);
      if (c <= fmt::kCosOne)
        error += "; at cos code " + std::to_string(c) + " the RTL gives " + std::to_string(out[c]) +
                 ", the golden datapath " + std::to_string(brdf::fixed::spec(prom[n], c));
      return std::nullopt;
    }
    csv += fig3_line(n, g.rel_double, rel_rtl);
    claim.take(n, g.rel_double, rel_rtl);
    if (n % 128 == 0 || n == kFig3NHi)
      std::printf("%s: fig3: n %d..%d of %d..%d through the RTL, %.1f s\n", kTool, kFig3NLo, n,
                  kFig3NLo, kFig3NHi, brdf::seconds_since(t0));
    std::fflush(stdout);
  }
  std::printf("%s: fig3: %d n, the RTL equals the golden model at every one\n", kTool,
              kFig3NHi - kFig3NLo + 1);
  std::printf("%s: fig3: %s\n", kTool, claim.line().c_str());
  if (!claim.holds()) {
    error = "fig3: " + claim.line();
    return std::nullopt;
  }
  return csv;
}

// Fig. 2a and 2b: kFig2Points angles per n up to where cos^n x is small.
std::optional<std::pair<std::string, std::string>> fig2(brdf::sweep::RtlSweep& rtl,
                                                        const std::vector<uint32_t>& prom,
                                                        std::string& error) {
  std::string a = "n,x,cos,cos_n,quadratic,rtl\n", b = "n,x,rel_err_double,rel_err_rtl\n";
  for (const int n : kFig2Ns) {
    const double x_max = std::min(kPi / 2, 5.0 / std::sqrt(n));
    std::vector<uint32_t> codes;
    for (int i = 0; i <= kFig2Points; ++i) {
      const auto c = static_cast<uint32_t>(
          std::lround(std::ldexp(std::cos(x_max * i / kFig2Points), fmt::kCosFrac)));
      if (codes.empty() || codes.back() != c) codes.push_back(c);
    }
    const std::vector<uint32_t> out = rtl.run(static_cast<uint32_t>(n), codes);
    const double an = brdf::a_of_n(n);
    for (size_t i = 0; i < codes.size(); ++i) {
      if (out[i] != brdf::fixed::spec(prom[n], codes[i])) {
        error = "fig2: at n=" + std::to_string(n) + " cos code " + std::to_string(codes[i]) +
                " the RTL gives " + std::to_string(out[i]) + ", the golden datapath " +
                std::to_string(brdf::fixed::spec(prom[n], codes[i]));
        return std::nullopt;
      }
      const double t = std::ldexp(codes[i], -fmt::kCosFrac), x = std::acos(t);
      const double ideal = brdf::ideal_spec(t, n), quad = brdf::quadratic_clamped(t, an);
      const double got = std::ldexp(out[i], -fmt::kOutFrac);
      const std::string head = std::to_string(n) + "," + csv_number(x) + ",";
      a += head + csv_number(t) + "," + csv_number(ideal) + "," + csv_number(quad) + "," +
           csv_number(got) + "\n";
      if (ideal > 0.0)
        b += head + csv_number((quad - ideal) / ideal) + "," + csv_number((got - ideal) / ideal) +
             "\n";
    }
    std::printf("%s: fig2: n=%d, %zu cos codes through the RTL\n", kTool, n, codes.size());
  }
  return std::pair{a, b};
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

// A fig3.csv against the golden model. 0 equal, 1 a value differs, 2 malformed.
int check_fig3(const std::string& path) {
  std::ifstream in(path);
  if (!in) return fail(2, path + ": cannot read");
  std::string line;
  if (!std::getline(in, line) || line != kFig3Header)
    return fail(2,
                path + ": header: expected '" + std::string(kFig3Header) + "', got '" + line + "'");
  const std::vector<uint32_t> prom = brdf::prom_table();
  Claim claim;
  int n = kFig3NLo, row = 2;
  for (; std::getline(in, line); ++n, ++row) {
    const std::vector<std::string> f = split(line, ',');
    const std::string where = path + ": line " + std::to_string(row);
    if (f.size() != 3)
      return fail(2, where + ": expected 3 fields, got " + std::to_string(f.size()));
    if (n > kFig3NHi)
      return fail(2, where + ": expected no rows after n=" + std::to_string(kFig3NHi));
    if (f[0] != std::to_string(n))
      return fail(2, where + ": n: expected " + std::to_string(n) + ", got '" + f[0] + "'");
    const Fig3Row g = fig3_golden(n, prom);
    if (f[1] != csv_number(g.rel_double))
      return fail(1, where + ": max_rel_err_double is " + f[1] + ", the double model gives " +
                         csv_number(g.rel_double));
    if (f[2] != csv_number(g.rel_golden))
      return fail(1, where + ": max_rel_err_rtl is " + f[2] + ", the golden datapath gives " +
                         csv_number(g.rel_golden));
    claim.take(n, g.rel_double, g.rel_golden);
  }
  if (n != kFig3NHi + 1)
    return fail(2, path + ": rows: expected n " + std::to_string(kFig3NLo) + ".." +
                       std::to_string(kFig3NHi) + ", the file ends before n=" + std::to_string(n));
  std::printf(
      "%s: %s: n %d..%d, columns %s, the double column as recomputed, the RTL column "
      "equal to the golden datapath\n",
      kTool, path.c_str(), kFig3NLo, kFig3NHi, kFig3Header);
  std::printf("%s: %s: %s\n", kTool, path.c_str(), claim.line().c_str());
  return claim.holds() ? 0 : fail(1, path + ": " + claim.line());
}

struct FiguresOptions {
  std::string out_dir, fault_text;
  std::string prom_path = BRDF_DEFAULT_PROM;
  std::string gnuplot = BRDF_GNUPLOT;
  std::vector<std::string> only;
  bool png = true;
};

// The image, checked against the golden table, into rtl's PROM, with the
// fault of --fault-prom planted. Returns 0, or the exit status after saying why.
int load_rtl(const FiguresOptions& o, std::vector<uint32_t>& prom,
             std::optional<brdf::sweep::RtlSweep>& rtl) {
  const brdf::LoadedProm img = brdf::load_checked_prom(o.prom_path);
  if (!img.error.empty()) return fail(2, img.error);
  const brdf::PromFormat rtl_format{};
  if (img.format.word_bits != rtl_format.word_bits || img.format.frac_bits != rtl_format.frac_bits)
    return fail(2, o.prom_path + ": format: expected UQ10.14 words as the Verilated RTL");
  prom = brdf::prom_table(rtl_format);
  for (int a = 0; a < fmt::kPromDepth; ++a)
    if (img.words[a] != prom[a])
      return fail(
          1, o.prom_path + ": word at address " + std::to_string(a) + " differs from prom_table()");

  rtl.emplace(img.words);
  if (o.fault_text.empty()) return 0;
  const auto fault = brdf::cli::parse_unsigned_pair(o.fault_text, ':', INT32_MAX);
  const int addr = fault ? static_cast<int>(fault->first) : -1;
  const int bit = fault ? static_cast<int>(fault->second) : -1;
  if (!fault || addr >= fmt::kPromDepth || bit >= rtl_format.word_bits)
    return fail(2, "--fault-prom: expected ADDR:BIT with ADDR 0.." +
                       std::to_string(fmt::kPromDepth - 1) + " and BIT 0.." +
                       std::to_string(rtl_format.word_bits - 1) + ", got '" + o.fault_text + "'");
  rtl->flip_prom_bit(addr, bit);
  std::printf("%s: fault planted: bit %d of the RTL's PROM word %d flipped\n", kTool, bit, addr);
  return 0;
}

int make_figures(const FiguresOptions& o) {
  const auto wanted = [&](const char* fig) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), fig) != o.only.end();
  };
  std::vector<uint32_t> prom;
  std::optional<brdf::sweep::RtlSweep> rtl;
  if (const int rc = load_rtl(o, prom, rtl); rc != 0) return rc;

  // Every input checked: now gnuplot and the output directory, before the sweeps.
  if (o.png)
    if (const std::string why = brdf::sweep::check_gnuplot(o.gnuplot); !why.empty())
      return fail(2, why);
  if (const std::string why = brdf::sweep::check_output_dir(o.out_dir); !why.empty())
    return fail(2, why);

  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::pair<std::string, std::string>> plots;  // script, png
  const std::string plot_dir = BRDF_PLOT_DIR;
  std::string error;
  try {
    if (wanted("fig2")) {
      const auto f = fig2(*rtl, prom, error);
      if (!f) return fail(1, error);
      files.emplace_back("fig2a.csv", f->first);
      files.emplace_back("fig2b.csv", f->second);
      plots.emplace_back(plot_dir + "/fig2a.gp", "fig2a.png");
      plots.emplace_back(plot_dir + "/fig2b.gp", "fig2b.png");
    }
    if (wanted("fig3")) {
      const auto f = fig3(*rtl, prom, error);
      if (!f) return fail(1, error);
      files.emplace_back("fig3.csv", *f);
      plots.emplace_back(plot_dir + "/fig3.gp", "fig3.png");
    }
  } catch (const std::runtime_error& e) {
    return fail(1, e.what());
  }
  if (!o.png) plots.clear();
  if (const std::string why =
          brdf::sweep::write_outputs_and_plots(kTool, stdout, o.out_dir, files, o.gnuplot, plots);
      !why.empty())
    return fail(2, why);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  brdf::cli::App app{
      "The paper's Fig. 2a, 2b and 3 from the golden model and the Verilated RTL, as CSV "
      "and PNG (gnuplot)."};
  app.exit_codes("0 done, 1 a check failed, 2 bad usage, input or environment.");
  FiguresOptions o;
  std::string check;
  bool no_png = false;
  app.add_option("--out", o.out_dir, "directory for the CSV and PNG files");
  app.add_option("--only", o.only, "figures to make: fig2 (2a and 2b), fig3 (default both)")
      ->check(brdf::cli::IsMember({"fig2", "fig3"}))
      ->delimiter(',');
  app.add_flag("--no-png", no_png, "write the CSV files only");
  app.add_option("--prom", o.prom_path, "PROM image ($readmemh hex) loaded into the RTL")
      ->capture_default_str();
  app.add_option("--fault-prom", o.fault_text,
                 "ADDR:BIT: flip that bit of the RTL's PROM word (shows that the check fires)");
  app.add_option("--gnuplot", o.gnuplot, "gnuplot executable")->capture_default_str();
  app.add_option("--check-fig3", check,
                 "check this fig3.csv against the golden model instead of making figures");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;
  o.png = !no_png;
  if (!check.empty()) return check_fig3(check);
  if (o.out_dir.empty()) return fail(2, "--out: expected a directory (or --check-fig3 FILE)");
  return make_figures(o);
}
