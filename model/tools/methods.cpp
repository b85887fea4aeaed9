// brdf-methods: the accuracy of every method of computing cos^n, and of the
// quadratic with k = 0..3 squarings, for every n: the double version
// maximised over t, the fixed-point version over every cos code 0 .. 1.0.
//
// Prints the accuracy table (Markdown) and, with --out, writes
//   methods.csv         that table
//   methods_per_n.csv   n, then <id>_rel_fixed, <id>_abs_fixed per method
//   squarings.csv       n, then per k: j, the PROM word, a, the figures, the
//                       largest distance of the fixed point from the double
//   accuracy_table.md   the table as printed
// and their plots methods.png and squarings.png.
//
// Exit 1 when a fixed-point version strays beyond its documented bound
// from its double version, or is not monotonic in cos; 2 bad usage.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "brdf/error_sweep.h"
#include "brdf/format.h"
#include "brdf/methods.h"
#include "brdf/squarings.h"
#include "brdf/parallel.h"
#include "plot.h"

namespace {

namespace fmt = brdf::fmt;
using brdf::sweep::parallel_for;
using brdf::sweep::csv_number;

constexpr const char* kTool = "brdf-methods";
constexpr int kSplitN = 512;  // the paper's range ends here
constexpr int kPerNDigits = 6;

int fail(int rc, const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", kTool, what.c_str());
  return rc;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct PerN {
  brdf::ErrorFigures dbl;
  brdf::CodeFigures fx;
  double bound_lsb = 0.0;
};

struct Worst {
  double value = 0.0;
  int n = 0;
  void take(double v, int at) {
    if (v >= value) value = v, n = at;
  }
};

struct Summary {
  Worst rel_double_lo, rel_double, abs_double, rel_fixed_lo, rel_fixed, abs_fixed;
  Worst dev, dev_over_bound;
  bool monotonic_fixed = true, monotonic_double = true;
  int first_non_monotonic_n = 0;
  double bound_at_worst_dev = 0.0;
};

// Below 1e-12 is rounding noise of an exact method: printed as 0, no n.
constexpr double kNoise = 1e-12;

std::string percent(const Worst& w) {
  if (w.value < kNoise) return "0 %";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g %% (%d)", 100 * w.value, w.n);
  return buf;
}
std::string plain(const Worst& w) {
  if (w.value < kNoise) return "0";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g (%d)", w.value, w.n);
  return buf;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::vector<int> parse_n_list(const std::string& text, std::string& error) {
  std::vector<int> ns;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || n < fmt::kNMin || n > fmt::kNMax) {
      error = "--n-list: expected n in " + std::to_string(fmt::kNMin) + ".." +
              std::to_string(fmt::kNMax) + " separated by commas, got '" + item + "'";
      return {};
    }
    ns.push_back(n);
  }
  std::sort(ns.begin(), ns.end());
  ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  if (ns.empty()) error = "--n-list: expected at least one n";
  return ns;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Accuracy of every method of computing cos^n and of the quadratic with k squarings, "
      "double and fixed point, for every n."};
  std::string out_dir, n_list;
  std::string gnuplot = BRDF_GNUPLOT;
  unsigned threads = 2;
  bool no_png = false;
  app.add_option("--out", out_dir, "directory for the CSV, Markdown and PNG files");
  app.add_option("--n-list", n_list, "only these n, e.g. 1,2,100 (default every n 1..1000)");
  app.add_option("--threads", threads, "worker threads")->capture_default_str();
  app.add_flag("--no-png", no_png, "no plots");
  app.add_option("--gnuplot", gnuplot, "gnuplot executable")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    return fail(2, e.what());
  }
  if (threads < 1 || threads > 64)
    return fail(2, "--threads: expected 1..64, got " + std::to_string(threads));
  std::vector<int> ns;
  if (n_list.empty()) {
    for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) ns.push_back(n);
  } else {
    std::string error;
    ns = parse_n_list(n_list, error);
    if (!error.empty()) return fail(2, error);
  }
  if (!out_dir.empty() && !no_png)
    if (const std::string why = brdf::sweep::check_gnuplot(gnuplot); !why.empty())
      return fail(2, why);
  if (!out_dir.empty())
    if (const std::string why = brdf::sweep::check_output_dir(out_dir); !why.empty())
      return fail(2, why);
  const bool every_n = static_cast<int>(ns.size()) == fmt::kNMax - fmt::kNMin + 1;

  // The fits of every (n, j), then the plan of every k.
  const auto t0 = std::chrono::steady_clock::now();
  brdf::SquaringsFits fits(fmt::kNMax + 1);
  parallel_for(ns, threads, [&](int n) {
    for (int j = 0; j <= brdf::kMaxSquarings; ++j) fits[n][j] = brdf::fit_squarings(n, j);
  });
  std::vector<brdf::SquaringsPlan> plans;
  for (int k = 0; k <= brdf::kMaxSquarings; ++k) plans.push_back(brdf::plan_squarings(k, fits));
  std::fprintf(stderr, "%s: fitted a for %zu n x %d j in %.1f s\n", kTool, ns.size(),
               brdf::kMaxSquarings + 1, seconds_since(t0));

  const std::vector<brdf::methods::Method> methods = brdf::methods::comparison_methods(plans);
  std::vector<std::vector<PerN>> res(methods.size(), std::vector<PerN>(fmt::kNMax + 1));
  std::atomic<int> done{0};
  const auto t1 = std::chrono::steady_clock::now();
  parallel_for(ns, threads, [&](int n) {
    const std::vector<double> ideal = brdf::ideal_at_codes(n);
    for (size_t m = 0; m < methods.size(); ++m) {
      const brdf::methods::MethodAtN at = methods[m].at(n);
      PerN& r = res[m][n];
      r.dbl = brdf::approximation_errors(at.value, n);
      r.fx = brdf::code_errors(ideal, at.fixed, at.value);
      r.bound_lsb = at.bound_lsb;
    }
    const int d = ++done;
    if (d % 100 == 0 || d == static_cast<int>(ns.size()))
      std::fprintf(stderr, "%s: %d of %zu n, %zu methods, every cos code, %.1f s\n", kTool, d,
                   ns.size(), methods.size(), seconds_since(t1));
  });

  std::vector<Summary> sums(methods.size());
  bool ok = true;
  for (size_t m = 0; m < methods.size(); ++m) {
    Summary& s = sums[m];
    for (const int n : ns) {
      const PerN& r = res[m][n];
      if (n <= kSplitN)
        s.rel_double_lo.take(r.dbl.worst_rel, n), s.rel_fixed_lo.take(r.fx.errors.worst_rel, n);
      s.rel_double.take(r.dbl.worst_rel, n);
      s.abs_double.take(r.dbl.worst_abs, n);
      s.rel_fixed.take(r.fx.errors.worst_rel, n);
      s.abs_fixed.take(r.fx.errors.worst_abs, n);
      s.dev.take(r.fx.max_dev_lsb, n);
      s.dev_over_bound.take(r.fx.max_dev_lsb / r.bound_lsb, n);
      if (r.fx.max_dev_lsb > r.bound_lsb) {
        ok = false;
        std::fprintf(stderr,
                     "%s: %s at n=%d: the fixed point lies %.3f LSB from the double at cos code "
                     "%d, beyond its bound %.3f LSB\n",
                     kTool, methods[m].id.c_str(), n, r.fx.max_dev_lsb, r.fx.max_dev_code,
                     r.bound_lsb);
      }
      if (!r.fx.monotonic && s.monotonic_fixed) {
        ok = false;
        s.first_non_monotonic_n = n;
        std::fprintf(stderr, "%s: %s at n=%d: the fixed point falls from cos code %d to the next\n",
                     kTool, methods[m].id.c_str(), n, r.fx.first_drop);
      }
      s.monotonic_fixed = s.monotonic_fixed && r.fx.monotonic;
      s.monotonic_double = s.monotonic_double && r.fx.reference_monotonic;
    }
    s.bound_at_worst_dev = res[m][s.dev.n].bound_lsb;
  }

  // The table.
  const std::string lo = every_n ? "n ≤ 512" : "listed n ≤ 512";
  const std::string all = every_n ? "n ≤ 1000" : "listed n";
  std::ostringstream md;
  md << "| method | double: rel, " << lo << " | rel, " << all << " | abs | fixed: rel, " << lo
     << " | rel, " << all << " | abs | monotonic | max fixed − double (bound), LSB |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (size_t m = 0; m < methods.size(); ++m) {
    const Summary& s = sums[m];
    char dev[64];
    std::snprintf(dev, sizeof dev, "%.2f (%.2f)", s.dev.value, s.bound_at_worst_dev);
    md << "| " << methods[m].name << " | " << percent(s.rel_double_lo) << " | "
       << percent(s.rel_double) << " | " << plain(s.abs_double) << " | " << percent(s.rel_fixed_lo)
       << " | " << percent(s.rel_fixed) << " | " << plain(s.abs_fixed) << " | "
       << (s.monotonic_fixed ? "yes" : "NO") << (s.monotonic_double ? "" : " (double: no)") << " | "
       << dev << " |\n";
  }
  md << "\n(n) is where the worst lies. rel: worst relative error where cos^n ≥ 0.56; abs: worst "
        "absolute error over cos in [0, 1]; fixed: every cos code 0 .. 1.0 (UQ1.16).\n";
  std::printf("%s", md.str().c_str());
  std::fflush(stdout);

  if (!out_dir.empty()) {
    std::ostringstream table, per_n, sq;
    table << "id,name,rel_double_n512,rel_double_n1000,abs_double,rel_fixed_n512,rel_fixed_n1000,"
             "abs_fixed,monotonic_fixed,monotonic_double,max_dev_lsb,bound_lsb,hardware\n";
    for (size_t m = 0; m < methods.size(); ++m) {
      const Summary& s = sums[m];
      table << methods[m].id << "," << quoted(methods[m].name) << ","
            << csv_number(s.rel_double_lo.value) << "," << csv_number(s.rel_double.value) << ","
            << csv_number(s.abs_double.value) << "," << csv_number(s.rel_fixed_lo.value) << ","
            << csv_number(s.rel_fixed.value) << "," << csv_number(s.abs_fixed.value) << ","
            << (s.monotonic_fixed ? 1 : 0) << "," << (s.monotonic_double ? 1 : 0) << ","
            << csv_number(s.dev.value) << "," << csv_number(s.bound_at_worst_dev) << ","
            << quoted(methods[m].hardware) << "\n";
    }
    per_n << "n";
    for (const auto& m : methods) per_n << "," << m.id << "_rel_fixed," << m.id << "_abs_fixed";
    per_n << "\n";
    sq << "n";
    for (int k = 0; k <= brdf::kMaxSquarings; ++k)
      for (const char* c :
           {"j", "word", "a", "rel_double", "abs_double", "rel_fixed", "abs_fixed", "max_dev_lsb"})
        sq << "," << c << "_k" << k;
    sq << "\n";
    for (const int n : ns) {
      per_n << n;
      for (size_t m = 0; m < methods.size(); ++m) {
        const PerN& r = res[m][n];
        per_n << "," << csv_number(r.fx.errors.worst_rel, kPerNDigits) << ","
              << csv_number(r.fx.errors.worst_abs, kPerNDigits);
      }
      per_n << "\n";
      sq << n;
      for (int k = 0; k <= brdf::kMaxSquarings; ++k) {
        const brdf::SquaringsFit& fit = plans[k].per_n[n];
        const PerN& r = res[k][n];  // the first methods are the squarings, k = 0..3
        char word[16];
        std::snprintf(word, sizeof word, "0x%07x", brdf::squarings_word(k, fit));
        // a in full: with the word it pins down the plan.
        sq << "," << fit.j << "," << word << "," << csv_number(fit.a, 17) << ","
           << csv_number(r.dbl.worst_rel, kPerNDigits) << ","
           << csv_number(r.dbl.worst_abs, kPerNDigits) << ","
           << csv_number(r.fx.errors.worst_rel, kPerNDigits) << ","
           << csv_number(r.fx.errors.worst_abs, kPerNDigits) << ","
           << csv_number(r.fx.max_dev_lsb, kPerNDigits);
      }
      sq << "\n";
    }
    const std::vector<std::pair<std::string, std::string>> files = {
        {"methods.csv", table.str()},
        {"methods_per_n.csv", per_n.str()},
        {"squarings.csv", sq.str()},
        {"accuracy_table.md", md.str()}};
    if (const std::string why = brdf::sweep::write_outputs(out_dir, files); !why.empty())
      return fail(2, why);
    for (const auto& f : files)
      std::fprintf(stderr, "%s: wrote %s/%s\n", kTool, out_dir.c_str(), f.first.c_str());
    if (!no_png) {
      for (const char* name : {"squarings", "methods"}) {
        const std::string why =
            brdf::sweep::plot_png(gnuplot, std::string(BRDF_PLOT_DIR) + "/" + name + ".gp", out_dir,
                                  std::string(name) + ".png");
        if (!why.empty()) return fail(2, why);
        std::fprintf(stderr, "%s: wrote %s/%s.png\n", kTool, out_dir.c_str(), name);
      }
    }
  }
  return ok ? 0 : 1;
}
