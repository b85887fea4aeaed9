// The log2/exp2 pow unit's golden model (brdf/pow_unit.h, docs/pow.md):
// each stage on inputs whose results follow from the definitions by hand,
// the tables against their formulas evaluated here, each stage against
// exact arithmetic at every input it can take, and the whole unit against
// t^n in long double at every cos code of several n.
#include "brdf/pow_unit.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>

#include "brdf/fixed.h"
#include "brdf/format.h"

namespace pw = brdf::pow;
namespace fmt = brdf::fmt;

namespace {

const pw::PowConfig& config(const char* id) {
  const pw::PowConfig* c = pw::find_pow_config(id);
  REQUIRE(c != nullptr);
  return *c;
}

// REQUIRE at a cost only when it fails: the loops below test millions of codes.
#define POW_REQUIRE(cond)       \
  do {                          \
    if (!(cond)) REQUIRE(cond); \
  } while (false)

uint32_t cos_bits(int32_t code) {
  return static_cast<uint32_t>(code) & ((1u << fmt::kCosBits) - 1);
}

}  // namespace

TEST_CASE("pow: the configurations are valid, cheapest first, with the RTL's latency") {
  REQUIRE(pw::pow_configs().size() >= 3);
  for (const pw::PowConfig& c : pw::pow_configs()) {
    INFO(c.id);
    CHECK(pw::check_pow_config(c).empty());
    CHECK(c.latency == 10);  // rtl/brdf_pow.v: LATENCY
    CHECK(pw::find_pow_config(c.id) == &c);
    CHECK(pw::check_pow_tables(c, pw::pow_tables(c)).empty());
  }
  CHECK(pw::find_pow_config("nosuch") == nullptr);
  pw::PowConfig bad = pw::pow_configs().front();
  bad.degree = 3;
  CHECK(pw::check_pow_config(bad).find("degree") != std::string::npos);
  bad = pw::pow_configs().front();
  bad.exp2_frac = 17;  // the output shift would be 1 for I = 0
  CHECK(pw::check_pow_config(bad).find("exp2_frac") != std::string::npos);
  bad = pw::pow_configs().front();
  bad.exp2_in_frac = bad.log2_frac;  // nothing left to round P by
  CHECK(pw::check_pow_config(bad).find("exp2_in_frac") != std::string::npos);
}

TEST_CASE("pow: the field widths of docs/pow.md") {
  const pw::TableFields l = pw::log2_fields(config("quad4"));
  CHECK(l.index == 4);
  CHECK(l.rem == 12);  // 16 - 4
  CHECK(l.c0_bits == 22);
  CHECK(l.c1_bits == 19);  // F - S + 1
  CHECK(l.c2_bits == 14);  // F - 2S
  CHECK(l.word_bits() == 55);
  const pw::TableFields e = pw::exp2_fields(config("quad4"));
  CHECK(e.rem == 12);  // G - S = 16 - 4
  CHECK(e.c0_bits == 18);
  CHECK(e.c1_bits == 15);
  CHECK(e.c2_bits == 10);  // F - 2S - 1
  const pw::TableFields lin = pw::log2_fields(config("lin5"));
  CHECK(lin.c2_bits == 0);
  CHECK(lin.word_bits() == 18 + 14);
}

TEST_CASE("pow: table words from the formulas (values computed apart from the generator)") {
  // lin5, log2(1 + x), F = 18, 32 segments: c0[i] = round(log2(1 + i/32) 2^18),
  // c1 = c0[i+1] - c0[i]; log2(33/32) 2^18 = 11637.7, log2(63/32) 2^18 = 256187.6.
  const pw::PowTables lin = pw::pow_tables(config("lin5"));
  const pw::TableFields lf = pw::log2_fields(config("lin5"));
  CHECK(pw::unpack(lf, lin.log2[0]).c0 == 0);
  CHECK(pw::unpack(lf, lin.log2[0]).c1 == 11638);
  CHECK(pw::unpack(lf, lin.log2[1]).c0 == 11638);
  CHECK(pw::unpack(lf, lin.log2[31]).c0 == 256188);
  CHECK(pw::unpack(lf, lin.log2[31]).c1 == 262144 - 256188);  // ends at log2 2 = 1 exactly
  // lin5, 1 - 2^-x, F = 18, 16 segments: (1 - 2^(-1/16)) 2^18 = 11113.6.
  const pw::TableFields ef = pw::exp2_fields(config("lin5"));
  CHECK(pw::unpack(ef, lin.exp2[0]).c0 == 0);
  CHECK(pw::unpack(ef, lin.exp2[0]).c1 == 11114);
  CHECK(pw::unpack(ef, lin.exp2[15]).c0 + pw::unpack(ef, lin.exp2[15]).c1 == 131072);  // 1/2
  // quad4 log2, F = 22, h = 1/16: c2 = round(-2 (0 - 2 log2(1 + 1/32) + log2(1 + 1/16)) 2^22)
  // = round(11117.7), c0[1] = round(log2(17/16) 2^22) = 366846, c1 = c0[1] + c2.
  const pw::PowTables q = pw::pow_tables(config("quad4"));
  const pw::Segment s0 = pw::unpack(pw::log2_fields(config("quad4")), q.log2[0]);
  CHECK(s0.c0 == 0);
  CHECK(s0.c2 == 11118);
  CHECK(s0.c1 == 366846 + 11118);
  // pack and unpack are inverse.
  for (const pw::PowConfig& c : pw::pow_configs()) {
    const pw::PowTables t = pw::pow_tables(c);
    for (uint64_t w : t.log2)
      CHECK(pw::pack(pw::log2_fields(c), pw::unpack(pw::log2_fields(c), w)) == w);
    for (uint64_t w : t.exp2)
      CHECK(pw::pack(pw::exp2_fields(c), pw::unpack(pw::exp2_fields(c), w)) == w);
  }
}

TEST_CASE("pow: NORM writes c as 2^(16 - lz) (1 + f / 2^16)") {
  CHECK(pw::normalise(0).zero);
  CHECK(pw::normalise(65536).lz == 0);
  CHECK(pw::normalise(65536).f == 0);
  CHECK(pw::normalise(1).lz == 16);
  CHECK(pw::normalise(1).f == 0);
  CHECK(pw::normalise(3).lz == 15);  // 3 = 2^1 * 1.5
  CHECK(pw::normalise(3).f == 0x8000);
  CHECK(pw::normalise(0x8001).lz == 1);
  CHECK(pw::normalise(0x8001).f == 0x0002);
  CHECK(pw::normalise(0xffff).lz == 1);
  CHECK(pw::normalise(0xffff).f == 0xfffe);
  for (uint32_t c = 1; c <= 65536; ++c) {
    const pw::Normalised nm = pw::normalise(c);
    POW_REQUIRE(!nm.zero);
    POW_REQUIRE(((65536u + nm.f) >> nm.lz) == c);
    POW_REQUIRE(((65536u + nm.f) & ((1u << nm.lz) - 1)) == 0);
  }
}

TEST_CASE("pow: one segment rounds the exact polynomial once, half up") {
  pw::TableFields tf;
  tf.rem = 2;
  tf.degree = 1;
  const pw::Segment lin{10, 7, 0};  // 10 + 7x at x = r/4
  CHECK(pw::interpolate(tf, lin, 0) == 10);
  CHECK(pw::interpolate(tf, lin, 1) == 12);  // 11.75
  CHECK(pw::interpolate(tf, lin, 2) == 14);  // 13.5, half up
  CHECK(pw::interpolate(tf, lin, 3) == 15);  // 15.25
  tf.degree = 2;
  tf.rem = 1;
  const pw::Segment sq{100, 12, 4};  // 100 + 12x - 4x^2
  CHECK(pw::interpolate(tf, sq, 0) == 100);
  CHECK(pw::interpolate(tf, sq, 1) == 105);  // 6 - 1 = 5 exactly
  tf.rem = 2;
  CHECK(pw::interpolate(tf, sq, 1) == 103);  // 3 - 0.25 = 2.75
  CHECK(pw::interpolate(tf, sq, 3) == 107);  // 9 - 2.25 = 6.75, to 7
}

TEST_CASE("pow: MUL, RND and OUT on hand-derived values") {
  const pw::PowConfig& c = config("quad6");  // F_L = 26, G = 20, F_E = 22
  CHECK(pw::mul_stage(1000, 16ull << 26) == 16000ull << 26);
  CHECK(pw::round_stage(c, 1ull << 5) == 1);  // drop 6 bits: 1/2 rounds up
  CHECK(pw::round_stage(c, (1ull << 5) - 1) == 0);
  CHECK(pw::round_stage(c, 3ull << 6) == 3);
  const uint64_t one = 1ull << 22;
  CHECK(pw::out_stage(c, one, 0, false) == 65536);
  CHECK(pw::out_stage(c, one, 0, true) == 0);
  CHECK(pw::out_stage(c, one, 1ull << 20, false) == 32768);   // 2^-1
  CHECK(pw::out_stage(c, one, 16ull << 20, false) == 1);      // 2^-16
  CHECK(pw::out_stage(c, one, 17ull << 20, false) == 1);      // 2^-17: exactly 1/2 LSB, up
  CHECK(pw::out_stage(c, one - 1, 17ull << 20, false) == 0);  // just below
  CHECK(pw::out_stage(c, one, 18ull << 20, false) == 0);
  CHECK(pw::out_stage(c, one / 2, 0, false) == 32768);
  CHECK(pw::out_stage(c, 3 * one / 4, 0, false) == 49152);
  CHECK(pw::out_stage(c, 3 * one / 4 + 31, 0, false) == 49152);         // 31/64 LSB
  CHECK(pw::out_stage(c, 3 * one / 4 + 32, 0, false) == 49153);         // 32/64: half up
  CHECK(pw::exp2_stage(c, pw::pow_tables(c).exp2, 0) == one);           // 2^0, D(0) = 0
  CHECK(pw::exp2_stage(c, pw::pow_tables(c).exp2, 5ull << 20) == one);  // g = 0 again
}

TEST_CASE("pow: n maps as brdf_block's, the range flag as fixed::range_error") {
  // (n, the n it maps to)
  const std::pair<uint32_t, uint32_t> mapped[] = {
      {0, 1}, {1, 1}, {1000, 1000}, {1001, 1000}, {1023, 1000}};
  for (const auto& [n, to] : mapped) {
    CAPTURE(n);
    CHECK(pw::map_n(n) == to);
  }
  for (const pw::PowConfig& c : pw::pow_configs()) {
    const pw::PowTables t = pw::pow_tables(c);
    for (int32_t code : {0, 1, 100, 40000, 65000, 65535, 65536}) {
      CHECK(pw::pow_unit(c, t, 0, cos_bits(code)).spec ==
            pw::pow_unit(c, t, 1, cos_bits(code)).spec);
      CHECK(pw::pow_unit(c, t, 1023, cos_bits(code)).spec ==
            pw::pow_unit(c, t, 1000, cos_bits(code)).spec);
    }
    CHECK(pw::pow_unit(c, t, 0, 0).range_err);
    CHECK_FALSE(pw::pow_unit(c, t, 1, 0).range_err);
    CHECK_FALSE(pw::pow_unit(c, t, 1000, 0).range_err);
    CHECK(pw::pow_unit(c, t, 1001, 0).range_err);
    CHECK(pw::pow_unit(c, t, 1024 + 5, 0).range_err == false);  // bits above n_i ignored: n = 5
  }
}

TEST_CASE("pow: 0 and 1.0 at the edges, for every n") {
  for (const pw::PowConfig& c : pw::pow_configs()) {
    INFO(c.id);
    const pw::PowEvaluator ev(c, pw::pow_tables(c));
    for (uint32_t n = 0; n < 1024; ++n) {
      POW_REQUIRE(ev(n, cos_bits(0)).spec == 0);
      POW_REQUIRE(ev(n, cos_bits(-1)).spec == 0);
      POW_REQUIRE(ev(n, cos_bits(-131072)).spec == 0);
      POW_REQUIRE(ev(n, cos_bits(65536)).spec == 65536);
      POW_REQUIRE(ev(n, cos_bits(131071)).spec == 65536);
    }
  }
}

TEST_CASE("pow: powers of two are exact: t = 2^-k gives round(2^(16 - kn))") {
  // c = 2^(16 - k): lz = k, f = 0, so Y = c0[0] = 0 and L = k exactly, Q = kn
  // exactly, g = 0 and m = 1.0: the output is 2^(16 - kn), 1 at 2^-17 (half
  // up), 0 below.
  for (const pw::PowConfig& c : pw::pow_configs()) {
    const pw::PowTables t = pw::pow_tables(c);
    for (int k = 0; k <= 16; ++k)
      for (int n = 1; n <= 40; ++n) {
        const int e = 16 - k * n;
        const uint32_t want = e >= 0 ? 1u << e : e == -1 ? 1 : 0;
        INFO(c.id << " k = " << k << " n = " << n);
        CHECK(pw::pow_spec(c, t, 1u << (16 - k), static_cast<uint32_t>(n)) == want);
      }
  }
}

TEST_CASE("pow: LOG2 within its bound at every c, monotonic") {
  for (const pw::PowConfig& c : pw::pow_configs()) {
    INFO(c.id);
    const pw::PowTables t = pw::pow_tables(c);
    uint64_t prev = ~uint64_t{0};
    double worst = 0, worst_ratio = 0;
    for (uint32_t code = 1; code <= 65536; ++code) {
      const pw::Normalised nm = pw::normalise(code);
      const uint64_t l = pw::log2_stage(c, t.log2, nm);
      POW_REQUIRE(l <= prev);  // L = -log2 t falls as c rises
      prev = l;
      const long double exact = -std::log2(static_cast<long double>(code) / 65536.0L);
      const double err = static_cast<double>(
          std::fabs(std::ldexp(static_cast<long double>(l), -c.log2_frac) - exact));
      const double bound = pw::log2_error_bound(c, nm.f);
      POW_REQUIRE(err <= bound);
      POW_REQUIRE(bound <= pw::log2_error_bound(c));
      worst = std::max(worst, err);
      worst_ratio = std::max(worst_ratio, err / bound);
    }
    CHECK(pw::log2_stage(c, t.log2, pw::normalise(65536)) == 0);
    CHECK(pw::log2_stage(c, t.log2, pw::normalise(1)) == 16ull << c.log2_frac);
    CHECK(worst_ratio > 0.3);  // the bound is not loose by orders of magnitude
  }
}

TEST_CASE("pow: EXP2 within its bound at every g, monotonic") {
  for (const pw::PowConfig& c : pw::pow_configs()) {
    INFO(c.id);
    const pw::PowTables t = pw::pow_tables(c);
    uint64_t prev = ~uint64_t{0};
    const double bound = pw::exp2_error_bound(c);
    for (uint64_t g = 0; g < (uint64_t{1} << c.exp2_in_frac); ++g) {
      const uint64_t m = pw::exp2_stage(c, t.exp2, g);
      POW_REQUIRE(m <= prev);
      prev = m;
      POW_REQUIRE(m >= (uint64_t{1} << (c.exp2_frac - 1)));
      const long double exact =
          std::exp2(-std::ldexp(static_cast<long double>(g), -c.exp2_in_frac));
      POW_REQUIRE(static_cast<double>(std::fabs(
                      std::ldexp(static_cast<long double>(m), -c.exp2_frac) - exact)) <= bound);
    }
  }
}

TEST_CASE("pow: the whole unit against t^n at every cos code, within the bound, monotonic") {
  for (const pw::PowConfig& c : pw::pow_configs()) {
    const pw::PowTables t = pw::pow_tables(c);
    const pw::PowEvaluator ev(c, t);
    double worst_lsb = 0;
#if BRDF_POW_QUICK
    for (int n : {1, 37, 1000}) {
#else
    for (int n : {1, 2, 3, 7, 37, 100, 255, 511, 700, 999, 1000}) {
#endif
      INFO(c.id << " n = " << n);
      uint32_t prev = 0;
      for (uint32_t code = 0; code <= 65536; ++code) {
        const uint32_t spec = pw::pow_spec(c, t, code, static_cast<uint32_t>(n));
        POW_REQUIRE(spec == ev.spec(code, static_cast<uint32_t>(n)));  // the evaluator is the spec
        POW_REQUIRE(spec >= prev);
        POW_REQUIRE(spec <= 65536);
        prev = spec;
        if (code == 0) continue;
        const long double z = std::pow(static_cast<long double>(code) / 65536.0L, n);
        const double err = static_cast<double>(std::fabs(spec - z * 65536.0L));
        POW_REQUIRE(err <= pw::error_bound_lsb(c, code, n));
        worst_lsb = std::max(worst_lsb, err);
      }
    }
    // The bound bites: the cheapest configuration is far from exact, the
    // quadratic ones within a few LSBs (docs/pow.md's measured worst).
    if (c.degree == 1) CHECK(worst_lsb > 50);
    if (std::string(c.id) == "quad6") CHECK(worst_lsb < 1.0);
  }
}

TEST_CASE("pow: the evaluator equals pow_unit on the raw input bits") {
  for (const pw::PowConfig& c : pw::pow_configs()) {
    const pw::PowTables t = pw::pow_tables(c);
    const pw::PowEvaluator ev(c, t);
    for (uint32_t n : {0u, 1u, 17u, 500u, 1000u, 1001u, 1023u})
      for (uint32_t cos = 0; cos < (1u << fmt::kCosBits); cos += 7) {
        const pw::PowResult a = pw::pow_unit(c, t, n, cos), b = ev(n, cos);
        POW_REQUIRE(a.spec == b.spec);
        POW_REQUIRE(a.range_err == b.range_err);
      }
  }
}
