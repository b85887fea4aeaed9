#include "methods_sweep.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <utility>

#include "brdf/error_sweep.h"
#include "brdf/format.h"
#include "brdf/methods.h"
#include "brdf/parallel.h"
#include "brdf/squarings.h"
#include "brdf/stopwatch.h"
#include "brdf/worst.h"
#include "plot.h"

namespace brdf::sweep {

namespace {

constexpr int kSplitN = 512;  // the paper's range ends here
constexpr int kPerNDigits = 6;

struct PerN {
  ErrorFigures dbl;
  CodeFigures fx;
  double bound_lsb = 0.0;
};

struct Summary {
  Worst rel_double_lo, rel_double, abs_double, rel_fixed_lo, rel_fixed, abs_fixed;
  Worst dev, dev_over_bound;
  bool monotonic_fixed = true, monotonic_double = true;
  int first_non_monotonic_n = 0;
  double bound_at_worst_dev = 0.0;
};

// What the sweep found, indexed [method][n].
struct Sweep {
  std::vector<SquaringsPlan> plans;
  std::vector<methods::Method> methods;
  std::vector<std::vector<PerN>> res;
  std::vector<Summary> sums;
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

// The fits of every (n, j), then the plan of every k.
std::vector<SquaringsPlan> fit_plans(const MethodsOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  SquaringsFits fits(fmt::kNMax + 1);
  parallel_for(o.ns, o.threads, [&](int n) {
    for (int j = 0; j <= kMaxSquarings; ++j) fits[n][j] = fit_squarings(n, j);
  });
  std::vector<SquaringsPlan> plans;
  for (int k = 0; k <= kMaxSquarings; ++k) plans.push_back(plan_squarings(k, fits));
  std::fprintf(stderr, "%s: fitted a for %zu n x %d j in %.1f s\n", o.tool.c_str(), o.ns.size(),
               kMaxSquarings + 1, brdf::seconds_since(t0));
  return plans;
}

void measure(const MethodsOptions& o, Sweep& s) {
  s.res.assign(s.methods.size(), std::vector<PerN>(fmt::kNMax + 1));
  std::atomic<int> done{0};
  const auto t1 = std::chrono::steady_clock::now();
  parallel_for(o.ns, o.threads, [&](int n) {
    const std::vector<double> ideal = ideal_at_codes(n);
    const ErrorSweep sweep(n);
    for (size_t m = 0; m < s.methods.size(); ++m) {
      const methods::MethodAtN at = s.methods[m].at(n);
      PerN& r = s.res[m][n];
      r.dbl = sweep.errors(at.value);
      r.fx = code_errors(ideal, at.fixed, at.value);
      r.bound_lsb = at.bound_lsb;
    }
    const int d = ++done;
    if (d % 100 == 0 || d == static_cast<int>(o.ns.size()))
      std::fprintf(stderr, "%s: %d of %zu n, %zu methods, every cos code, %.1f s\n", o.tool.c_str(),
                   d, o.ns.size(), s.methods.size(), brdf::seconds_since(t1));
  });
}

// One method's summary over the n; false when it breaks its bound or
// monotonicity (said on stderr).
bool summarize(const MethodsOptions& o, const methods::Method& method, const std::vector<PerN>& res,
               Summary& s) {
  bool ok = true;
  for (const int n : o.ns) {
    const PerN& r = res[n];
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
                   o.tool.c_str(), method.id.c_str(), n, r.fx.max_dev_lsb, r.fx.max_dev_code,
                   r.bound_lsb);
    }
    if (!r.fx.monotonic && s.monotonic_fixed) {
      ok = false;
      s.first_non_monotonic_n = n;
      std::fprintf(stderr, "%s: %s at n=%d: the fixed point falls from cos code %d to the next\n",
                   o.tool.c_str(), method.id.c_str(), n, r.fx.first_drop);
    }
    s.monotonic_fixed = s.monotonic_fixed && r.fx.monotonic;
    s.monotonic_double = s.monotonic_double && r.fx.reference_monotonic;
  }
  s.bound_at_worst_dev = res[s.dev.n].bound_lsb;
  return ok;
}

std::string markdown_table(const Sweep& s, bool every_n) {
  const std::string lo = every_n ? "n ≤ 512" : "listed n ≤ 512";
  const std::string all = every_n ? "n ≤ 1000" : "listed n";
  std::ostringstream md;
  md << "| method | double: rel, " << lo << " | rel, " << all << " | abs | fixed: rel, " << lo
     << " | rel, " << all << " | abs | monotonic | max fixed − double (bound), LSB |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (size_t m = 0; m < s.methods.size(); ++m) {
    const Summary& u = s.sums[m];
    char dev[64];
    std::snprintf(dev, sizeof dev, "%.2f (%.2f)", u.dev.value, u.bound_at_worst_dev);
    md << "| " << s.methods[m].name << " | " << percent(u.rel_double_lo) << " | "
       << percent(u.rel_double) << " | " << plain(u.abs_double) << " | " << percent(u.rel_fixed_lo)
       << " | " << percent(u.rel_fixed) << " | " << plain(u.abs_fixed) << " | "
       << (u.monotonic_fixed ? "yes" : "NO") << (u.monotonic_double ? "" : " (double: no)") << " | "
       << dev << " |\n";
  }
  md << "\n(n) is where the worst lies. rel: worst relative error where cos^n ≥ 0.56; abs: worst "
        "absolute error over cos in [0, 1]; fixed: every cos code 0 .. 1.0 (UQ1.16).\n";
  return md.str();
}

std::string table_csv(const Sweep& s) {
  std::ostringstream table;
  table << "id,name,rel_double_n512,rel_double_n1000,abs_double,rel_fixed_n512,rel_fixed_n1000,"
           "abs_fixed,monotonic_fixed,monotonic_double,max_dev_lsb,bound_lsb,hardware\n";
  for (size_t m = 0; m < s.methods.size(); ++m) {
    const Summary& u = s.sums[m];
    table << s.methods[m].id << "," << quoted(s.methods[m].name) << ","
          << csv_number(u.rel_double_lo.value) << "," << csv_number(u.rel_double.value) << ","
          << csv_number(u.abs_double.value) << "," << csv_number(u.rel_fixed_lo.value) << ","
          << csv_number(u.rel_fixed.value) << "," << csv_number(u.abs_fixed.value) << ","
          << (u.monotonic_fixed ? 1 : 0) << "," << (u.monotonic_double ? 1 : 0) << ","
          << csv_number(u.dev.value) << "," << csv_number(u.bound_at_worst_dev) << ","
          << quoted(s.methods[m].hardware) << "\n";
  }
  return table.str();
}

std::string per_n_csv(const MethodsOptions& o, const Sweep& s) {
  std::ostringstream per_n;
  per_n << "n";
  for (const auto& m : s.methods) per_n << "," << m.id << "_rel_fixed," << m.id << "_abs_fixed";
  per_n << "\n";
  for (const int n : o.ns) {
    per_n << n;
    for (size_t m = 0; m < s.methods.size(); ++m) {
      const PerN& r = s.res[m][n];
      per_n << "," << csv_number(r.fx.errors.worst_rel, kPerNDigits) << ","
            << csv_number(r.fx.errors.worst_abs, kPerNDigits);
    }
    per_n << "\n";
  }
  return per_n.str();
}

std::string squarings_csv(const MethodsOptions& o, const Sweep& s) {
  std::ostringstream sq;
  sq << "n";
  for (int k = 0; k <= kMaxSquarings; ++k)
    for (const char* c :
         {"j", "word", "a", "rel_double", "abs_double", "rel_fixed", "abs_fixed", "max_dev_lsb"})
      sq << "," << c << "_k" << k;
  sq << "\n";
  for (const int n : o.ns) {
    sq << n;
    for (int k = 0; k <= kMaxSquarings; ++k) {
      const SquaringsFit& fit = s.plans[k].per_n[n];
      const PerN& r = s.res[k][n];  // the first methods are the squarings, k = 0..3
      char word[16];
      std::snprintf(word, sizeof word, "0x%07x", squarings_word(k, fit));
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
  return sq.str();
}

}  // namespace

int run_methods(const MethodsOptions& o) {
  const bool every_n = static_cast<int>(o.ns.size()) == fmt::kNMax - fmt::kNMin + 1;
  Sweep s;
  s.plans = fit_plans(o);
  s.methods = methods::comparison_methods(s.plans);
  measure(o, s);
  s.sums.resize(s.methods.size());
  bool ok = true;
  for (size_t m = 0; m < s.methods.size(); ++m)
    ok = summarize(o, s.methods[m], s.res[m], s.sums[m]) && ok;

  const std::string md = markdown_table(s, every_n);
  std::printf("%s", md.c_str());
  std::fflush(stdout);
  if (o.out_dir.empty()) return ok ? 0 : 1;

  std::vector<std::pair<std::string, std::string>> plots;
  if (o.png)
    for (const char* name : {"squarings", "methods"})
      plots.emplace_back(o.plot_dir + "/" + name + ".gp", std::string(name) + ".png");
  const std::string why = write_outputs_and_plots(o.tool, stderr, o.out_dir,
                                                  {{"methods.csv", table_csv(s)},
                                                   {"methods_per_n.csv", per_n_csv(o, s)},
                                                   {"squarings.csv", squarings_csv(o, s)},
                                                   {"accuracy_table.md", md}},
                                                  o.gnuplot, plots);
  if (!why.empty()) {
    std::fprintf(stderr, "%s: %s\n", o.tool.c_str(), why.c_str());
    return 2;
  }
  return ok ? 0 : 1;
}

}  // namespace brdf::sweep
