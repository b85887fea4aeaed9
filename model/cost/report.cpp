#include "report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "brdf/pow_unit.h"
#include "brdf/prom_image.h"
#include "brdf/seg_unit.h"
#include "config.h"
#include "pareto.h"
#include "plot.h"
#include "precision.h"
#include "results.h"

namespace brdf::cost {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kGoalRel = 0.005;  // the second goal: 0.5 % for every n <= 1000
constexpr int kGoalExtraCycles = 1;
// Worst errors within 1 % of each other tie on the Pareto front.
constexpr double kFrontTolerance = 0.01;
// Every design swept takes a new input and gives a result on every clock:
// the block, the pow unit and the segmented quadratic are pipelined without a stall (the RTL stage
// feeds them every code back to back), the stream wrapper moves one
// transfer a clock while the sink is ready (docs/stream.md). So results per
// second = Fmax.
constexpr double kResultsPerClock = 1.0;
// The costs the fronts are taken against: latency in ns, logic cells, and
// throughput, of which more is better (the front takes it negated).
enum Cost { kLatencyCost, kAreaCost, kThroughputCost, kCosts };
// Their names in file and column names: pareto_rel_ns, front_abs_mps_up5k.csv.
const char* cost_name(int c) { return c == kLatencyCost ? "ns" : c == kAreaCost ? "lc" : "mps"; }
const std::array<double, 3> kStepLimits{0.01, 0.005, 0.001};
const std::array<int, 5> kPlotFracs{12, 14, 16, 18, 20};

struct Row {
  std::string id;         // the configuration's, or the method's
  std::string method_id;  // the golden method it is, if any
  std::string name, hardware;
  bool is_config = false;
  HwConfig cfg;
  int k = -1;  // -1: not the quadratic
  std::optional<RangeAccuracy> acc;
  std::string acc_source;  // "RTL = golden", "RTL", "golden"
  std::optional<int> latency;
  std::array<std::optional<PnrFigures>, 2> pnr;  // by devices() index
  std::array<std::string, 2> no_fit;             // e.g. "9 of 8 ICESTORM_DSP"
  std::array<double, 2> pnr_seconds{};
  std::array<std::vector<SeedRun>, 2> runs;  // each seed's Fmax
  std::array<int, 2> best_seed{};
  std::optional<double> fixed_ns, double_ns;
  std::optional<double> vl_cycles, vl_golden;
  // Pareto fronts the row is on: {rel, abs} x Cost, device ids.
  std::array<std::array<std::string, kCosts>, 2> fronts;

  // A configuration that competes on accuracy and cost: the fronts, the
  // plots and the goals take these; the stream rows have a table of their own.
  bool is_block() const { return is_config && cfg.design == Design::kBlock; }
  bool is_pow() const { return is_config && cfg.design == Design::kPow; }
  bool is_seg() const { return is_config && cfg.design == Design::kSeg; }
  bool competes() const { return is_block() || is_pow() || is_seg(); }
  std::optional<double> latency_ns(size_t d) const {
    if (!latency || !pnr[d]) return std::nullopt;
    return *latency * 1000.0 / pnr[d]->fmax_mhz;
  }
  std::optional<double> error(int which) const {
    if (!acc) return std::nullopt;
    return which == 0 ? acc->rel_1000.value : acc->abs.value;
  }
  // Millions of results per second.
  std::optional<double> throughput_mps(size_t d) const {
    if (!pnr[d]) return std::nullopt;
    return pnr[d]->fmax_mhz * kResultsPerClock;
  }
  // Cost c, the less the better.
  std::optional<double> cost(int which, size_t d) const {
    if (which == kLatencyCost) return latency_ns(d);
    if (!pnr[d]) return std::nullopt;
    if (which == kThroughputCost) return -*throughput_mps(d);
    return static_cast<double>(pnr[d]->lc);
  }
};

std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g %%", 100 * v);
  return b;
}
std::string num(double v, const char* f = "%.4g") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
template <typename T, typename F>
std::string opt(const std::optional<T>& v, F f) {
  return v ? f(*v) : "—";
}
std::string csv_opt(const std::optional<double>& v) { return v ? sweep::csv_number(*v) : ""; }
std::string csv_int(const std::optional<int>& v) { return v ? std::to_string(*v) : ""; }

// "1,2,3" (sep ","), "1, 2, 3".
std::string seed_list(const std::vector<int>& seeds, const char* sep) {
  std::string s;
  for (const int x : seeds) s += (s.empty() ? "" : sep) + std::to_string(x);
  return s;
}

// "seed 1", "the best of seeds 1, 2, 3" (of nextpnr), "—" when none ran.
std::string seeds_text(const std::vector<int>& seeds) {
  if (seeds.empty()) return "—";
  if (seeds.size() == 1) return "seed " + std::to_string(seeds[0]);
  return "the best of seeds " + seed_list(seeds, ", ");
}

std::string at_n(const Worst& w) { return pct(w.value) + " (" + std::to_string(w.n) + ")"; }

bool every_n(const RangeAccuracy& r) {
  return static_cast<int>(r.ns.size()) == fmt::kNMax - fmt::kNMin + 1;
}

std::string n_set(const std::vector<int>& ns) {
  std::string s;
  for (const int n : ns) s += (s.empty() ? "" : ", ") + std::to_string(n);
  return s;
}

bool same_figures(const RangeAccuracy& a, const RangeAccuracy& b, std::string& what) {
  const auto eq = [&](const Worst& x, const Worst& y, const char* name) {
    if (x.value == y.value && x.n == y.n) return true;
    what = std::string(name) + ": RTL " + sweep::csv_number(x.value, 17) +
           " (n = " + std::to_string(x.n) + "), golden " + sweep::csv_number(y.value, 17) +
           " (n = " + std::to_string(y.n) + ")";
    return false;
  };
  if (!eq(a.rel_512, b.rel_512, "rel_512") || !eq(a.rel_1000, b.rel_1000, "rel_1000") ||
      !eq(a.abs, b.abs, "abs") || !eq(a.rel_rounded_512, b.rel_rounded_512, "rel_rounded_512") ||
      !eq(a.rel_rounded_1000, b.rel_rounded_1000, "rel_rounded_1000"))
    return false;
  if (a.monotonic != b.monotonic) {
    what = "monotonic: RTL " + std::string(a.monotonic ? "yes" : "no") + ", golden " +
           (b.monotonic ? "yes" : "no");
    return false;
  }
  return true;
}

// Google Benchmark's JSON: ns per item of each benchmark.
std::map<std::string, double> bench_ns(const json& j, const std::string& file) {
  std::map<std::string, double> ns;
  for (const json& b : array_at(j, "benchmarks", file)) {
    const std::string where = file + ": benchmarks[" + b.value("name", "?") + "]";
    const std::string name = string_at(b, "name", where);
    if (b.value("run_type", "iteration") != "iteration") continue;
    const double ips = number_at(b, "items_per_second", where);
    if (!(ips > 0)) throw InputError(where + ".items_per_second: expected a rate above 0");
    ns[name] = 1e9 / ips;
  }
  return ns;
}

void mark_fronts(std::vector<Row>& rows) {
  for (int e = 0; e < 2; ++e)
    for (int c = 0; c < kCosts; ++c)
      for (size_t d = 0; d < devices().size(); ++d) {
        std::vector<Row*> taken;
        std::vector<std::pair<double, double>> points;
        for (Row& r : rows)
          if (r.competes() && r.error(e) && r.cost(c, d))
            taken.push_back(&r), points.emplace_back(*r.cost(c, d), *r.error(e));
        const std::vector<bool> front = pareto_front(points, kFrontTolerance);
        for (size_t i = 0; i < taken.size(); ++i)
          if (front[i]) {
            std::string& f = taken[i]->fronts[e][c];
            f += (f.empty() ? "" : " ") + devices()[d].id;
          }
      }
}

bool on_front(const Row& r, int e, int c, size_t d) {
  return r.fronts[e][c].find(devices()[d].id) != std::string::npos;
}

// A gnuplot range for the values of one axis: autoscaled, unless every
// value is one (autoscaling would warn of an empty range), then 10 % each
// side of it, which a logarithmic axis takes too.
std::string plot_range(const std::vector<double>& values) {
  if (values.empty()) return "[1:10]";  // nothing is plotted on it
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (*lo != *hi) return "[*:*]";
  return "[" + sweep::csv_number(*lo * 0.9) + ":" + sweep::csv_number(*lo * 1.1) + "]";
}

// plot_vars.gp, which model/cost/plots/common.gp loads: the data files that
// hold points (every other file has one row of NaN), the ranges of the
// Pareto plots' axes, and the cos fraction bits of the RTL's steps.
std::string plot_vars(const std::vector<Row>& rows, const std::vector<std::string>& series,
                      const std::vector<int>& rtl_fracs) {
  // The values the Pareto plots show: every point of both devices.
  std::vector<double> ns, lc, mps, rel, abs;
  for (size_t d = 0; d < devices().size(); ++d)
    for (const Row& r : rows) {
      if (!r.competes() || !r.acc || !r.pnr[d] || !r.latency) continue;
      ns.push_back(*r.latency_ns(d));
      lc.push_back(static_cast<double>(r.pnr[d]->lc));
      mps.push_back(*r.throughput_mps(d));
      rel.push_back(r.acc->rel_1000.value);
      abs.push_back(r.acc->abs.value);
    }
  std::ostringstream v;
  v << "# Written by brdf-cost report with the data files of this folder.\nseries = \" ";
  for (const std::string& f : series) v << f << " ";
  v << "\"\nrtl_fracs = \" ";
  for (const int f : rtl_fracs) v << f << " ";
  v << "\"\nxrange_ns = \"" << plot_range(ns) << "\"\nxrange_lc = \"" << plot_range(lc)
    << "\"\nxrange_mps = \"" << plot_range(mps) << "\"\nyrange_rel = \"" << plot_range(rel) << "\"\nyrange_abs = \"" << plot_range(abs)
    << "\"\n";
  return v.str();
}

// The front of error e against cost c on device d as gnuplot reads it:
// x (the cost; the throughput itself, not negated), y (the error) and the
// point's label, cheapest first; one point off the axes when it is empty
// (gnuplot refuses a file without data, and the plots leave it out): any
// false then.
std::string front_file(const std::vector<Row>& rows, int e, int c, size_t d, bool& any) {
  std::vector<std::pair<std::pair<double, double>, std::string>> front;
  for (const Row& r : rows)
    if (r.competes() && on_front(r, e, c, d))
      front.push_back({{*r.cost(c, d), *r.error(e)},
                       r.id + (c == kAreaCost && devices()[d].dsp
                                   ? " (" + std::to_string(r.pnr[d]->dsp) + " DSP)"
                                   : "")});
  std::sort(front.begin(), front.end());
  std::ostringstream f;
  f << "x,y,label\n";
  for (const auto& [p, label] : front)
    f << sweep::csv_number(c == kThroughputCost ? -p.first : p.first) << ","
      << sweep::csv_number(p.second) << ",\"" << label << "\"\n";
  if (front.empty()) f << "NaN,NaN,\"\"\n";
  any = !front.empty();
  return f.str();
}

// The files gnuplot reads, into dir.
std::vector<std::pair<std::string, std::string>> plot_data(const std::vector<Row>& rows,
                                                           const std::string& precision_csv) {
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> series;  // the files with points
  std::vector<int> rtl_fracs;
  for (size_t d = 0; d < devices().size(); ++d) {
    const std::string dev = devices()[d].id;
    // The block's rows, the pow unit's and the segmented quadratic's, in
    // files of their own: their own colours in the plots.
    for (const Design family : {Design::kBlock, Design::kPow, Design::kSeg}) {
      std::ostringstream pts;
      pts << "id,latency_ns,lc,dsp,throughput_mps,rel,abs,label\n";
      bool any = false;
      for (const Row& r : rows) {
        if (!r.competes() || r.cfg.design != family || !r.acc || !r.pnr[d] || !r.latency) continue;
        const std::string label =
            r.id + (devices()[d].dsp ? " (" + std::to_string(r.pnr[d]->dsp) + " DSP)" : "");
        pts << r.id << "," << sweep::csv_number(*r.latency_ns(d)) << "," << r.pnr[d]->lc << ","
            << r.pnr[d]->dsp << "," << sweep::csv_number(*r.throughput_mps(d)) << ","
            << sweep::csv_number(r.acc->rel_1000.value) << ","
            << sweep::csv_number(r.acc->abs.value) << ",\"" << label << "\"\n";
        any = true;
      }
      // gnuplot refuses a file without data: one point off the axes (and
      // the plots leave it out).
      if (!any) pts << "none,NaN,NaN,0,NaN,NaN,NaN,\"\"\n";
      const std::string prefix =
          family == Design::kBlock ? "points_" : "points_" + std::string(design_name(family)) + "_";
      files.emplace_back(prefix + dev + ".csv", pts.str());
      if (any) series.push_back(files.back().first);
    }
    for (int e = 0; e < 2; ++e)
      for (int c = 0; c < kCosts; ++c) {
        bool any = false;
        files.emplace_back(std::string("front_") + (e == 0 ? "rel" : "abs") + "_" + cost_name(c) +
                               "_" + dev + ".csv",
                           front_file(rows, e, c, d, any));
        if (any) series.push_back(files.back().first);
      }
  }
  // The steps the RTL's own outputs show, per configuration with k = 0.
  std::ostringstream steps;
  steps << "id,cos_frac,n,step\n";
  bool any = false;
  for (const Row& r : rows)
    if (r.is_block() && r.k == 0 && r.acc && r.cfg.a_frac == fmt::kAFracDefault)
      for (const auto& [n, s] : r.acc->max_step) {
        steps << r.id << "," << r.cfg.cos_frac << "," << n << "," << sweep::csv_number(s) << "\n",
            any = true;
        if (std::find(rtl_fracs.begin(), rtl_fracs.end(), r.cfg.cos_frac) == rtl_fracs.end())
          rtl_fracs.push_back(r.cfg.cos_frac);
      }
  if (!any) steps << "none,0,NaN,NaN\n";
  files.emplace_back("rtl_steps.csv", steps.str());
  files.emplace_back("precision.csv", precision_csv);
  std::sort(rtl_fracs.begin(), rtl_fracs.end());
  files.emplace_back("plot_vars.gp", plot_vars(rows, series, rtl_fracs));
  return files;
}

std::string precision_csv() {
  std::ostringstream s;
  s << "n";
  for (const double x : kStepLimits) {
    const std::string p = num(100 * x, "%g");
    s << ",bits_step_" << p << "pct_analytic,bits_step_" << p << "pct_exact,bits_rounding_" << p
      << "pct_exact";
  }
  for (const int f : kPlotFracs) s << ",step_f" << f << "_exact";
  s << ",step_f16_analytic\n";
  for (int n = 2; n <= fmt::kNMax; ++n) {
    s << n;
    for (const double x : kStepLimits)
      s << "," << analytic_bits(n, x) << "," << bits_needed(n, x, exact_step) << ","
        << bits_needed(n, x, rounding_error);
    for (const int f : kPlotFracs) {
      const double st = exact_step(n, f);
      s << "," << (std::isfinite(st) ? sweep::csv_number(st) : "NaN");
    }
    s << "," << sweep::csv_number(analytic_step(n, 16)) << "\n";
  }
  return s.str();
}

// "18 of 8 ICESTORM_DSP" as "18 of 8 DSP".
std::string short_resource(std::string s) {
  const std::string prefix = "ICESTORM_";
  if (const size_t at = s.find(prefix); at != std::string::npos) s.erase(at, prefix.size());
  return s;
}

// The parameters a row sets beyond the widths: "pipeline 2, OutReg 1", or "".
std::string parameters_text(const HwConfig& c) {
  std::string s;
  if (c.pipeline != 0) s = "pipeline " + std::to_string(c.pipeline);
  if (c.out_reg) s += (s.empty() ? "" : ", ") + std::string("OutReg 1");
  return s;
}

std::string config_label(const HwConfig& c) {
  if (c.design == Design::kPow) {
    const pow::PowConfig* p = pow::find_pow_config(c.pow_id);
    if (!p) return "pow " + c.pow_id;
    return "pow " + c.pow_id + ": degree " + std::to_string(p->degree) + ", " +
           std::to_string(1 << p->log2_index) + " + " + std::to_string(1 << p->exp2_index) +
           " segments";
  }
  if (c.design == Design::kSeg)
    return "seg: " + std::to_string(seg::kSegments) + " segments, " + std::to_string(seg::kSets) +
           " sets of n";
  const std::string params = parameters_text(c);
  return "SQ1." + std::to_string(c.cos_frac) + " / UQ" + std::to_string(c.a_word - c.a_frac) + "." +
         std::to_string(c.a_frac) + " / " + std::to_string(c.out_bits()) +
         (params.empty() ? "" : ", " + params);
}

// The configurations file, parsed.
std::vector<HwConfig> read_configs(const ReportOptions& o) {
  std::ifstream cin(o.configs);
  if (!cin) throw InputError(o.configs + ": cannot read the configurations");
  std::ostringstream ctext;
  ctext << cin.rdbuf();
  std::string why;
  std::vector<HwConfig> configs = parse_configs(ctext.str(), o.configs, why);
  if (!why.empty()) throw InputError(why);
  return configs;
}

// The golden methods, from software.json.
std::vector<Row> read_methods(const ReportOptions& o) {
  const std::string sw_file = o.work + "/software.json";
  const json sw = read_json_file(sw_file);
  std::vector<Row> methods;
  for (const json& m : array_at(sw, "rows", sw_file)) {
    Row r;
    const std::string where = sw_file + ": rows[" + std::to_string(methods.size()) + "]";
    r.id = r.method_id = string_at(m, "id", where);
    r.name = string_at(m, "name", where);
    r.hardware = string_at(m, "hardware", where);
    r.k = integer_at(m, "k", where);
    r.acc = range_from_json(object_at(m, "accuracy", where), where + ".accuracy");
    r.acc_source = "golden";
    if (r.k >= 0) {
      r.cfg.k = r.k;
      r.latency = r.cfg.latency();
    }
    methods.push_back(std::move(r));
  }
  if (methods.empty()) throw InputError(sw_file + ": rows: expected the methods");
  return methods;
}

// The software timings of bench.json, if it exists: each method's, and
// std::pow's for reference.
struct Bench {
  std::string note;
  std::optional<double> ref_pow;
};

Bench read_bench(const ReportOptions& o, std::vector<Row>& methods) {
  std::map<std::string, double> ns;
  Bench out;
  const std::string bench_file = o.work + "/bench.json";
  if (fs::exists(bench_file)) {
    const json b = read_json_file(bench_file);
    ns = bench_ns(b, bench_file);
    if (b.contains("context") && b["context"].is_object()) {
      const json& c = b["context"];
      out.note = "Google Benchmark on " + std::to_string(c.value("num_cpus", 0)) + " CPUs at " +
                 std::to_string(c.value("mhz_per_cpu", 0)) + " MHz";
    }
  }
  const auto bench = [&](const std::string& name) -> std::optional<double> {
    const auto it = ns.find(name);
    if (it == ns.end()) return std::nullopt;
    return it->second;
  };
  out.ref_pow = bench("reference/std_pow");
  for (Row& m : methods) m.fixed_ns = bench("fixed/" + m.id), m.double_ns = bench("double/" + m.id);
  return out;
}

// A hardware configuration's row, merged with the method it is (marked in
// `merged`).
Row config_row(const HwConfig& c, const std::vector<Row>& methods, std::vector<bool>& merged) {
  Row r;
  r.id = c.id;
  r.cfg = c;
  r.k = c.k;
  r.is_config = true;
  r.latency = c.latency();
  if (c.design == Design::kPow) {
    // The rival: no golden method row of its own (its figures are the RTL's).
    r.k = -1;
    r.method_id = "exp2_log2_" + c.pow_id;
    r.name = "exp2(n log2 t) unit " + c.pow_id;
    r.hardware = "log2 and exp2 tables with interpolation, a multiplier by n (rtl/brdf_pow.v)";
    return r;
  }
  if (c.design == Design::kSeg) {
    // A third family: its figures are the RTL's, checked against seg_unit.
    r.k = -1;
    r.method_id = "seg_unit";
    r.name = "segmented quadratic in n (1 - cos)";
    r.hardware = "a PROM of quadratics per segment and set of n, two multipliers (rtl/brdf_seg.v)";
    return r;
  }
  r.name = c.k == 0 ? "quadratic"
                    : "quadratic + " + std::to_string(c.k) + " squaring" + (c.k > 1 ? "s" : "");
  if (c.default_widths())
    for (size_t m = 0; m < methods.size(); ++m)
      if (methods[m].id == quadratic_method_id(c.k)) {
        merged[m] = true;
        r.method_id = methods[m].id;
        r.name = methods[m].name;
        r.hardware = methods[m].hardware;
        r.acc = methods[m].acc;
        r.acc_source = "golden";
        r.fixed_ns = methods[m].fixed_ns;
        r.double_ns = methods[m].double_ns;
      }
  return r;
}

// A stream row: the figures of its block row (the wrapper passes the
// block's results bit for bit, in the block's latency when it is empty,
// one edge more with OutReg = 1), and place and route of its own.
Row stream_row(const HwConfig& c, const Row& block) {
  Row r = block;
  r.id = c.id;
  r.cfg = c;
  r.latency = c.latency();
  r.name = block.name + " in brdf_stream";
  r.pnr = {};
  r.no_fit = {};
  r.pnr_seconds = {};
  r.runs = {};
  r.best_seed = {};
  r.vl_cycles.reset();
  r.vl_golden.reset();
  r.fixed_ns.reset();
  r.double_ns.reset();
  if (r.acc) r.acc_source = block.acc_source + " (" + block.id + ")";
  return r;
}

// The RTL stage's figures of a configuration, if it ran; an error message
// if they differ from the golden model's, else "".
std::string add_rtl_figures(Row& r, const HwConfig& c, const ReportOptions& o) {
  const std::string rtl_file = o.work + "/rtl/" + c.id + ".json";
  if (!fs::exists(rtl_file)) return "";
  const json j = read_json_file(rtl_file);
  const HwConfig got = config_from_json(object_at(j, "config", rtl_file), rtl_file + ": config");
  if (!got.same_design(c))
    throw InputError(rtl_file + ": config: expected " + c.id + " as " + o.configs +
                     " defines it; rebuild brdf-cost-rtl-" + c.id);
  const int lat = integer_at(j, "latency_cycles", rtl_file);
  if (lat != c.latency())
    throw InputError(rtl_file + ": latency_cycles: expected " + std::to_string(c.latency()) +
                     ", got " + std::to_string(lat));
  const RangeAccuracy rtl =
      range_from_json(object_at(j, "accuracy", rtl_file), rtl_file + ": accuracy");
  if (r.acc && r.acc->ns == rtl.ns) {
    std::string what;
    if (!same_figures(rtl, *r.acc, what))
      return rtl_file + ": " + c.id + " differs from the golden model: " + what;
    r.acc_source = "RTL = golden";
  } else {
    r.acc = rtl;
    // The RTL stage compared every output with the golden datapath.
    r.acc_source = bool_at(j, "golden_checked", rtl_file) ? "RTL = golden" : "RTL";
  }
  if (j.contains("speed") && j["speed"].is_object()) {
    r.vl_cycles = number_at(j["speed"], "verilator_cycles_per_s", rtl_file + ": speed");
    r.vl_golden = number_at(j["speed"], "golden_samples_per_s", rtl_file + ": speed");
  }
  return "";
}

// The seeds of the place-and-route files read so far, and the first file:
// every row must have the same, so that their Fmax compare like with like.
struct SeedsSeen {
  std::vector<int> seeds;
  std::string file;
};

// The place-and-route figures of a configuration, per device that ran.
void add_pnr_figures(Row& r, const HwConfig& c, const ReportOptions& o, SeedsSeen& seen) {
  for (size_t d = 0; d < devices().size(); ++d) {
    const std::string pnr_file = o.work + "/pnr/" + c.id + "-" + devices()[d].id + ".json";
    if (!fs::exists(pnr_file)) continue;
    const PnrRecord p = pnr_record_from_json(read_json_file(pnr_file), pnr_file);
    if (!p.config.same_design(c))
      throw InputError(pnr_file + ": config: expected " + c.id + " as " + o.configs +
                       " defines it");
    if (p.device != devices()[d].id)
      throw InputError(pnr_file + ": device: expected " + devices()[d].id);
    if (seen.file.empty()) seen = {p.seeds, pnr_file};
    if (p.seeds != seen.seeds)
      throw InputError(pnr_file + ": seeds: expected " + seed_list(seen.seeds, ",") + " as in " +
                       seen.file + ", got " + seed_list(p.seeds, ","));
    r.no_fit[d] = p.does_not_fit;
    r.pnr[d] = p.figures;
    r.runs[d] = p.runs;
    r.best_seed[d] = p.best_seed;
    r.pnr_seconds[d] = p.synth_seconds + p.pnr_seconds;
  }
}

// sweep.csv: every row, every column.
std::string sweep_csv(const std::vector<Row>& rows, const std::optional<double>& ref_pow) {
  std::ostringstream csv;
  csv << "id,kind,design,method,k,cos_frac,a_word,a_frac,out_bits,pipeline,out_reg,"
         "accuracy_source,n_count,rel_n512,rel_n512_at,rel_n1000,rel_n1000_at,abs,abs_at,"
         "monotonic,rel_rounded_n512,rel_rounded_n1000,latency_cycles";
  for (const Device& d : devices())
    csv << "," << d.id << "_fmax_mhz," << d.id << "_fmax_seeds," << d.id << "_best_seed," << d.id
        << "_latency_ns," << d.id << "_throughput_mps," << d.id << "_lc," << d.id << "_dsp,"
        << d.id << "_ram," << d.id << "_does_not_fit";
  csv << ",sw_fixed_ns,sw_double_ns,sw_ref_pow_ns,verilator_cycles_per_s,golden_samples_per_s,"
         "pareto_rel_ns,pareto_rel_lc,pareto_abs_ns,pareto_abs_lc,pareto_rel_mps,pareto_abs_mps\n";
  for (const Row& r : rows) {
    const bool quad = r.k >= 0;
    csv << r.id << "," << (r.is_config ? "hardware" : "method") << ","
        << (r.is_config ? design_name(r.cfg.design) : "") << "," << r.method_id << ","
        << (quad ? std::to_string(r.k) : "") << "," << r.cfg.cos_frac << ","
        << (quad ? std::to_string(r.cfg.a_word) : "") << ","
        << (quad ? std::to_string(r.cfg.a_frac) : "") << "," << r.cfg.out_bits() << ","
        << (r.is_config ? std::to_string(r.cfg.pipeline) : "") << ","
        << (r.is_config ? std::to_string(r.cfg.out_reg ? 1 : 0) : "") << "," << r.acc_source
        << ",";
    if (r.acc)
      csv << r.acc->ns.size() << "," << sweep::csv_number(r.acc->rel_512.value) << ","
          << r.acc->rel_512.n << "," << sweep::csv_number(r.acc->rel_1000.value) << ","
          << r.acc->rel_1000.n << "," << sweep::csv_number(r.acc->abs.value) << "," << r.acc->abs.n
          << "," << (r.acc->monotonic ? 1 : 0) << ","
          << sweep::csv_number(r.acc->rel_rounded_512.value) << ","
          << sweep::csv_number(r.acc->rel_rounded_1000.value);
    else
      csv << ",,,,,,,,,";
    csv << "," << csv_int(r.latency);
    for (size_t d = 0; d < devices().size(); ++d) {
      const auto& p = r.pnr[d];
      std::string spread;
      for (const SeedRun& s : r.runs[d])
        spread += (spread.empty() ? "" : "/") + sweep::csv_number(s.fmax_mhz);
      csv << "," << (p ? sweep::csv_number(p->fmax_mhz) : "") << "," << spread << ","
          << (p ? std::to_string(r.best_seed[d]) : "") << "," << csv_opt(r.latency_ns(d)) << ","
          << csv_opt(r.throughput_mps(d)) << "," << (p ? std::to_string(p->lc) : "") << "," << (p ? std::to_string(p->dsp) : "")
          << "," << (p ? std::to_string(p->ram) : "") << "," << r.no_fit[d];
    }
    csv << "," << csv_opt(r.fixed_ns) << "," << csv_opt(r.double_ns) << ","
        << csv_opt(r.fixed_ns || r.double_ns ? ref_pow : std::nullopt) << ","
        << csv_opt(r.vl_cycles) << "," << csv_opt(r.vl_golden);
    // The fronts against throughput last: the older columns keep their places.
    for (int e = 0; e < 2; ++e)
      for (const int c : {kLatencyCost, kAreaCost}) csv << "," << r.fronts[e][c];
    for (int e = 0; e < 2; ++e) csv << "," << r.fronts[e][kThroughputCost];
    csv << "\n";
  }
  return csv.str();
}

// report.md's title, provenance and file list.
void md_header(std::ostringstream& md, const ReportOptions& o, const std::string& bench_note,
               const std::vector<Row>& rows, const std::vector<int>& seeds) {
  bool partial_n = false;
  std::vector<int> some_ns;
  for (const Row& r : rows)
    if (r.acc && !every_n(*r.acc)) partial_n = true, some_ns = r.acc->ns;
  md << "# What accuracy costs in time: the configuration sweep\n\n"
     << "Generated by `" << o.command << "`"
     << (o.seconds > 0 ? " in " + num(o.seconds / 60, "%.1f") + " min" : std::string()) << "; "
     << (o.machine.empty() ? std::string() : o.machine + "; ") << bench_note
     << ". Do not edit: `docs/cost.md` explains the method and the columns.\n\n";
  if (partial_n)
    md << "**Quick run: the accuracy figures cover n = " << n_set(some_ns)
       << " only, not every n.**\n\n";
  if (seeds.size() == 1)
    md << "Place and route: nextpnr's seed " << seeds[0] << " for every row and device.\n\n";
  if (seeds.size() > 1)
    md << "Place and route: nextpnr's seeds " << seed_list(seeds, ", ")
       << " for every row and device; Fmax is the best of them.\n\n";
  md << "Files: `sweep.csv` (every row and column below, and more), `precision.csv`, "
        "`pareto_latency.png`, `pareto_area.png`, `pareto_throughput.png`, `precision.png`.\n\n";
}

// One configuration's line of the hardware table.
void md_config_line(std::ostringstream& md, const Row& r) {
  const auto& hx = r.pnr[0];
  const auto& up = r.pnr[1];
  const auto mark = [&](size_t d) { return on_front(r, 0, 0, d) ? " ◆" : ""; };
  // With more than one seed, the one that gave the Fmax: "56.7 (s2)".
  const auto fmax = [&](size_t d) {
    if (!r.no_fit[d].empty()) return "does not fit: " + short_resource(r.no_fit[d]);
    return opt(r.pnr[d], [](const PnrFigures& p) { return num(p.fmax_mhz, "%.1f"); }) +
           (r.pnr[d] && r.runs[d].size() > 1 ? " (s" + std::to_string(r.best_seed[d]) + ")" : "");
  };
  const auto mps = [&](size_t d) {
    return opt(r.throughput_mps(d), [](double v) { return num(v, "%.1f"); });
  };
  md << "| " << r.id << " | " << (r.k >= 0 ? std::to_string(r.k) : "—") << " | "
     << config_label(r.cfg) << " | "
     << opt(r.acc, [](const RangeAccuracy& a) { return at_n(a.rel_512); }) << " | "
     << opt(r.acc, [](const RangeAccuracy& a) { return at_n(a.rel_1000); }) << " | "
     << opt(r.acc, [](const RangeAccuracy& a) { return num(a.abs.value); }) << " | "
     << opt(r.acc, [](const RangeAccuracy& a) { return std::string(a.monotonic ? "yes" : "NO"); })
     << " | " << opt(r.acc, [](const RangeAccuracy& a) { return pct(a.rel_rounded_1000.value); })
     << " | " << *r.latency << " | " << fmax(0) << " | "
     << opt(r.latency_ns(0), [](double v) { return num(v, "%.1f"); }) << mark(0) << " | "
     << mps(0) << " | " << opt(hx, [](const PnrFigures& p) { return std::to_string(p.lc); })
     << " | " << fmax(1) << " | "
     << opt(r.latency_ns(1), [](double v) { return num(v, "%.1f"); }) << mark(1) << " | "
     << mps(1) << " | "
     << opt(up,
            [](const PnrFigures& p) {
              return std::to_string(p.lc) + " + " + std::to_string(p.dsp);
            })
     << " | " << opt(up ? up : hx, [](const PnrFigures& p) { return std::to_string(p.ram); })
     << " | " << r.acc_source << " | ";
  if (r.vl_cycles)
    md << num(*r.vl_cycles / 1e6, "%.1f") << " (" << num(*r.vl_cycles / *r.vl_golden, "%.3f")
       << ")";
  else
    md << "—";
  md << " |\n";
}

// The hardware table: the first n_configs rows.
void md_configs(std::ostringstream& md, const std::vector<Row>& rows, size_t n_configs,
                const std::vector<int>& seeds) {
  md << "## Hardware configurations\n\n"
     << "Accuracy over every cos code of every n (fixed point, the block's own output); "
        "**rel**: worst relative error where cos^n ≥ 0.56, (n) where; **abs**: worst absolute "
        "error over cos in [0, 1]; **rounded**: rel when the real cos is rounded to the "
        "input's code (the input's precision counted). Time: Fmax from nextpnr-ice40 (the "
        "design in the timing harness), "
     << seeds_text(seeds) << (seeds.size() > 1 ? " ((sN): the seed that gave it)" : "")
     << "; latency in ns = cycles / Fmax; throughput in millions of results per second = "
        "Fmax, since every design here takes an input and gives a result on every clock. "
        "Area: logic cells (LUT4 + flip-flop; the harness adds CosW + 12 flip-flops and a few "
        "LUTs), DSPs (UP5K), 4-kbit RAMs.\n\n"
     << "| config | k | cos / a / out bits | rel, n ≤ 512 | rel, n ≤ 1000 | abs | mono | "
        "rounded, n ≤ 1000 | cycles | HX8K MHz | HX8K ns | HX8K Mres/s | HX8K LC | UP5K MHz | "
        "UP5K ns | UP5K Mres/s | UP5K LC + DSP | RAM | figures from | Verilator Mcycles/s "
        "(÷ golden) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < n_configs; ++i)
    if (rows[i].competes()) md_config_line(md, rows[i]);
  md << "\n◆: on the Pareto front of rel (n ≤ 1000) against latency in ns for that device. "
        "\"figures from\": RTL = golden means the Verilated RTL and the golden model gave the "
        "same figures bit for bit; RTL alone where the golden functions do not model the "
        "widths (cos other than SQ1.16).\n";
}

// The stream wrapper beside its block: what the handshake costs.
void md_streams(std::ostringstream& md, const std::vector<Row>& rows) {
  std::string lines;
  for (const Row& r : rows) {
    if (!r.is_config || r.cfg.design != Design::kStream) continue;
    const auto block = std::find_if(rows.begin(), rows.end(), [&](const Row& b) {
      return b.is_block() && b.cfg.same_block(r.cfg);
    });
    const std::string params = parameters_text(r.cfg);
    lines += "| " + r.id + (params.empty() ? "" : " (" + params + ")") + " | " +
             (block != rows.end() ? block->id : "—") + " | " + std::to_string(r.k);
    for (size_t d = 0; d < devices().size(); ++d) {
      const auto& p = r.pnr[d];
      const std::optional<PnrFigures> q =
          block != rows.end() ? block->pnr[d] : std::optional<PnrFigures>();
      if (!r.no_fit[d].empty()) {
        lines += " | does not fit: " + short_resource(r.no_fit[d]) + " | —";
        continue;
      }
      lines += " | " + opt(p, [](const PnrFigures& f) { return std::to_string(f.lc); });
      if (p && q)
        lines +=
            " (" + std::string(p->lc >= q->lc ? "+" : "") + std::to_string(p->lc - q->lc) + ")";
      if (p && devices()[d].dsp) lines += " + " + std::to_string(p->dsp);
      lines += " | " + opt(p, [](const PnrFigures& f) { return num(f.fmax_mhz, "%.1f"); });
      if (q) lines += " (" + num(q->fmax_mhz, "%.1f") + ")";
    }
    lines += " |\n";
  }
  if (lines.empty()) return;
  md << "\n## The stream wrapper\n\n"
     << "`brdf_stream` (valid/ready handshakes, `docs/stream.md`) around the block of the same "
        "widths, in the same timing harness, which for it also drives s_valid and m_ready from "
        "the shift register and XORs s_ready and m_valid into the output. Its accuracy and its "
        "latency from accept to m_valid (when empty) are the block's, at one transfer per "
        "clock; what it adds is area. In brackets: the block alone, from the same run; after "
        "a row's id, its Pipeline (the block's, handed on by the wrapper) and OutReg where "
        "set.\n\n"
     << "| config | block | k | HX8K LC (+ over the block) | HX8K MHz (block) | "
        "UP5K LC (+) + DSP | UP5K MHz (block) |\n"
     << "|---|---|---|---|---|---|---|\n"
     << lines;
}

// The configurations on one front (error e, cost c, device d), cheapest
// first, as "id (error, cost)".
std::string front_list(const std::vector<Row>& rows, int e, int c, size_t d) {
  std::vector<const Row*> on;
  for (const Row& r : rows)
    if (r.competes() && on_front(r, e, c, d)) on.push_back(&r);
  std::sort(on.begin(), on.end(),
            [&](const Row* a, const Row* b) { return *a->cost(c, d) < *b->cost(c, d); });
  std::string list;
  for (const Row* r : on)
    list +=
        (list.empty() ? "" : ", ") + r->id + " (" +
        (e == 0 ? pct(*r->error(e)) : num(*r->error(e))) + ", " +
        (c == kLatencyCost      ? num(*r->cost(c, d), "%.1f") + " ns"
         : c == kThroughputCost ? num(*r->throughput_mps(d), "%.1f") + " Mres/s"
                                : std::to_string(static_cast<int>(*r->cost(c, d))) + " LC" +
                                      (devices()[d].dsp
                                           ? " + " + std::to_string(r->pnr[d]->dsp) + " DSP"
                                           : "")) +
        ")";
  return list;
}

void md_fronts(std::ostringstream& md, const std::vector<Row>& rows) {
  md << "\n## Pareto fronts\n\n"
     << "Per device, against latency in ns, against logic cells (the UP5K's DSPs in "
        "brackets) and against throughput (results per second, of which more is better). The "
        "fronts use the code-only errors, where fewer cos bits cost nothing; the \"rounded\" "
        "column counts the input's precision. Worst errors within 1 % of each other count as "
        "equal.\n\n"
     << "![error against latency](pareto_latency.png)\n\n"
     << "![error against area](pareto_area.png)\n\n"
     << "![error against throughput](pareto_throughput.png)\n\n";
  const char* against[kCosts] = {"latency", "area", "throughput"};
  for (int e = 0; e < 2; ++e)
    for (int c = 0; c < kCosts; ++c)
      for (size_t d = 0; d < devices().size(); ++d) {
        const std::string list = front_list(rows, e, c, d);
        md << "- " << (e == 0 ? "rel" : "abs") << " against " << against[c] << ", "
           << devices()[d].id << ": " << (list.empty() ? "—" : list) << "\n";
      }
}

// A family of designs in the comparison: the block's rows (any k and
// widths), the pow unit's, the segmented quadratic's.
struct Family {
  std::string name;    // "block", "pow unit", "segmented quadratic"
  std::string column;  // its columns' name: "block", "pow", "seg"
  std::vector<const Row*> rows;
};

// The row of `family` cheapest in cost c on device d that meets the target
// (worst rel, n <= 1000), or nullptr.
const Row* cheapest_meeting(const Family& family, double target, int c, size_t d) {
  const Row* best = nullptr;
  for (const Row* r : family.rows)
    if (*r->error(0) <= target && r->cost(c, d) && (!best || *r->cost(c, d) < *best->cost(c, d)))
      best = r;
  return best;
}

// "k2 129.9 ns", "pow_lin5 777 (4)" (logic cells, the UP5K's DSPs), "none".
std::string rival_cost_text(const Row* r, int c, size_t d) {
  if (!r) return "none";
  if (c == 0) return r->id + " " + num(*r->cost(c, d), "%.1f") + " ns";
  return r->id + " " + std::to_string(static_cast<int>(*r->cost(c, d))) +
         (devices()[d].dsp ? " (" + std::to_string(r->pnr[d]->dsp) + ")" : "");
}

// The index of the family whose cheapest row meeting the target costs
// least (the first of equals), or -1 when none meets it.
int rival_winner(const std::vector<Family>& families, double target, int c, size_t d) {
  int winner = -1;
  const Row* best = nullptr;
  for (size_t f = 0; f < families.size(); ++f) {
    const Row* r = cheapest_meeting(families[f], target, c, d);
    if (r && (!best || *r->cost(c, d) < *best->cost(c, d))) best = r, winner = static_cast<int>(f);
  }
  return winner;
}

// One table per cost: a target a line, the cheapest row of each family on
// each device.
void md_rival_tables(std::ostringstream& md, const std::vector<Family>& families,
                     const std::vector<double>& targets) {
  for (int c = 0; c < 2; ++c) {
    md << "| target rel |";
    for (const Device& dv : devices())
      for (const Family& f : families) md << " " << dv.id << " " << f.column << " |";
    md << " (" << (c == 0 ? "latency" : "logic cells") << ")\n|---|";
    for (size_t i = 0; i < devices().size() * families.size(); ++i) md << "---|";
    md << "\n";
    for (const double t : targets) {
      md << "| " << pct(t) << " |";
      for (size_t d = 0; d < devices().size(); ++d)
        for (const Family& f : families)
          md << " " << rival_cost_text(cheapest_meeting(f, t, c, d), c, d) << " |";
      md << "\n";
    }
    md << "\n";
  }
}

// Who wins on device d in cost c, target by target (loosest first), in
// runs: "from X to Y the block (its row at Y against the others' at Y)".
std::string rival_runs(const std::vector<Family>& families, const std::vector<double>& targets,
                       int c, size_t d) {
  std::string text;
  int run_winner = -1;
  double run_from = 0, run_to = 0;
  const auto close_run = [&] {
    if (run_winner < 0) return;
    std::string against;
    for (size_t f = 0; f < families.size(); ++f) {
      const Row* r = cheapest_meeting(families[f], run_to, c, d);
      if (static_cast<int>(f) != run_winner && r)
        against += (against.empty() ? " against " : " and ") + rival_cost_text(r, c, d);
    }
    const Family& w = families[static_cast<size_t>(run_winner)];
    text += (text.empty() ? "" : "; ") +
            (run_from == run_to ? "at " + pct(run_to)
                                : "from " + pct(run_from) + " to " + pct(run_to)) +
            " the " + w.name + " (" + rival_cost_text(cheapest_meeting(w, run_to, c, d), c, d) +
            (against.empty() ? ", no other family's row meets it" : against) + ")";
  };
  for (const double t : targets) {
    const int winner = rival_winner(families, t, c, d);
    if (winner != run_winner) {
      close_run();
      run_winner = winner;
      run_from = t;
    }
    run_to = t;
  }
  close_run();
  return text.empty() ? "no row has figures" : text;
}

// The block's family against its rivals, the pow unit and the segmented
// quadratic, per device and cost: for each accuracy target (every row's
// worst rel, n <= 1000), the cheapest row of each family that meets it;
// then in one sentence where each family is the cheaper choice.
void md_rival(std::ostringstream& md, const std::vector<Row>& rows) {
  std::vector<Family> families{
      {"block", "block", {}}, {"pow unit", "pow", {}}, {"segmented quadratic", "seg", {}}};
  for (const Row& r : rows) {
    if (!r.acc || !r.latency) continue;
    if (r.is_block()) families[0].rows.push_back(&r);
    if (r.is_pow()) families[1].rows.push_back(&r);
    if (r.is_seg()) families[2].rows.push_back(&r);
  }
  const bool pows = !families[1].rows.empty(), segs = !families[2].rows.empty();
  if (!pows && !segs) return;
  // Only the families with rows.
  families.erase(std::remove_if(families.begin() + 1, families.end(),
                                [](const Family& f) { return f.rows.empty(); }),
                 families.end());
  md << "\n## The paper's block against "
     << (pows ? std::string("the log2/exp2 pow unit") + (segs ? " and " : "") : "")
     << (segs ? "the segmented quadratic" : "") << "\n\n"
     << "For each accuracy target (worst rel, n ≤ 1000, the rows' own figures), the cheapest "
        "row of each family (the block: any k and widths) that meets it, per device, in "
        "latency and in logic cells (the UP5K's DSPs in brackets; rows that do not fit are "
        "left out).\n\n";
  std::vector<double> targets;
  for (const Family& f : families)
    for (const Row* r : f.rows) targets.push_back(*r->error(0));
  std::sort(targets.begin(), targets.end(), std::greater<double>());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  md_rival_tables(md, families, targets);
  for (size_t d = 0; d < devices().size(); ++d)
    for (int c = 0; c < 2; ++c)
      md << "- **" << devices()[d].id << ", " << (c == 0 ? "latency" : "area") << "**, the "
         << (c == 0 ? "faster" : "smaller")
         << " for a target of worst rel: " << rival_runs(families, targets, c, d) << ".\n";
}

// The goals against the paper's block (k = 0 at the default widths).
void md_goals(std::ostringstream& md, const std::vector<Row>& rows) {
  md << "\n## The goals\n\n";
  const Row* paper = nullptr;
  for (const Row& r : rows)
    if (r.k == 0 && r.cfg.default_widths() && r.acc) {
      paper = &r;
      break;
    }
  if (!paper) {
    md << "No row of the paper's block (k = 0 at the default widths) has figures.\n";
    return;
  }
  md << "The paper's block (" << paper->id << "): rel " << pct(paper->acc->rel_1000.value)
     << " (n ≤ 1000), " << pct(paper->acc->rel_512.value) << " (n ≤ 512), abs "
     << num(paper->acc->abs.value) << ", " << *paper->latency << " cycles.\n\n";
  std::string g1, g2, g3;
  for (const Row& r : rows) {
    if (!r.acc || !r.latency || &r == paper || (r.is_config && !r.competes())) continue;
    const RangeAccuracy& a = *r.acc;
    std::string hw;
    for (size_t d = 0; d < devices().size(); ++d)
      if (r.latency_ns(d))
        hw += ", " + devices()[d].id + " " + num(*r.latency_ns(d), "%.1f") + " ns";
    const std::string line =
        "  - " + r.id + ": rel " + pct(a.rel_1000.value) + " (n ≤ 1000), " + pct(a.rel_512.value) +
        " (n ≤ 512), abs " + num(a.abs.value) + ", " + std::to_string(*r.latency) + " cycles" + hw +
        "; with the input rounded " + pct(a.rel_rounded_1000.value) + " [" + r.acc_source + "]\n";
    if (*r.latency <= *paper->latency + kGoalExtraCycles &&
        a.rel_1000.value < paper->acc->rel_1000.value &&
        a.rel_512.value < paper->acc->rel_512.value && a.abs.value < paper->acc->abs.value)
      g1 += line;
    if (a.rel_1000.value <= kGoalRel) g2 += line;
    if (a.rel_rounded_1000.value <= kGoalRel) g3 += line;
  }
  md << "- **Better than the paper on both worst relative and worst absolute error at no "
        "more than one extra cycle:** "
     << (g1.empty() ? "none.\n" : "\n" + g1)
     << "- **≤ 0.5 % worst relative error above 0.56 for every n ≤ 1000:** "
     << (g2.empty() ? "none.\n" : "\n" + g2)
     << "- **The same, counting the input's precision** (the real cos rounded to the "
        "block's input code): "
     << (g3.empty() ? "none.\n" : "\n" + g3)
     << "\nThe first two goals are stated at the block's inputs, its cos codes. Counting the "
        "input's own precision, no SQ1.16 input can meet 0.5 % at n = 1000: rounding a real "
        "cos to 16 fraction bits alone moves cos^1000 by up to "
     << pct(rounding_error(1000, 16)) << " (next section).\n";
}

// The input-precision section: the analytic table, then the RTL's steps.
void md_precision(std::ostringstream& md, const std::vector<Row>& rows, size_t n_configs) {
  md << "\n## The input-precision hard case\n\n"
     << "Near the highlight d(t^n)/dt = n t^(n−1): one input LSB 2^−f moves t^n by about n "
        "2^−f relative, whatever computes it — "
     << pct(analytic_step(1000, 16)) << " at n = 1000, f = 16 (exactly "
     << pct(exact_step(1000, 16))
     << " from the lowest code above 0.56 to the next). The fraction bits of cos a largest n "
        "needs, from the first-order figure ⌈log2(n / x)⌉ and checked exactly at the codes "
        "((1 + 1/c₀)^n − 1, c₀ the lowest code with (c₀/2^f)^n ≥ 0.56), and for an exact pow "
        "fed with the real cos rounded to f bits (error (c₀/(c₀ − ½))^n − 1, half a step):\n\n"
     << "| largest n | step per LSB at f = 16 | f for step ≤ 1 % (analytic / exact) | "
        "≤ 0.5 % | ≤ 0.1 % | f for rounding error ≤ 1 % | ≤ 0.5 % | ≤ 0.1 % |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const int n : step_ns()) {
    md << "| " << n << " | " << pct(exact_step(n, 16));
    for (const double x : kStepLimits)
      md << " | " << analytic_bits(n, x) << " / " << bits_needed(n, x, exact_step);
    for (const double x : kStepLimits) md << " | " << bits_needed(n, x, rounding_error);
    md << " |\n";
  }
  md << "\n![input precision](precision.png)\n\n"
     << "Checked on the RTL's own output: the largest relative step of spec_o from one cos "
        "code to the next where spec_o ≥ 0.56, k = 0. The quadratic is almost a straight line "
        "near cos = 1, of slope 1 + a(n), so its relative step (1 + a) 2^−f / y grows as y falls "
        "to 0.56: about 1.4 times that of t^n at n = 1000 (a = 786):\n\n"
     << "| config | cos bits |";
  for (const int n : step_ns()) md << " n = " << n << " |";
  md << "\n|---|---|";
  for (size_t i = 0; i < step_ns().size(); ++i) md << "---|";
  md << "\n";
  for (size_t i = 0; i < n_configs; ++i) {
    const Row& r = rows[i];
    if (!r.is_block() || r.k != 0 || !r.acc || r.acc->max_step.empty() ||
        r.cfg.a_frac != fmt::kAFracDefault)
      continue;
    md << "| " << r.id << " | SQ1." << r.cfg.cos_frac << " |";
    for (const int n : step_ns()) {
      const auto it = r.acc->max_step.find(n);
      md << " " << (it == r.acc->max_step.end() ? "—" : pct(it->second)) << " ("
         << pct(exact_step(n, r.cfg.cos_frac)) << ") |";
    }
    md << "\n";
  }
  md << "\n(in brackets: the exact figure of t^n itself at those bits)\n";
}

// The software table: every golden method.
void md_methods(std::ostringstream& md, const std::vector<Row>& methods,
                const std::optional<double>& ref_pow) {
  md << "\n## Every method in software\n\n"
     << "Fixed point at UQ1.16 in and out, every cos code of every n (the golden functions of "
        "`model/golden/brdf/methods.h`); ns per evaluation over 4096 random (n, cos) pairs, "
        "one core, and in brackets its ratio to `std::pow` in the same run"
     << (ref_pow ? " (" + num(*ref_pow, "%.2f") + " ns)" : std::string()) << ".\n\n"
     << "| method | rel, n ≤ 512 | rel, n ≤ 1000 | abs | mono | rounded, n ≤ 1000 | fixed ns "
        "(÷ pow) | double ns (÷ pow) | what it needs |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& m : methods) {
    const auto time = [&](const std::optional<double>& t) {
      if (!t) return std::string("—");
      return num(*t, "%.2f") + (ref_pow ? " (" + num(*t / *ref_pow, "%.2f") + ")" : "");
    };
    md << "| " << m.name << " | " << at_n(m.acc->rel_512) << " | " << at_n(m.acc->rel_1000) << " | "
       << num(m.acc->abs.value) << " | " << (m.acc->monotonic ? "yes" : "NO") << " | "
       << pct(m.acc->rel_rounded_1000.value) << " | " << time(m.fixed_ns) << " | "
       << time(m.double_ns) << " | " << m.hardware << " |\n";
  }
}

// The plots, drawn in the work folder, appended to outputs.
void add_plots(const ReportOptions& o, const std::vector<Row>& rows,
               std::vector<std::pair<std::string, std::string>>& outputs) {
  const std::string plot_work = o.work + "/plot";
  if (const std::string w = sweep::write_outputs(plot_work, plot_data(rows, outputs[2].second));
      !w.empty())
    throw InputError(w);
  for (const char* name : {"pareto_latency", "pareto_area", "pareto_throughput", "precision"}) {
    const std::string png = std::string(name) + ".png";
    if (const std::string w =
            sweep::plot_png(o.gnuplot, o.plot_dir + "/" + name + ".gp", plot_work, png);
        !w.empty())
      throw InputError(w);
    std::ifstream in(plot_work + "/" + png, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!in || bytes.str().empty()) throw InputError(plot_work + "/" + png + ": cannot read");
    outputs.emplace_back(png, bytes.str());
  }
}

}  // namespace

int write_report(const ReportOptions& o, std::string& error) {
  try {
    const std::vector<HwConfig> configs = read_configs(o);
    std::vector<Row> methods = read_methods(o);
    const Bench bench = read_bench(o, methods);

    // The hardware configurations first, then the methods none of them is.
    std::vector<Row> rows;
    std::vector<bool> merged(methods.size(), false);
    SeedsSeen seen;
    for (const HwConfig& c : configs) {
      if (c.design == Design::kStream) {
        // parse_configs put the block row of the same widths before it.
        const HwConfig* b = block_of(configs, c);
        const auto block = std::find_if(rows.begin(), rows.end(),
                                        [&](const Row& x) { return x.is_config && x.id == b->id; });
        Row r = stream_row(c, *block);
        add_pnr_figures(r, c, o, seen);
        rows.push_back(std::move(r));
        continue;
      }
      Row r = config_row(c, methods, merged);
      if (std::string differs = add_rtl_figures(r, c, o); !differs.empty()) {
        error = differs;
        return 1;
      }
      add_pnr_figures(r, c, o, seen);
      rows.push_back(std::move(r));
    }
    const size_t n_configs = rows.size();
    for (size_t m = 0; m < methods.size(); ++m)
      if (!merged[m]) rows.push_back(methods[m]);
    mark_fronts(rows);

    std::ostringstream md;
    md_header(md, o, bench.note, rows, seen.seeds);
    md_configs(md, rows, n_configs, seen.seeds);
    md_streams(md, rows);
    md_fronts(md, rows);
    md_rival(md, rows);
    md_goals(md, rows);
    md_precision(md, rows, n_configs);
    md_methods(md, methods, bench.ref_pow);

    // The plots first, in the work folder; then every file into out at once,
    // so that a failed plot leaves out as it was.
    std::vector<std::pair<std::string, std::string>> outputs = {
        {"sweep.csv", sweep_csv(rows, bench.ref_pow)},
        {"report.md", md.str()},
        {"precision.csv", precision_csv()}};
    if (o.png) add_plots(o, rows, outputs);
    if (const std::string w = sweep::write_outputs(o.out, outputs); !w.empty()) throw InputError(w);
  } catch (const InputError& e) {
    error = e.what();
    return 2;
  }
  return 0;
}

}  // namespace brdf::cost
