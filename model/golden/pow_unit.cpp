#include "brdf/pow_unit.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "brdf/fixed.h"
#include "brdf/prom.h"

namespace brdf::pow {

namespace {

// The two functions the tables hold, and the largest magnitude of their
// second and third derivatives on [x, 1) (both decrease in x).
double log2_fn(double x) { return std::log2(1.0 + x); }
double exp2_fn(double x) { return -std::expm1(-x * M_LN2); }  // 1 - 2^-x

double log2_d2(double x) { return 1.0 / (M_LN2 * (1 + x) * (1 + x)); }
double log2_d3(double x) { return 2.0 / (M_LN2 * (1 + x) * (1 + x) * (1 + x)); }
double exp2_d2(double x) { return M_LN2 * M_LN2 * std::exp2(-x); }
double exp2_d3(double x) { return M_LN2 * M_LN2 * M_LN2 * std::exp2(-x); }

// The interpolation error at u (0 <= u <= 1) of a segment of width h
// starting at x, Lagrange's remainder with the derivative's largest
// magnitude on the segment (at x): the chord (degree 1)
// h^2 max|F''| / 2 * u (1 - u), at most h^2 max|F''| / 8; through both ends
// and the middle (degree 2) h^3 max|F'''| / 6 * |u (u - 1/2) (u - 1)|, at
// most h^3 max|F'''| / (72 sqrt 3).
double fit_bound(int degree, double h, double d2, double d3, double u) {
  return degree == 1 ? h * h * d2 / 2 * u * (1 - u)
                     : h * h * h * d3 / 6 * std::fabs(u * (u - 0.5) * (u - 1));
}
double fit_bound(int degree, double h, double d2, double d3) {
  return degree == 1 ? h * h * d2 / 8 : h * h * h * d3 / (72 * std::sqrt(3.0));
}

// Coefficient and final rounding, in units of 2^-F: degree 1 1/2 (both ends)
// + 1/2 (final); degree 2 adds 1/8 (c2's 1/2 times max x (1 - x)).
double quant_bound(int degree) { return degree == 1 ? 1.0 : 1.125; }

std::vector<uint64_t> make_table(const TableFields& tf, double (*fn)(double), uint64_t top) {
  const int n = tf.depth();
  std::vector<uint64_t> c0(n + 1);
  for (int i = 0; i < n; ++i)
    c0[i] =
        static_cast<uint64_t>(std::llround(std::ldexp(fn(static_cast<double>(i) / n), tf.frac)));
  c0[n] = top;  // F(1) * 2^F, exact
  std::vector<uint64_t> words(n);
  for (int i = 0; i < n; ++i) {
    Segment s;
    s.c0 = c0[i];
    if (tf.degree == 2) {
      const double x0 = static_cast<double>(i) / n, x1 = static_cast<double>(i + 1) / n;
      const double xm = (2.0 * i + 1) / (2.0 * n);
      const double a2 = 2 * (fn(x0) - 2 * fn(xm) + fn(x1));  // <= 0: concave
      s.c2 = static_cast<uint64_t>(std::llround(std::ldexp(-a2, tf.frac)));
    }
    s.c1 = c0[i + 1] - c0[i] + s.c2;
    words[i] = pack(tf, s);
  }
  return words;
}

}  // namespace

const std::vector<PowConfig>& pow_configs() {
  //                                 id      deg S_L F_L  G  S_E F_E latency
  static const std::vector<PowConfig> configs{
      {"lin5", 1, 5, 18, 13, 4, 18, kPowLatency},
      {"quad4", 2, 4, 22, 16, 4, 19, kPowLatency},
      {"quad6", 2, 6, 26, 20, 5, 22, kPowLatency},
  };
  return configs;
}

const PowConfig* find_pow_config(const std::string& id) {
  for (const PowConfig& c : pow_configs())
    if (id == c.id) return &c;
  return nullptr;
}

std::vector<PowConfig> pow_configs_named(const std::string& which, std::string& error) {
  std::vector<PowConfig> named;
  std::string ids;
  for (const PowConfig& c : pow_configs()) {
    if (which == "all" || which == c.id) named.push_back(c);
    ids += std::string(" ") + c.id;
  }
  if (named.empty()) error = "--pow: no configuration '" + which + "'; expected all or" + ids;
  return named;
}

int l_bits(const PowConfig& cfg) { return kLzBits + cfg.log2_frac; }
int p_bits(const PowConfig& cfg) { return 14 + cfg.log2_frac; }
int q_bits(const PowConfig& cfg) { return 14 + cfg.exp2_in_frac; }
int m_bits(const PowConfig& cfg) { return 1 + cfg.exp2_frac; }

std::string check_pow_config(const PowConfig& cfg) {
  const std::string id = std::string(cfg.id) + ": ";
  if (cfg.degree != 1 && cfg.degree != 2)
    return id + "degree: expected 1 or 2, got " + std::to_string(cfg.degree);
  if (cfg.log2_index < 2 || cfg.log2_index > 12)
    return id + "log2_index: expected 2..12, got " + std::to_string(cfg.log2_index);
  if (cfg.exp2_index < 2 || cfg.exp2_index > 12)
    return id + "exp2_index: expected 2..12, got " + std::to_string(cfg.exp2_index);
  // G < F_L: P is rounded to G bits; G > S_E: some bits to interpolate on.
  if (cfg.exp2_in_frac <= cfg.exp2_index || cfg.exp2_in_frac >= cfg.log2_frac)
    return id + "exp2_in_frac: expected exp2_index < G < log2_frac, got " +
           std::to_string(cfg.exp2_in_frac);
  // F_E >= 18: the output shift F_E + I - 16 is at least 2 for I = 0 (the
  // RTL keeps one bit of m below the output LSB and drops at least one).
  if (cfg.exp2_frac < fmt::kOutFrac + 2 || cfg.exp2_frac > 30)
    return id + "exp2_frac: expected 18..30, got " + std::to_string(cfg.exp2_frac);
  if (cfg.log2_frac < 2 * cfg.log2_index + 2 || cfg.log2_frac > 30)
    return id + "log2_frac: expected 2 log2_index + 2 .. 30, got " + std::to_string(cfg.log2_frac);
  if (cfg.exp2_frac < 2 * cfg.exp2_index + 3)
    return id + "exp2_frac: expected at least 2 exp2_index + 3, got " +
           std::to_string(cfg.exp2_frac);
  if (log2_fields(cfg).word_bits() > 64 || exp2_fields(cfg).word_bits() > 64)
    return id + "a table word is wider than 64 bits";
  if (cfg.latency != kPowLatency)
    return id + "latency: the RTL's is " + std::to_string(kPowLatency);
  return {};
}

PowTables pow_tables(const PowConfig& cfg) {
  const TableFields lf = log2_fields(cfg), ef = exp2_fields(cfg);
  return {make_table(lf, log2_fn, uint64_t{1} << lf.frac),         // log2(2) = 1
          make_table(ef, exp2_fn, uint64_t{1} << (ef.frac - 1))};  // 1 - 2^-1 = 1/2
}

std::string check_pow_tables(const PowConfig& cfg, const PowTables& t) {
  const struct {
    const char* name;
    TableFields tf;
    const std::vector<uint64_t>& words;
  } tables[] = {{"log2", log2_fields(cfg), t.log2}, {"exp2", exp2_fields(cfg), t.exp2}};
  for (const auto& [name, tf, words] : tables) {
    const std::string what = std::string(cfg.id) + " " + name + " table";
    if (words.size() != static_cast<size_t>(tf.depth()))
      return what + ": " + std::to_string(words.size()) + " words; expected " +
             std::to_string(tf.depth());
    for (int i = 0; i < tf.depth(); ++i) {
      if (words[i] >> tf.word_bits() != 0 && tf.word_bits() < 64)
        return what + ": segment " + std::to_string(i) + " wider than " +
               std::to_string(tf.word_bits()) + " bits";
      const Segment s = unpack(tf, words[i]);
      if (pack(tf, s) != words[i])
        return what + ": segment " + std::to_string(i) + ": a coefficient overflows its field";
      if (s.c1 < 2 * s.c2)
        return what + ": segment " + std::to_string(i) + ": c1 < 2 c2, not monotonic";
    }
  }
  return {};
}

PowEvaluator::PowEvaluator(const PowConfig& cfg, PowTables tables)
    : cfg_(cfg),
      t_(std::move(tables)),
      exp2_(exp2_fields(cfg)),
      g_mask_(detail::mask(cfg.exp2_in_frac)),
      r_mask_(detail::mask(exp2_.rem)),
      m_one_(uint64_t{1} << cfg.exp2_frac),
      l_(fmt::kCosOne + 1) {
  for (uint32_t c = 0; c <= static_cast<uint32_t>(fmt::kCosOne); ++c)
    l_[c] = log2_stage(cfg_, t_.log2, normalise(c));
  for (const uint64_t w : t_.exp2) seg_.push_back(unpack(exp2_, w));
}

double log2_error_bound(const PowConfig& cfg, uint32_t f) {
  const TableFields tf = log2_fields(cfg);
  const double h = std::ldexp(1.0, -tf.index);
  const double x0 = std::ldexp(static_cast<double>(f >> tf.rem), -tf.index);
  const double u = std::ldexp(static_cast<double>(f & ((1u << tf.rem) - 1)), -tf.rem);
  return fit_bound(tf.degree, h, log2_d2(x0), log2_d3(x0), u) +
         std::ldexp(quant_bound(tf.degree), -tf.frac);
}

double log2_error_bound(const PowConfig& cfg) {
  const TableFields tf = log2_fields(cfg);
  return fit_bound(tf.degree, std::ldexp(1.0, -tf.index), log2_d2(0), log2_d3(0)) +
         std::ldexp(quant_bound(tf.degree), -tf.frac);
}

double exp2_error_bound(const PowConfig& cfg) {
  const TableFields tf = exp2_fields(cfg);
  const double h = std::ldexp(1.0, -tf.index);
  return fit_bound(tf.degree, h, exp2_d2(0), exp2_d3(0)) +
         std::ldexp(quant_bound(tf.degree), -tf.frac);
}

double error_bound_lsb(const PowConfig& cfg, uint32_t c, int n) {
  const double t = std::ldexp(static_cast<double>(c), -fmt::kCosFrac);
  const double z = std::pow(t, n);
  const double ep = std::ldexp(1.0, -(cfg.exp2_in_frac + 1));
  const double el = log2_error_bound(cfg, normalise(c).f);
  return 0.5 +
         std::ldexp(z * std::expm1((n * el + ep) * M_LN2) + exp2_error_bound(cfg), fmt::kOutFrac);
}

double error_bound_lsb(const PowConfig& cfg, int n) {
  double worst = 0;
  for (uint32_t c = 1; c <= static_cast<uint32_t>(fmt::kCosOne); ++c)
    worst = std::max(worst, error_bound_lsb(cfg, c, n));
  return worst;
}

double error_bound_lsb(const PowConfig& cfg) {
  double worst = 0;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) worst = std::max(worst, error_bound_lsb(cfg, n));
  return worst;
}

}  // namespace brdf::pow
