#include "brdf/methods.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "brdf/coeff.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/shading.h"

namespace brdf::methods {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kOne = fmt::kOutOne;  // 1.0 in UQ1.16, also the largest c

double saturate(double t) { return std::clamp(t, 0.0, 1.0); }

// round(v * 2^frac), half up, for v >= 0.
uint64_t round_to(double v, int frac) {
  return static_cast<uint64_t>(std::floor(std::ldexp(v, frac) + 0.5));
}

uint32_t squarings(uint32_t y, int stages) {
  for (int i = 0; i < stages; ++i) y = fixed::square_stage(y);
  return y;
}

int log2_of(int k) {
  int m = 0;
  while ((1 << m) < k) ++m;
  if ((1 << m) != k) throw std::invalid_argument("[4]: k must be a power of two");
  return m;
}

}  // namespace

double pow_double(double t, double n) { return ideal_spec(t, n); }

uint32_t pow_fixed(uint32_t c, int n) {
  return static_cast<uint32_t>(
      round_to(ideal_spec(std::ldexp(c, -fmt::kCosFrac), n), fmt::kOutFrac));
}

uint32_t log2_unit(uint32_t c) {
  return static_cast<uint32_t>(round_to(-std::log2(std::ldexp(c, -fmt::kCosFrac)), kLog2Frac));
}

uint32_t exp2_log2_from_log(uint32_t log2_word, int n) {
  const uint64_t p = uint64_t{log2_word} * static_cast<uint64_t>(n);  // < 2^39: exact in double
  return static_cast<uint32_t>(
      std::floor(std::exp2(fmt::kOutFrac - std::ldexp(static_cast<double>(p), -kLog2Frac)) + 0.5));
}

uint32_t exp2_log2_fixed(uint32_t c, int n) {
  return c == 0 ? 0u : exp2_log2_from_log(log2_unit(c), n);
}

double exp2_log2_double(double t, double n) {
  const double ts = saturate(t);
  return ts == 0.0 ? 0.0 : std::exp2(n * std::log2(ts));
}

double exp2_log2_bound_lsb(int n) {
  return 0.5 + std::ldexp(std::exp2(std::ldexp(n, -(kLog2Frac + 1))) - 1.0, fmt::kOutFrac);
}

double schlick_double(double t, double n) {
  const double ts = saturate(t);
  return ts / (n - n * ts + ts);
}

uint32_t schlick_fixed(uint32_t c, int n) {
  const uint64_t d = static_cast<uint64_t>(n) * (kOne - c) + c;
  return static_cast<uint32_t>(((uint64_t{c} << (fmt::kOutFrac + 1)) + d) / (2 * d));
}

double lyon_double(double t, double n, int k) {
  const double b = std::max(0.0, 1.0 - n * (1.0 - saturate(t)) / (1 << k));
  double y = b;
  for (int i = 0; i < k; ++i) y *= y;
  return y;
}

uint32_t lyon_fixed(uint32_t c, int n, int k) {
  const uint64_t p = static_cast<uint64_t>(n) * (kOne - c);
  const uint64_t r = k == 0 ? p : (p + (uint64_t{1} << (k - 1))) >> k;
  const uint32_t b = r >= kOne ? 0u : static_cast<uint32_t>(kOne - r);
  return squarings(b, k);
}

int lyon_k_of_n(int n) {
  int k = 0;
  while (k < kMaxSquarings && (2 << k) <= n) ++k;
  return k;
}

double lyon_bound_lsb(int k) { return k == 0 ? 0.0 : static_cast<double>(1 << k) - 0.5; }

uint32_t acos_unit(uint32_t c) {
  return static_cast<uint32_t>(round_to(std::acos(std::ldexp(c, -fmt::kCosFrac)), kAngleFrac));
}

uint32_t ref4_scale(int n, int k) {
  return static_cast<uint32_t>(round_to(std::sqrt(static_cast<double>(n) / k), kScaleFrac));
}

uint32_t ref4_from_angle(uint32_t gamma, uint32_t scale, int k) {
  const uint64_t half = uint64_t{1} << (kScaleFrac - 1);
  const uint64_t theta = (uint64_t{gamma} * scale + half) >> kScaleFrac;  // UQ6.20
  const uint64_t half_pi = static_cast<uint64_t>(std::ceil(std::ldexp(kPi / 2, kAngleFrac)));
  const uint32_t u =
      theta >= half_pi
          ? 0u
          : static_cast<uint32_t>(round_to(
                std::cos(std::ldexp(static_cast<double>(theta), -kAngleFrac)), fmt::kOutFrac));
  return squarings(u, log2_of(k));
}

uint32_t ref4_fixed(uint32_t c, int n, int k) {
  return ref4_from_angle(acos_unit(c), ref4_scale(n, k), k);
}

double ref4_double(double t, double n, int k) {
  const double theta = std::sqrt(n / k) * std::acos(saturate(t));
  if (theta >= kPi / 2) return 0.0;
  return std::pow(std::cos(theta), k);
}

int ref4_k_of_n(int n) {
  int k = 1;
  while (k < 8 && 2 * k <= n) k *= 2;
  return k;
}

double ref4_bound_lsb(int n, int k) {
  const double p = static_cast<double>(1 << log2_of(k));
  const double s = std::ldexp(ref4_scale(n, k), -kScaleFrac);
  const double e0 = 0.5 + kPi / 4 + (s + 1.0) / 32.0;
  return p * e0 + (p - 1.0) / 2.0;
}

std::vector<uint32_t> shine_table(int n) {
  std::vector<uint32_t> t(1u << kTableIndexBits);
  for (size_t i = 0; i < t.size(); ++i)
    t[i] = static_cast<uint32_t>(
        round_to(ideal_spec(std::ldexp(i, -kTableIndexBits), n), fmt::kOutFrac));
  return t;
}

uint32_t table_fixed(uint32_t c, const std::vector<uint32_t>& table) {
  constexpr int kWeightBits = fmt::kCosFrac - kTableIndexBits;
  const uint32_t i = c >> kWeightBits, f = c & ((1u << kWeightBits) - 1);
  if (i >= table.size()) return kOne;  // c = 1.0
  const uint32_t lo = table[i], hi = i + 1 < table.size() ? table[i + 1] : kOne;
  return lo + (((hi - lo) * f + (1u << (kWeightBits - 1))) >> kWeightBits);
}

double table_double(double t, double n) {
  const double ts = saturate(t);
  if (ts >= 1.0) return 1.0;
  const double size = 1 << kTableIndexBits;
  const double i = std::floor(ts * size), f = ts * size - i;
  const double lo = ideal_spec(i / size, n), hi = ideal_spec((i + 1) / size, n);
  return lo + f * (hi - lo);
}

namespace {

// The block with k squarings at the plan's a(n) and j(n); k = 0 is the paper's.
Method quadratic_method(const SquaringsPlan& plan, const PromFormat& f) {
  const int k = plan.k;
  auto fits = std::make_shared<const std::vector<SquaringsFit>>(plan.per_n);
  const std::string stages =
      k == 0 ? "" : " + " + std::to_string(k) + " squaring" + (k > 1 ? "s" : "");
  return {k == 0 ? "paper" : "squarings_k" + std::to_string(k),
          k == 0 ? "quadratic (the paper)" : "quadratic" + stages,
          k == 0 ? "PROM 1024x" + std::to_string(f.word_bits) +
                       ", 2 multipliers, 2 adders; latency " + std::to_string(fmt::kLatency)
                 : "PROM 1024x" + std::to_string(squarings_word_bits(k, f)) + ", " +
                       std::to_string(2 + k) + " multipliers (" + std::to_string(k) + " squarer" +
                       (k > 1 ? "s" : "") + " 17x17), 2 adders; latency " +
                       std::to_string(fmt::kLatency + k),
          [k, fits, f](int n) {
            const SquaringsFit& fit = fits->at(n);
            if (fit.n != n)
              throw std::invalid_argument("comparison_methods: n = " + std::to_string(n) +
                                          " not planned");
            const uint32_t word = squarings_word(k, fit, f);
            return MethodAtN{
                [a = fit.a, j = fit.j](double t) { return squared_quadratic(t, a, j); },
                [k, word, f](uint32_t c) {
                  return fixed::spec_squarings(k, word, c, f.word_bits, f.frac_bits);
                },
                fixed::squarings_error_bound_lsb(fit.j, f.frac_bits)};
          }};
}

// The general units: pow, exp2 of a log2, Schlick's division.
void add_general_methods(std::vector<Method>& m) {
  m.push_back({"pow", "exact pow", "a general power unit (reference)", [](int n) {
                 return MethodAtN{[n](double t) { return pow_double(t, n); },
                                  [n](uint32_t c) { return pow_fixed(c, n); }, kPowBoundLsb};
               }});
  auto logs = std::make_shared<std::vector<uint32_t>>(kOne + 1);
  for (uint32_t c = 1; c <= kOne; ++c) (*logs)[c] = log2_unit(c);
  m.push_back({"exp2_log2", "exp2(n log2 cos)",
               "log2 unit 17->29 bits, multiplier 10x29, exp2 unit 39->17 bits", [logs](int n) {
                 return MethodAtN{[n](double t) { return exp2_log2_double(t, n); },
                                  [n, logs](uint32_t c) {
                                    return c == 0 ? 0u : exp2_log2_from_log((*logs)[c], n);
                                  },
                                  exp2_log2_bound_lsb(n)};
               }});
  m.push_back({"schlick", "Schlick t/(n - n t + t)", "multiplier 10x17, adder, divider 34/27 bits",
               [](int n) {
                 return MethodAtN{[n](double t) { return schlick_double(t, n); },
                                  [n](uint32_t c) { return schlick_fixed(c, n); },
                                  kSchlickBoundLsb};
               }});
}

// Lyon's approximation with k = 1 .. 3 squarers, and with k chosen per n.
void add_lyon_methods(std::vector<Method>& m) {
  for (int k = 1; k <= kMaxSquarings; ++k) {
    m.push_back(
        {"lyon_k" + std::to_string(k),
         "Lyon (1 - n(1-t)/" + std::to_string(1 << k) + ")^" + std::to_string(1 << k),
         "multiplier 10x17, " + std::to_string(k) + " squarer" + (k > 1 ? "s" : "") + " 17x17",
         [k](int n) {
           return MethodAtN{[n, k](double t) { return lyon_double(t, n, k); },
                            [n, k](uint32_t c) { return lyon_fixed(c, n, k); }, lyon_bound_lsb(k)};
         }});
  }
  m.push_back({"lyon_per_n", "Lyon, 2^k <= n per n (k <= 3)",
               "multiplier 10x17, 3 squarers 17x17 (bypassed per n)", [](int n) {
                 const int k = lyon_k_of_n(n);
                 return MethodAtN{[n, k](double t) { return lyon_double(t, n, k); },
                                  [n, k](uint32_t c) { return lyon_fixed(c, n, k); },
                                  lyon_bound_lsb(k)};
               }});
}

// Reference [4]'s angle scaling with k = 2, 4, 8, and with k chosen per n.
void add_ref4_methods(std::vector<Method>& m) {
  auto angles = std::make_shared<std::vector<uint32_t>>(kOne + 1);
  for (uint32_t c = 0; c <= kOne; ++c) (*angles)[c] = acos_unit(c);
  for (int k : {2, 4, 8}) {
    const int m2 = log2_of(k);
    m.push_back({"ref4_k" + std::to_string(k),
                 "[4] cos^" + std::to_string(k) + "(sqrt(n/" + std::to_string(k) + ") acos t)",
                 "arccos unit 17->21 bits, PROM 1024x21, multiplier 21x21, cos unit 26->17 bits, " +
                     std::to_string(m2) + " squarer" + (m2 > 1 ? "s" : ""),
                 [k, angles](int n) {
                   const uint32_t s = ref4_scale(n, k);
                   return MethodAtN{
                       [n, k](double t) { return ref4_double(t, n, k); },
                       [k, s, angles](uint32_t c) { return ref4_from_angle((*angles)[c], s, k); },
                       ref4_bound_lsb(n, k)};
                 }});
  }
  m.push_back({"ref4_per_n", "[4], k = 1, 2, 4, 8 <= n per n",
               "arccos unit 17->21 bits, PROM 1024x21, multiplier 21x21, cos unit 26->17 bits, "
               "3 squarers (bypassed per n)",
               [angles](int n) {
                 const int k = ref4_k_of_n(n);
                 const uint32_t s = ref4_scale(n, k);
                 return MethodAtN{
                     [n, k](double t) { return ref4_double(t, n, k); },
                     [k, s, angles](uint32_t c) { return ref4_from_angle((*angles)[c], s, k); },
                     ref4_bound_lsb(n, k)};
               }});
}

}  // namespace

std::vector<Method> comparison_methods(const std::vector<SquaringsPlan>& plans,
                                       const PromFormat& f) {
  std::vector<Method> m;
  for (const SquaringsPlan& plan : plans) m.push_back(quadratic_method(plan, f));
  add_general_methods(m);
  add_lyon_methods(m);
  add_ref4_methods(m);
  m.push_back({"table256", "256-entry table + linear interpolation",
               "table 256x16 per n (rebuilt when n changes), multiplier 16x8, adder", [](int n) {
                 auto table = std::make_shared<const std::vector<uint32_t>>(shine_table(n));
                 return MethodAtN{[n](double t) { return table_double(t, n); },
                                  [table](uint32_t c) { return table_fixed(c, *table); },
                                  kTableBoundLsb};
               }});
  return m;
}

}  // namespace brdf::methods
