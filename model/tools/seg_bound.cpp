// brdf-seg-bound: the certified error bound of the segmented quadratic's
// real model (seg::seg_real: the PROM's coefficients in real arithmetic),
// per n = 1..1000, by Sollya (docs/seg.md, "The certified bound").
//
//   sollya  Sollya's input for the n of --n-list: per n and per segment the
//           n reaches, supnorm of p - f (absolute) over the segment's part of
//           u in [0, min(n, 7.5)], and of p/f - 1 (relative) over its part of
//           u in [0, u_r], f = (1 - u/n)^n, u_r an upper bound of where f =
//           0.56; p's coefficients the image's words as exact rationals. Where
//           supnorm fails (p - f vanishes identically, as for n = 1), infnorm.
//           Beyond u = 7.5 the model gives 0: the error there is f, at most
//           f(7.5). One line "bound N SEG TOTAL REL" per n, C99 hex floats
//           rounded up.
//   csv     reads Sollya's output of every n, adds the bit-exact datapath's
//           worst errors over every cos code (seg::seg_spec), and writes the
//           CSV (docs/seg/bound.csv) under a temporary name, then renames it.
//   check   checks a CSV: every n's certified bounds are at least the real
//           model's errors sampled densely in double, its fixed-point figures
//           are the datapath's, and those are within the certified bound
//           plus the gap (below); with --sollya-output, the CSV's rows of the
//           n there agree with those bounds.
//
// The gap between the datapath at a cos code and the real model at the same
// t: x = n (2^16 - c) is exact, so the segment is the same, and v drops x's
// lowest bit only, v_real - v_fixed in {0, 2^-16}; p's products are exact
// (qm, P), so p differs by at most L 2^-16, L the largest |p'| = |2 A v - Bm|
// over the segment (at an end of it); the output rounds to nearest, 2^-17.
// gap_abs(n) = max over its segments of L 2^-16 + 2^-17; gap_rel(n) the
// same over the segments of the relative region, over 0.56. The clamp to
// [0, 1] only moves p towards f in [0, 1], so bounding the unclamped p is
// valid, and the cos codes are points of [0, 1]: the grid adds nothing.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/cli.h"
#include "brdf/error_sweep.h"
#include "brdf/parallel.h"
#include "brdf/prom_image.h"
#include "brdf/seg_image.h"
#include "brdf/seg_unit.h"

namespace {

constexpr const char* kTool = "brdf-seg-bound";
namespace seg = brdf::seg;

int fail(const std::string& what) { return brdf::cli::fail(kTool, 2, what); }

// --- Where the bounds apply -------------------------------------------------

// u_r, where f = 0.56, as an upper bound in units of 2^-kUrShift: rounded
// up and raised by 2^-30 (a wider region is still covered; Sollya checks
// that f(u_r) <= 0.56 holds).
constexpr int kUrShift = 60;
uint64_t rel_end_units(int n) {
  const long double ur = -n * std::expm1l(std::log(0.56L) / n);
  return static_cast<uint64_t>(std::ceil(std::ldexp(ur, kUrShift))) + (uint64_t{1} << 30);
}
double units_to_u(uint64_t m) { return std::ldexp(static_cast<double>(m), -kUrShift); }

// One segment's part of an n's region: v in [0, w], w = w_units 2^-kUrShift.
struct Piece {
  int seg = 0;
  uint64_t w_units = 0;
};
uint64_t eighths_to_units(uint32_t k) { return uint64_t{k} << (kUrShift - 3); }

// The segments of u in [0, end] (end in units), end clipped to U_8.
std::vector<Piece> pieces(uint64_t end) {
  std::vector<Piece> r;
  for (int s = 0; s < seg::kSegments; ++s) {
    const uint64_t lo = eighths_to_units(seg::kBoundaries[static_cast<size_t>(s)]);
    const uint64_t hi = eighths_to_units(seg::kBoundaries[static_cast<size_t>(s) + 1]);
    if (lo >= end) break;
    r.push_back({s, std::min(hi, end) - lo});
  }
  return r;
}
std::vector<Piece> abs_pieces(int n) {
  return pieces(eighths_to_units(std::min(8u * n, seg::kBoundaries[seg::kSegments])));
}
std::vector<Piece> rel_pieces(int n) { return pieces(rel_end_units(n)); }

seg::Coeffs coeffs(const std::vector<uint64_t>& table, int n, int s) {
  return seg::unpack(
      table[seg::set_of(static_cast<uint32_t>(n)) << seg::kSegBits | static_cast<uint32_t>(s)]);
}

// L 2^-16 + 2^-17 over the pieces (the header's gap).
double gap(const std::vector<uint64_t>& table, int n, const std::vector<Piece>& ps) {
  double worst = 0;
  for (const Piece& p : ps) {
    const seg::Coeffs k = coeffs(table, n, p.seg);
    const double bm = std::ldexp(k.bm, -seg::kBFrac), a = std::ldexp(k.a, -seg::kAFrac);
    const double slope = std::max(bm, std::fabs(2 * a * units_to_u(p.w_units) - bm));
    worst = std::max(worst, slope);
  }
  return std::ldexp(worst, -16) + std::ldexp(1.0, -17);
}
double gap_abs(const std::vector<uint64_t>& table, int n) { return gap(table, n, abs_pieces(n)); }
double gap_rel(const std::vector<uint64_t>& table, int n) {
  return gap(table, n, rel_pieces(n)) / brdf::kPaperOrdinate;
}

// --- Sollya's input -----------------------------------------------------------

std::string units_text(uint64_t m) {
  return std::to_string(m) + "*2^(-" + std::to_string(kUrShift) + ")";
}

// The procedure every n calls: supnorm's upper end, else infnorm's.
constexpr const char* kPrologue = R"(verbosity = 0!;
prec = 200!;
display = hexadecimal!;
procedure segbound(pp, ff, dom, mode, tag) {
  var r, hi;
  r = supnorm(pp, ff, dom, mode, 2^-20);
  hi = match r with [lo; up] : (up) default : (-1);
  if (hi < 0) then {
    print("infnorm", tag);
    if (mode == absolute) then hi = sup(infnorm(pp - ff, dom))
    else hi = sup(infnorm(pp / ff - 1, dom));
  };
  return hi;
};
)";

// f at u = u0 + x: t^n itself where the n's domain reaches t = 0 (n <= 7:
// u = n lies below U_8), else exp(n log t), the same function, for which
// Sollya's Taylor models cost the same at every n (the power's grow as n^2:
// 7.7 s for n = 1000 against 0.12 s).
std::string f_of_v(int n, const std::string& u0) {
  const std::string ns = std::to_string(n), t = "(1 - (" + u0 + " + x)/" + ns + ")";
  if (n < seg::boundary_u(seg::kSegments)) return t + "^" + ns;
  return "exp(" + ns + "*log" + t + ")";
}

std::string sollya_n(const std::vector<uint64_t>& table, int n) {
  std::ostringstream o;
  const std::string ns = std::to_string(n);
  o << "eseg = 0; erel = 0; etail = 0;\n";
  const auto emit = [&](const Piece& p, const char* mode, const char* var) {
    const seg::Coeffs k = coeffs(table, n, p.seg);
    const std::string u0 = std::to_string(seg::kBoundaries[static_cast<size_t>(p.seg)]) + "/8";
    o << var << " = max(" << var << ", segbound(" << k.c << "*2^(-" << seg::kCFrac << ") - " << k.bm
      << "*2^(-" << seg::kBFrac << ")*x + " << k.a << "*2^(-" << seg::kAFrac << ")*x^2, "
      << f_of_v(n, u0) << ", [0; " << units_text(p.w_units) << "], " << mode << ", \"" << ns << " "
      << p.seg << " " << mode << "\"));\n";
  };
  for (const Piece& p : abs_pieces(n)) emit(p, "absolute", "eseg");
  for (const Piece& p : rel_pieces(n)) emit(p, "relative", "erel");
  const std::string ur = units_text(rel_end_units(n));
  o << "if (sup(evaluate((1 - x/" << ns << ")^" << ns << ", [" << ur << "; " << ur
    << "])) > 56/100) then print(\"uncovered " << ns << "\");\n";
  if (n > 7) o << "etail = sup(evaluate((1 - x/" << ns << ")^" << ns << ", [15/2; 15/2]));\n";
  o << "print(\"bound " << ns << "\", round(eseg, 53, RU), round(max(eseg, etail), 53, RU), "
    << "round(erel, 53, RU));\n";
  return o.str();
}

int write_sollya(const std::vector<uint64_t>& table, const std::vector<int>& ns) {
  std::string text = kPrologue;
  for (const int n : ns) text += sollya_n(table, n);
  text += "quit;\n";
  std::fputs(text.c_str(), stdout);
  return std::fflush(stdout) == 0 ? 0 : fail("stdout: write failed");
}

// --- Figures per n ------------------------------------------------------------

struct Row {
  double seg = 0, abs = 0, rel = 0;  // certified: segments only, all of [0, n], relative
  double fixed_abs = 0, fixed_rel = 0;
};

// Reads Sollya's lines "bound N SEG TOTAL REL" into rows[n]; every other
// line but "infnorm ..." notes is an error.
std::string read_sollya(const std::string& path, std::map<int, Row>& rows, int& infnorms) {
  std::ifstream in(path);
  if (!in) return path + ": cannot read";
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    if (line.rfind("infnorm ", 0) == 0) {
      ++infnorms;
      continue;
    }
    std::istringstream s(line);
    std::string word, seg_text, abs_text, rel_text, rest;
    int n = 0;
    if (!(s >> word >> n >> seg_text >> abs_text >> rel_text) || word != "bound" || (s >> rest))
      return where + "expected 'bound N SEG TOTAL REL', got '" + line + "'";
    Row r;
    char* end = nullptr;
    for (auto [text, value] :
         {std::pair{&seg_text, &r.seg}, {&abs_text, &r.abs}, {&rel_text, &r.rel}}) {
      *value = std::strtod(text->c_str(), &end);
      if (*end != '\0' || !std::isfinite(*value) || *value < 0)
        return where + "expected a bound, got '" + *text + "'";
    }
    if (n < brdf::fmt::kNMin || n > brdf::fmt::kNMax || rows.count(n))
      return where + "n " + std::to_string(n) + " outside 1..1000 or repeated";
    rows[n] = r;
  }
  return "";
}

// The datapath's worst errors over every cos code of n.
void fixed_figures(const std::vector<uint64_t>& table, int n, Row& r) {
  const brdf::CodeFigures f = brdf::code_errors(brdf::ideal_at_codes(n), [&](uint32_t c) {
    return seg::seg_spec(table, static_cast<uint32_t>(n), c);
  });
  r.fixed_abs = f.errors.worst_abs;
  r.fixed_rel = f.errors.worst_rel;
}

// The real model's errors sampled in double: kSamples points of each
// segment's part, its end left out (the next part's start, t = 0 or u =
// 7.5), and u = 7.5 (the tail's worst) for the total.
struct Sampled {
  double seg = 0, abs = 0, rel = 0;
};
constexpr int kSamples = 4096;
Sampled sampled_errors(const std::vector<uint64_t>& table, int n) {
  Sampled r;
  const auto scan = [&](const std::vector<Piece>& ps, bool rel) {
    double worst = 0;
    for (const Piece& p : ps) {
      const double u0 = seg::boundary_u(p.seg), w = units_to_u(p.w_units);
      for (int i = 0; i < kSamples;
           ++i) {  // the piece's end: the next piece's start, or t = 0, or u = 7.5
        const double t = 1.0 - (u0 + w * i / kSamples) / n;
        const double f = std::pow(t, n), e = std::fabs(seg::seg_real(table, n, t) - f);
        worst = std::max(worst, rel ? (f >= brdf::kPaperOrdinate ? e / f : 0.0) : e);
      }
    }
    return worst;
  };
  r.seg = scan(abs_pieces(n), false);
  r.rel = scan(rel_pieces(n), true);
  r.abs = n > 7 ? std::max(r.seg, std::pow(1.0 - 7.5 / n, n)) : r.seg;
  return r;
}

// --- The CSV --------------------------------------------------------------------

constexpr const char* kHeader =
    "n,certified_abs,certified_abs_segments,certified_rel,fixed_abs,fixed_rel";

// A bound in decimal, 7 significant digits, never below x.
std::string up_text(double x) {
  char buf[32];
  for (double y = x;; y *= 1 + 1e-6) {
    std::snprintf(buf, sizeof buf, "%.6e", y);
    if (std::strtod(buf, nullptr) >= x) return buf;
  }
}
std::string near_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6e", x);
  return buf;
}
std::string csv_line(int n, const Row& r) {
  return std::to_string(n) + "," + up_text(r.abs) + "," + up_text(r.seg) + "," + up_text(r.rel) +
         "," + near_text(r.fixed_abs) + "," + near_text(r.fixed_rel);
}

// Reads a CSV as csv_line writes it, every n 1..1000 in order.
std::string read_csv(const std::string& path, std::vector<Row>& rows) {
  std::ifstream in(path);
  if (!in) return path + ": cannot read";
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    return path + ":1: expected the header '" + std::string(kHeader) + "'";
  rows.assign(brdf::fmt::kNMax + 1, Row{});
  for (int n = brdf::fmt::kNMin; n <= brdf::fmt::kNMax; ++n) {
    const std::string where = path + ":" + std::to_string(n + 1) + ": ";
    if (!std::getline(in, line)) return where + "expected the row of n " + std::to_string(n);
    Row& r = rows[static_cast<size_t>(n)];
    int got = 0;
    char tail = 0;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf,%lf%c", &got, &r.abs, &r.seg, &r.rel,
                    &r.fixed_abs, &r.fixed_rel, &tail) != 6 ||
        got != n)
      return where + "expected 'n,certified_abs,...' of n " + std::to_string(n) + ", got '" + line +
             "'";
  }
  if (std::getline(in, line)) return path + ": expected no row after n 1000";
  return "";
}

}  // namespace

namespace {

// --- The modes ------------------------------------------------------------------

struct Worst {
  double value = -1;
  int n = 0;
  void see(double v, int at) {
    if (v > value) value = v, n = at;
  }
  std::string text() const { return near_text(value) + " at n = " + std::to_string(n); }
};

int write_csv(const std::vector<uint64_t>& table, const std::string& sollya_out,
              const std::string& out, unsigned threads) {
  std::map<int, Row> got;
  int infnorms = 0;
  if (const std::string why = read_sollya(sollya_out, got, infnorms); !why.empty())
    return fail(why);
  if (got.size() != static_cast<size_t>(brdf::fmt::kNMax))
    return fail(sollya_out + ": expected a bound of every n 1..1000, got " +
                std::to_string(got.size()));
  if (const std::string why = brdf::check_writable({out}); !why.empty()) return fail(why);
  std::vector<Row> rows(brdf::fmt::kNMax + 1);
  for (const auto& [n, r] : got) rows[static_cast<size_t>(n)] = r;
  brdf::parallel_for(brdf::fmt::kNMax, threads,
                     [&](size_t i) { fixed_figures(table, static_cast<int>(i) + 1, rows[i + 1]); });
  std::string text = std::string(kHeader) + "\n";
  Worst abs, seg_abs, rel, fixed_abs, fixed_rel;
  for (int n = brdf::fmt::kNMin; n <= brdf::fmt::kNMax; ++n) {
    const Row& r = rows[static_cast<size_t>(n)];
    text += csv_line(n, r) + "\n";
    abs.see(r.abs, n), seg_abs.see(r.seg, n), rel.see(r.rel, n);
    fixed_abs.see(r.fixed_abs, n), fixed_rel.see(r.fixed_rel, n);
  }
  if (const std::string why = brdf::write_files_atomically({{out, text}}); !why.empty())
    return fail(why);
  std::printf("%s: certified abs %s (u < 7.5 only: %s), rel %s; %d pieces by infnorm\n",
              out.c_str(), abs.text().c_str(), seg_abs.text().c_str(), rel.text().c_str(),
              infnorms);
  std::printf("%s: fixed-point, every cos code: abs %s, rel %s\n", out.c_str(),
              fixed_abs.text().c_str(), fixed_rel.text().c_str());
  return 0;
}

// What check finds at one n: empty, or the first broken condition.
constexpr double kFloatSlack = 0x1p-40;  // seg_real's and pow's rounding in double
struct Margins {
  double gap = 0;     // the least of certified + gap - the datapath's error (rel times 0.56)
  double excess = 0;  // the largest (certified - sampled) / certified
};
std::string check_row(const std::vector<uint64_t>& table, int n, const Row& r, Margins& m) {
  const Sampled s = sampled_errors(table, n);
  Row fixed;
  fixed_figures(table, n, fixed);
  const std::string at = "n " + std::to_string(n) + ": ";
  for (auto [name, bound, sampled] : {std::tuple{"certified_abs", r.abs, s.abs},
                                      {"certified_abs_segments", r.seg, s.seg},
                                      {"certified_rel", r.rel, s.rel}})
    if (sampled > bound + kFloatSlack)
      return at + name + " " + up_text(bound) + " below the real model's sampled error " +
             near_text(sampled);
    else if (bound > 0)
      m.excess = std::max(m.excess, (bound - sampled) / bound);
  if (near_text(fixed.fixed_abs) != near_text(r.fixed_abs) ||
      near_text(fixed.fixed_rel) != near_text(r.fixed_rel))
    return at + "fixed_abs, fixed_rel " + near_text(r.fixed_abs) + ", " + near_text(r.fixed_rel) +
           " are not the datapath's " + near_text(fixed.fixed_abs) + ", " +
           near_text(fixed.fixed_rel);
  const double ga = gap_abs(table, n), gr = gap_rel(table, n);
  if (fixed.fixed_abs > r.abs + ga || fixed.fixed_rel > r.rel + gr)
    return at + "the datapath's error " + near_text(fixed.fixed_abs) + " abs, " +
           near_text(fixed.fixed_rel) + " rel exceeds the certified bound plus the gap " +
           near_text(r.abs + ga) + ", " + near_text(r.rel + gr);
  m.gap = std::min(r.abs + ga - fixed.fixed_abs, (r.rel + gr - fixed.fixed_rel) * 0.56);
  return "";
}

// The CSV's rows of the n in Sollya's output agree with those bounds: both
// are supnorm's upper ends at accuracy 2^-20, the CSV's rounded up to 7 digits.
std::string check_agrees(const std::vector<Row>& rows, const std::map<int, Row>& live) {
  constexpr double kAgree = 1e-5;
  for (const auto& [n, l] : live) {
    const Row& r = rows[static_cast<size_t>(n)];
    for (auto [name, a, b] : {std::tuple{"certified_abs", r.abs, l.abs},
                              {"certified_abs_segments", r.seg, l.seg},
                              {"certified_rel", r.rel, l.rel}})
      if (std::fabs(a - b) > kAgree * std::max(a, b))
        return "n " + std::to_string(n) + ": " + name + " " + up_text(a) +
               " disagrees with Sollya's " + up_text(b);
  }
  return "";
}

int check_csv(const std::vector<uint64_t>& table, const std::string& csv,
              const std::string& sollya_out, unsigned threads) {
  std::vector<Row> rows;
  if (const std::string why = read_csv(csv, rows); !why.empty()) return fail(why);
  std::map<int, Row> live;
  int infnorms = 0;
  if (!sollya_out.empty())
    if (const std::string why = read_sollya(sollya_out, live, infnorms); !why.empty())
      return fail(why);
  std::vector<std::string> why(brdf::fmt::kNMax + 1);
  std::vector<Margins> margin(brdf::fmt::kNMax + 1);
  brdf::parallel_for(brdf::fmt::kNMax, threads, [&](size_t i) {
    why[i + 1] = check_row(table, static_cast<int>(i) + 1, rows[i + 1], margin[i + 1]);
  });
  int failed = 0;
  for (const std::string& w : why)
    if (!w.empty() && ++failed <= 5) std::fprintf(stderr, "%s: %s\n", csv.c_str(), w.c_str());
  if (const std::string w = check_agrees(rows, live); !w.empty())
    std::fprintf(stderr, "%s: %s\n", csv.c_str(), w.c_str()), ++failed;
  if (failed > 0) {
    std::fprintf(stderr, "%s: check failed at %d n\n", csv.c_str(), failed);
    return 1;
  }
  Margins least{1, 0};
  for (size_t i = 1; i < margin.size(); ++i)
    least.gap = std::min(least.gap, margin[i].gap),
    least.excess = std::max(least.excess, margin[i].excess);
  std::printf(
      "%s: every n 1..1000: certified >= the real model's sampled error (by at most %.3g %%), "
      "the datapath's error within certified + gap (least margin %s)%s\n",
      csv.c_str(), 100 * least.excess, near_text(least.gap).c_str(),
      live.empty() ? "" : (", " + std::to_string(live.size()) + " n agree with Sollya").c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string rom = BRDF_SEG_ROM_DIR, sollya_out, out, csv;
  std::vector<int> ns;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  brdf::cli::App app{
      "The certified error bound of the segmented quadratic's real model, per n, by Sollya\n"
      "(docs/seg.md, \"The certified bound\").",
      kTool};
  app.exit_codes("0 done, 1 check failed, 2 bad input or usage (nothing written).");
  app.require_subcommand(1);
  app.add_option("--rom", rom, "Directory of the PROM image seg8.hex and its manifest")
      ->capture_default_str();
  brdf::cli::App* gen = app.add_subcommand("sollya", "Writes Sollya's input on stdout");
  brdf::cli::add_n_list(*gen, ns);
  brdf::cli::App* write = app.add_subcommand(
      "csv", "Writes the CSV from Sollya's output of every n and the datapath's figures");
  write->add_option("--sollya-output", sollya_out, "Sollya's output")->required();
  write->add_option("--out", out, "The CSV to write (docs/seg/bound.csv)")->required();
  brdf::cli::add_threads(*write, threads, "Worker threads");
  brdf::cli::App* check = app.add_subcommand("check", "Checks a CSV (docs/seg/bound.csv)");
  check->add_option("--csv", csv, "The CSV to check")->required();
  check->add_option("--sollya-output", sollya_out,
                    "Sollya's output of some n, which the CSV's rows must agree with");
  brdf::cli::add_threads(*check, threads, "Worker threads");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kTool)) return *rc;

  const seg::LoadedSegTable table = seg::load_checked_seg_table(rom);
  if (!table.error.empty()) return fail(table.error);
  if (gen->parsed()) return write_sollya(table.words, ns);
  if (write->parsed()) return write_csv(table.words, sollya_out, out, threads);
  return check_csv(table.words, csv, sollya_out, threads);
}
