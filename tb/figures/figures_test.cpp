// The accuracy knob and the other methods: k = 0 is the paper bit for bit,
// the fitted tables give the figures docs/accuracy.md states, the exact
// cases are exact, every fixed-point version stays within its documented
// bound of its double version and is monotonic, and a perturbed table word
// is caught.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "brdf/accuracy.h"
#include "brdf/coeff.h"
#include "brdf/error_sweep.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/methods.h"
#include "brdf/prom.h"
#include "brdf/shading.h"
#include "brdf/squarings.h"

namespace fx = brdf::fixed;
namespace fmt = brdf::fmt;
namespace mt = brdf::methods;

namespace {

constexpr uint32_t kOne = fmt::kOutOne;

// The worst figures of a plan over n = 1..1000.
struct PlanWorst {
  double rel = 0.0, abs = 0.0;
  int rel_n = 0;
};
PlanWorst worst_of(const brdf::SquaringsPlan& p, int n_hi = fmt::kNMax) {
  PlanWorst w;
  for (int n = fmt::kNMin; n <= n_hi; ++n) {
    const brdf::ErrorFigures& e = p.per_n[n].errors;
    if (e.worst_rel > w.rel) w.rel = e.worst_rel, w.rel_n = n;
    w.abs = std::max(w.abs, e.worst_abs);
  }
  return w;
}

// The bit-exact datapath of a k-stage table at n over every code, against
// t^n and against the double model with the plan's a and j.
brdf::CodeFigures measure(const brdf::SquaringsPlan& plan, const std::vector<uint32_t>& table,
                          int n, const std::vector<double>& ideal) {
  const brdf::SquaringsFit& fit = plan.per_n[n];
  return brdf::code_errors(
      ideal, [&](uint32_t c) { return fx::spec_squarings(plan.k, table[n], c); },
      [&](double t) { return brdf::squared_quadratic(t, fit.a, fit.j); });
}

// The checks docs/accuracy.md promises for a table, at the n given: the
// fixed point within its bound of the double model and monotonic, and the
// worst relative error where t^n >= 0.56 at most `goal`. Empty when all
// hold, else the first failure.
std::string check_table(const brdf::SquaringsPlan& plan, const std::vector<uint32_t>& table,
                        const std::vector<int>& ns, double goal) {
  for (const int n : ns) {
    const brdf::CodeFigures f = measure(plan, table, n, brdf::ideal_at_codes(n));
    const double bound = fx::squarings_error_bound_lsb(plan.per_n[n].j);
    if (f.max_dev_lsb > bound)
      return "n=" + std::to_string(n) + ": " + std::to_string(f.max_dev_lsb) +
             " LSB from the double model, bound " + std::to_string(bound);
    if (!f.monotonic) return "n=" + std::to_string(n) + ": not monotonic";
    if (f.errors.worst_rel > goal)
      return "n=" + std::to_string(n) + ": worst relative error " +
             std::to_string(f.errors.worst_rel) + " above " + std::to_string(goal);
  }
  return {};
}

}  // namespace

TEST_CASE("k = 0 is the paper: a(n) by formula (7), and the rounded quadratic") {
  // The image: round(a(n) 2^f) at address n, a(1) at 0 and a(1000) above
  // 1000, written out here rather than through prom_table().
  for (const brdf::PromFormat f : {brdf::PromFormat{}, brdf::PromFormat{28, 18}}) {
    const std::vector<uint32_t> words = brdf::prom_table_squarings(0, f);
    REQUIRE(words.size() == static_cast<size_t>(fmt::kPromDepth));
    for (int address = 0; address < fmt::kPromDepth; ++address) {
      const int n = address < fmt::kNMin ? fmt::kNMin : std::min(address, fmt::kNMax);
      const double want = std::floor(std::ldexp(brdf::a_of_n(n), f.frac_bits) + 0.5);
      if (words[address] != static_cast<uint32_t>(want))
        FAIL("frac_bits " << f.frac_bits << " address " << address << ": " << words[address]
                          << ", expected " << want);
    }
  }
  // The datapath: a t^2 + (1 - a) t with a = w / 2^14, t = c / 2^16, in
  // exact integers scaled by 2^46, rounded half up at 2^30 and clamped at 0.
  const std::vector<uint32_t> prom = brdf::prom_table_squarings(0);
  for (int n = 0; n < fmt::kPromDepth; ++n) {
    // Every code for a few n, the in-range codes for every n.
    const uint32_t last = n % 97 == 0 ? (1u << fmt::kCosBits) - 1 : kOne;
    const __int128 w = prom[n];
    for (uint32_t cos = 0; cos <= last; ++cos) {
      const int32_t code = cos >= (1u << (fmt::kCosBits - 1)) ? -1 : static_cast<int32_t>(cos);
      const __int128 c = code <= 0 ? 0 : std::min<int32_t>(code, fmt::kCosOne);
      const __int128 one_a = __int128{1} << fmt::kAFracDefault;  // 1.0 in a's format
      const __int128 exact = w * c * c + (one_a - w) * c * (__int128{1} << fmt::kCosFrac);
      constexpr int kShift = fmt::kAFracDefault + fmt::kCosFrac;  // 2^46 down to 2^16
      const __int128 half_up = exact + (__int128{1} << (kShift - 1));
      const uint32_t want = half_up < 0 ? 0u : static_cast<uint32_t>(half_up >> kShift);
      if (fx::spec_squarings(0, prom[n], cos) != want) {
        FAIL("n=" << n << " cos=" << cos << ": " << fx::spec_squarings(0, prom[n], cos)
                  << ", expected " << want);
      }
    }
  }
  // And the plan of k = 0 is formula (7) with the double model's figures.
  const brdf::SquaringsPlan p0 = brdf::plan_squarings(0, brdf::fit_all_squarings(0));
  for (int n : {1, 2, 100, 1000}) {
    CHECK(p0.per_n[n].j == 0);
    CHECK(p0.per_n[n].a == brdf::a_of_n(n));
    CHECK(brdf::squarings_word(0, p0.per_n[n]) == prom[n]);
  }
}

TEST_CASE("a squaring stage rounds y^2 to nearest and keeps 0 and 1.0") {
  CHECK(fx::square_stage(0) == 0);
  CHECK(fx::square_stage(kOne) == kOne);
  CHECK(fx::square_stage(kOne - 1) == kOne - 2);
  CHECK(fx::square_stage(kOne / 2) == kOne / 4);
  uint32_t prev = 0;
  for (uint64_t y = 0; y <= kOne; ++y) {
    // floor(y^2 / 2^16 + 1/2), from the formula in wider integers.
    const uint64_t want = (2 * y * y + kOne) / (2 * uint64_t{kOne});
    const uint32_t got = fx::square_stage(static_cast<uint32_t>(y));
    if (got != want || got < prev) FAIL("y=" << y << " got " << got << " want " << want);
    prev = got;
  }
}

TEST_CASE("the PROM word packs a below and j above it") {
  // k, the bits of j, the bits of the word.
  const int bits[][3] = {{0, 0, 24}, {1, 1, 25}, {2, 2, 26}, {3, 2, 26}};
  for (const auto& [k, j_bits, word_bits] : bits) {
    CAPTURE(k);
    CHECK(brdf::squarings_j_bits(k) == j_bits);
    CHECK(brdf::squarings_word_bits(k) == word_bits);
  }
  const uint32_t w = 3u << 24 | 0x123456u;
  CHECK(fx::squarings_a(w) == 0x123456u);
  CHECK(fx::squarings_j(w, 3) == 3u);
  CHECK(fx::squarings_j(w, 1) == 1u);  // k = 1 reads one bit
  CHECK(fx::squarings_j(w, 0) == 0u);
  brdf::SquaringsFit fit;
  fit.n = 77, fit.j = 2, fit.a = 1.5;
  CHECK(brdf::squarings_word(2, fit) == (2u << 24 | 24576u));
  CHECK(brdf::squarings_word(0, fit) == 24576u);
  fit.a = 1024.0;  // does not fit UQ10.14
  CHECK_THROWS_AS(brdf::squarings_word(2, fit), std::logic_error);

  // j bypasses the stages after the j-th: a = 1 with j squarings is round(c^2)
  // squared j more times; a j field above k squares in every stage.
  for (uint32_t c : {0u, 1u, 12345u, 40000u, 65535u, kOne}) {
    const uint32_t sq = fx::spec(1u << 14, c);
    CHECK(fx::spec_squarings(3, 0u << 24 | 1u << 14, c) == sq);
    CHECK(fx::spec_squarings(3, 2u << 24 | 1u << 14, c) == fx::square_stage(fx::square_stage(sq)));
    CHECK(fx::spec_squarings(2, 3u << 24 | 1u << 14, c) == fx::square_stage(fx::square_stage(sq)));
  }
}

TEST_CASE("check_squarings_format refuses what the word cannot hold") {
  CHECK(brdf::check_squarings_format(0, {}).empty());
  CHECK(brdf::check_squarings_format(3, {}).empty());
  CHECK(brdf::check_squarings_format(4, {}) == "squarings: expected 0..3, got 4");
  CHECK(brdf::check_squarings_format(-1, {}) == "squarings: expected 0..3, got -1");
  CHECK(brdf::check_squarings_format(3, {30, 20}) ==
        "word_bits: 30 bits of a and 2 of j exceed 31");
  CHECK(brdf::check_squarings_format(1, {30, 20}).empty());
  CHECK_FALSE(brdf::check_squarings_format(1, {20, 14}).empty());  // a(1000) needs 10 integer bits
}

TEST_CASE("the fitted tables reproduce the paper's figures within 5 percent") {
  const brdf::SquaringsFits fits = brdf::fit_all_squarings();
  // k = 0: the paper's claim, <= 4 % for n in (1, 512], worst 3.15 % at 512.
  const PlanWorst w0 = worst_of(brdf::plan_squarings(0, fits), 512);
  CHECK(w0.rel < 0.04);
  CHECK(w0.rel_n == 512);
  CHECK(w0.rel == Approx(0.0315).epsilon(0.005));

  // The figures stated in docs/accuracy.md: per-n j <= k over n = 1..1000 (worst relative above
  // 0.56 / worst absolute), and the large-n limit (here n = 1000).
  struct Stated {
    int k;
    double rel, abs, rel_limit, abs_limit;
  };
  for (const Stated s :
       {Stated{1, 0.0146, 0.13, 0.015, 0.13}, Stated{2, 0.0071, 0.059, 0.0074, 0.057},
        Stated{3, 0.0034, 0.028, 0.0036, 0.027}}) {
    INFO("k = " << s.k);
    const brdf::SquaringsPlan p = brdf::plan_squarings(s.k, fits);
    const PlanWorst w = worst_of(p);
    CHECK(w.rel == Approx(s.rel).epsilon(0.05));
    CHECK(w.abs == Approx(s.abs).epsilon(0.05));
    CHECK(p.per_n[1000].errors.worst_rel == Approx(s.rel_limit).epsilon(0.05));
    CHECK(p.per_n[1000].errors.worst_abs == Approx(s.abs_limit).epsilon(0.05));
    // Each squaring at least 1.9 times better than one fewer, at large n.
    const brdf::SquaringsPlan fewer = brdf::plan_squarings(s.k - 1, fits);
    CHECK(w.rel * 1.9 < worst_of(fewer).rel);
    // The a of every n fits the paper's UQ10.14 word.
    CHECK_NOTHROW(brdf::prom_table_squarings(p));
  }
  // The goals: one squaring beats the paper on both figures; three give
  // <= 0.5 % for every n <= 1000.
  const PlanWorst w1 = worst_of(brdf::plan_squarings(1, fits));
  const PlanWorst paper = worst_of(brdf::plan_squarings(0, fits));
  CHECK(w1.rel < paper.rel);
  CHECK(w1.abs < paper.abs);
  CHECK(worst_of(brdf::plan_squarings(3, fits)).rel <= 0.005);
}

TEST_CASE("n = 2^(j+1) and n = 2^j are exact with j squarings") {
  const brdf::SquaringsPlan p3 = brdf::plan_squarings(3, brdf::fit_all_squarings());
  for (int j = 0; j <= brdf::kMaxSquarings; ++j) {
    INFO("j = " << j);
    const int n = 2 << j;
    const brdf::SquaringsFit f = brdf::fit_squarings(n, j);
    CHECK(f.a == Approx(1.0).margin(1e-9));  // the quadratic is t^2
    CHECK(f.errors.worst_rel < 1e-9);
    CHECK(f.errors.worst_abs < 1e-9);
    CHECK(brdf::squarings_word(3, f) == (static_cast<uint32_t>(j) << 24 | 1u << 14));
    const brdf::SquaringsFit g = brdf::fit_squarings(n / 2, j);
    CHECK(g.a == Approx(0.0).margin(1e-12));  // t itself, squared j times
    CHECK(brdf::squarings_word(3, g) == static_cast<uint32_t>(j) << 24);
    CHECK(g.errors.worst_rel < 1e-9);
    // The plan of k = 3 takes the fewer stages of the two exact ways.
    CHECK(p3.per_n[n].j == j);
    CHECK(p3.per_n[n].errors.worst_rel < 1e-9);
    // The fixed point is t^n within the bound, and the same bits either way.
    const uint32_t word = brdf::squarings_word(3, p3.per_n[n]);
    for (uint32_t c = 0; c <= kOne; ++c) {
      const double exact = std::ldexp(std::pow(std::ldexp(c, -16), n), 16);
      const uint32_t got = fx::spec_squarings(3, word, c);
      if (std::fabs(got - exact) > fx::squarings_error_bound_lsb(j)) FAIL("c=" << c);
      if (j < brdf::kMaxSquarings &&
          got != fx::spec_squarings(3, static_cast<uint32_t>(j + 1) << 24, c))
        FAIL("a = 0 with j + 1 squarings differs at c=" << c);
    }
  }
}

TEST_CASE("the squarings datapath is monotonic, within its bound, and meets the goals") {
  const brdf::SquaringsFits fits = brdf::fit_all_squarings();
  std::vector<brdf::SquaringsPlan> plans;
  std::vector<std::vector<uint32_t>> tables;
  for (int k = 0; k <= brdf::kMaxSquarings; ++k) {
    plans.push_back(brdf::plan_squarings(k, fits));
    tables.push_back(brdf::prom_table_squarings(plans.back()));
  }
  std::vector<double> rel(4), abs(4), dev_rel(4);
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) {
    const std::vector<double> ideal = brdf::ideal_at_codes(n);
    for (int k = 1; k <= brdf::kMaxSquarings; ++k) {
      const brdf::CodeFigures f = measure(plans[k], tables[k], n, ideal);
      const double bound = fx::squarings_error_bound_lsb(plans[k].per_n[n].j);
      if (!f.monotonic) FAIL("k=" << k << " n=" << n << " falls after code " << f.first_drop);
      if (f.max_dev_lsb > bound) FAIL("k=" << k << " n=" << n << " dev " << f.max_dev_lsb);
      rel[k] = std::max(rel[k], f.errors.worst_rel);
      abs[k] = std::max(abs[k], f.errors.worst_abs);
      dev_rel[k] =
          std::max(dev_rel[k], std::fabs(f.errors.worst_rel - plans[k].per_n[n].errors.worst_rel));
    }
  }
  // The fixed point departs from the double model by at most its bound
  // relative to the ordinate (11.5 LSB / 0.56 for j = 3).
  for (int k = 1; k <= brdf::kMaxSquarings; ++k) {
    INFO("k = " << k);
    CHECK(dev_rel[k] <= std::ldexp(fx::squarings_error_bound_lsb(k), -16) / brdf::kPaperOrdinate);
  }
  const PlanWorst paper = worst_of(plans[0]);
  CHECK(rel[1] < paper.rel);
  CHECK(abs[1] < paper.abs);
  CHECK(rel[3] <= 0.005);
}

TEST_CASE("a perturbed table word changes the measured figure and is caught") {
  const brdf::SquaringsFits fits = brdf::fit_all_squarings();
  const brdf::SquaringsPlan p3 = brdf::plan_squarings(3, fits);
  const std::vector<uint32_t> good = brdf::prom_table_squarings(p3);
  const std::vector<int> ns = {1, 3, 300, 1000};
  REQUIRE(check_table(p3, good, ns, 0.005).empty());

  // Bit 8 of a at n = 300 (a = 36.1, off by 2^-6): within the goal, but
  // beyond the fixed point's bound from the double model.
  std::vector<uint32_t> bad = good;
  bad[300] ^= 1u << 8;
  const std::vector<double> ideal = brdf::ideal_at_codes(300);
  CHECK(measure(p3, bad, 300, ideal).errors.worst_rel !=
        measure(p3, good, 300, ideal).errors.worst_rel);
  CHECK(check_table(p3, bad, ns, 0.005).rfind("n=300: ", 0) == 0);

  // j at n = 1000 one stage short: within the bound of its own double model
  // no more (the plan says j = 3), and beyond the goal.
  bad = good;
  bad[1000] = (good[1000] & ((1u << 24) - 1)) | 2u << 24;
  CHECK(check_table(p3, bad, ns, 0.005).rfind("n=1000: ", 0) == 0);
}

TEST_CASE("every method's fixed point lies within its bound of its double and is monotonic") {
  const std::vector<int> ns = {1, 2, 3, 5, 8, 10, 64, 100, 333, 512, 999, 1000};
  brdf::SquaringsFits fits(fmt::kNMax + 1);
  for (int n : ns)
    for (int j = 0; j <= brdf::kMaxSquarings; ++j) fits[n][j] = brdf::fit_squarings(n, j);
  std::vector<brdf::SquaringsPlan> plans;
  for (int k = 0; k <= brdf::kMaxSquarings; ++k) plans.push_back(brdf::plan_squarings(k, fits));
  const std::vector<mt::Method> methods = mt::comparison_methods(plans);
  REQUIRE(methods.size() == 16);
  for (int n : ns) {
    const std::vector<double> ideal = brdf::ideal_at_codes(n);
    for (const mt::Method& m : methods) {
      INFO(m.id << " at n = " << n);
      const mt::MethodAtN at = m.at(n);
      const brdf::CodeFigures f = brdf::code_errors(ideal, at.fixed, at.value);
      CHECK(f.max_dev_lsb <= at.bound_lsb);
      CHECK(f.monotonic);
      CHECK(f.reference_monotonic);
      CHECK(at.fixed(kOne) == kOne);  // t = 1 gives exactly 1.0
      CHECK(at.value(1.0) == 1.0);
    }
  }
}

TEST_CASE("the methods' exact cases") {
  for (uint32_t c = 0; c <= kOne; ++c) {
    // n = 1: t itself.
    if (mt::pow_fixed(c, 1) != c || mt::schlick_fixed(c, 1) != c || mt::lyon_fixed(c, 1, 0) != c ||
        mt::exp2_log2_fixed(c, 1) != c)
      FAIL("n=1, c=" << c);
    // [4] with n = k: cos^k(acos t) = t^k, the cos unit recovers c exactly.
    if (mt::ref4_fixed(c, 2, 2) != fx::square_stage(c)) FAIL("[4] n=k=2, c=" << c);
  }
  // The table holds the rounded samples and interpolates between them.
  const std::vector<uint32_t> t = mt::shine_table(10);
  REQUIRE(t.size() == 256);
  CHECK(t[0] == 0);
  CHECK(t[128] == 64);  // 2^-10 * 2^16
  for (uint32_t i = 0; i < 256; ++i) CHECK(mt::table_fixed(i << 8, t) == t[i]);
  CHECK(mt::table_fixed((128u << 8) + 128, t) == (t[128] + t[129] + 1) / 2);
  // Lyon at n >= 2^k reaches 0 at t = 0; Schlick and pow are 0 there.
  CHECK(mt::lyon_fixed(0, 8, 3) == 0);
  CHECK(mt::lyon_fixed(0, 1, 3) ==
        fx::square_stage(fx::square_stage(fx::square_stage(kOne - kOne / 8))));
  CHECK(mt::schlick_fixed(0, 100) == 0);
  CHECK(mt::exp2_log2_fixed(0, 100) == 0);
  // The bounds as documented.
  CHECK(mt::lyon_bound_lsb(3) == 7.5);
  CHECK(mt::exp2_log2_bound_lsb(1000) == Approx(1.854).margin(0.001));
  CHECK(fx::squarings_error_bound_lsb(3) == 11.5);
}

TEST_CASE("prom_table_squarings refuses a bad k or format and an incomplete plan") {
  CHECK_THROWS_AS(brdf::prom_table_squarings(4), std::invalid_argument);
  CHECK_THROWS_AS(brdf::prom_table_squarings(1, brdf::PromFormat{20, 14}), std::invalid_argument);
  brdf::SquaringsFits fits(fmt::kNMax + 1);
  fits[5][0] = brdf::fit_squarings(5, 0);
  fits[5][1] = brdf::fit_squarings(5, 1);
  const brdf::SquaringsPlan p = brdf::plan_squarings(1, fits);
  CHECK(p.per_n[5].n == 5);
  CHECK(p.per_n[6].n == 0);  // not fitted, left empty
  CHECK_THROWS_AS(brdf::prom_table_squarings(p), std::invalid_argument);
}
