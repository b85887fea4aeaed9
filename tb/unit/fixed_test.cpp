// The bit-exact datapath: edges of each part, and the whole datapath against
// the double model and against exact rational arithmetic, at every cos code.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "brdf/coeff.h"
#include "brdf/fixed.h"
#include "brdf/prom.h"
#include "brdf/shading.h"

namespace fx = brdf::fixed;
namespace fmt = brdf::fmt;

namespace {

uint32_t cos_bits(int32_t code) {
  return static_cast<uint32_t>(code) & ((1u << fmt::kCosBits) - 1);
}

// round-half-up(a_q t^2 + (1 - a_q) t) clamped at 0, in 128-bit integers,
// written from the formula rather than from the datapath's parts.
uint32_t spec_rational(uint32_t a_word, int32_t code, int a_frac) {
  const __int128 c = code <= 0 ? 0 : code >= fmt::kCosOne ? fmt::kCosOne : code;
  const __int128 one_a = __int128{1} << a_frac;
  // value * 2^16 = (a c^2 + (1 - a) c 2^16) / 2^(a_frac + 16), with a = a_word / 2^a_frac
  const __int128 num = __int128{a_word} * c * c + (one_a - a_word) * c * fmt::kCosOne;
  const __int128 den = one_a * fmt::kCosOne;
  if (num < 0) return 0;
  return static_cast<uint32_t>((2 * num + den) / (2 * den));
}

}  // namespace

TEST_CASE("cos_i decodes as 18-bit two's complement and RG2 saturates it") {
  // (cos_i's bits, the code they decode to)
  const std::pair<uint32_t, int32_t> codes[] = {
      {0, 0},
      {0x10000, 65536},
      {0x1FFFF, 131071},
      {0x20000, -131072},  // the most negative code
      {0x3FFFF, -1},
      {0xFFFC0000u, 0},  // bits above the field are ignored
  };
  for (const auto& [bits, code] : codes) {
    CAPTURE(bits);
    CHECK(fx::decode_cos(bits) == code);
  }
  // (a code, saturated to 0 .. 1.0)
  const std::pair<int32_t, uint32_t> saturated[] = {
      {-131072, 0},   {-1, 0},        {0, 0},         {1, 1},
      {65535, 65535}, {65536, 65536}, {65537, 65536}, {131071, 65536},
  };
  for (const auto& [code, c] : saturated) {
    CAPTURE(code);
    CHECK(fx::rg2_saturate(code) == c);
  }
}

TEST_CASE("n = 0 and n > 1000 raise the range flag") {
  CHECK(fx::range_error(0));
  CHECK_FALSE(fx::range_error(1));
  CHECK_FALSE(fx::range_error(1000));
  CHECK(fx::range_error(1001));
  CHECK(fx::range_error(1023));
}

TEST_CASE("the PROM maps out-of-range addresses to the nearest valid n") {
  const auto prom = brdf::prom_table();
  REQUIRE(prom.size() == 1024);
  CHECK(prom[0] == 0);
  CHECK(prom[1] == 0);
  CHECK(prom[2] == 1u << fmt::kAFracDefault);  // a(2) = 1 exactly
  CHECK(prom[1000] == static_cast<uint32_t>(std::llround(brdf::a_of_n(1000) * 16384)));
  CHECK(prom[1000] == 12885010);  // 786.4386 * 2^14, rounded
  for (int addr = 1001; addr < 1024; ++addr) CHECK(prom[addr] == prom[1000]);
}

TEST_CASE("each intermediate stays within its documented width at the extremes") {
  const auto prom = brdf::prom_table();
  const uint32_t a_max = prom[1000];
  for (uint32_t c : {0u, 1u, 32768u, 65535u, 65536u}) {
    const uint64_t sq = fx::mul1(c);
    const int64_t diff = fx::add1(sq, c);
    const int64_t prod = fx::mul2(a_max, diff);
    INFO("c = " << c);
    CHECK(sq < (uint64_t{1} << fmt::kSqBits));
    CHECK(diff <= 0);
    CHECK(diff >= -(int64_t{1} << (fmt::kDiffBits - 1)));
    CHECK(prod >= -(int64_t{1} << (fmt::kProdBits(fmt::kAWordDefault) - 1)));
  }
  CHECK(fx::add1(fx::mul1(32768), 32768) == -(int64_t{1} << 30));  // the most negative diff
}

TEST_CASE("exact cases: n = 1 passes cos through, n = 2 squares it, the edges are exact") {
  const auto prom = brdf::prom_table();
  for (int32_t code = -131072; code < 131072; ++code) {
    const uint32_t c = fx::rg2_saturate(code);
    INFO("code = " << code);
    REQUIRE(fx::spec(prom[1], cos_bits(code)) == c);
    REQUIRE(fx::spec(prom[2], cos_bits(code)) == (uint64_t{c} * c + 32768) >> 16);
  }
  for (int addr = 0; addr < 1024; ++addr) {
    INFO("address = " << addr);
    REQUIRE(fx::spec(prom[addr], cos_bits(0)) == 0);
    REQUIRE(fx::spec(prom[addr], cos_bits(-131072)) == 0);
    REQUIRE(fx::spec(prom[addr], cos_bits(65536)) == 65536);
    REQUIRE(fx::spec(prom[addr], cos_bits(131071)) == 65536);
  }
}

TEST_CASE("for every n and every cos code: the output equals the exact rational result, "
          "lies in [0, 1.0] and is monotonic in cos") {
  const auto prom = brdf::prom_table();
  for (int addr = 0; addr < 1024; ++addr) {
    uint32_t previous = 0;
    for (int32_t code = -131072; code < 131072; ++code) {
      const uint32_t y = fx::spec(prom[addr], cos_bits(code));
      if (y != spec_rational(prom[addr], code, fmt::kAFracDefault) || y > 65536 || y < previous) {
        FAIL("address " << addr << ", code " << code << ": got " << y << ", exact "
                        << spec_rational(prom[addr], code, fmt::kAFracDefault) << ", previous "
                        << previous);
      }
      previous = y;
    }
  }
}

TEST_CASE("the fixed-point output is within its bound of the clamped quadratic with the exact a") {
  const double bound = fx::error_bound_lsb(fmt::kAFracDefault);
  CHECK(bound == 1.0);
  std::mt19937 rng(20261213);
  std::set<int> ns{1, 2, 3, 1000};
  while (ns.size() < 54) ns.insert(std::uniform_int_distribution<int>(1, 1000)(rng));
  const auto prom = brdf::prom_table();
  double worst = 0.0;
  for (int n : ns) {
    const double a = brdf::a_of_n(n);
    for (int32_t code = 0; code <= 65536; ++code) {
      const double want = brdf::quadratic_clamped(std::ldexp(code, -16), a) * 65536.0;
      const double err = std::fabs(fx::spec(prom[n], cos_bits(code)) - want);
      worst = std::max(worst, err);
      if (err > bound) FAIL("n = " << n << ", code = " << code << ": error " << err << " LSB");
    }
  }
  CHECK(worst > 0.5);  // the bound is not loose by a whole LSB
}

TEST_CASE("other PROM formats: the bound follows the fraction bits") {
  for (int frac : {6, 10, 14, 18, 21}) {
    const brdf::PromFormat f{fmt::kAIntBits + frac, frac};
    REQUIRE(brdf::check_prom_format(f).empty());
    const auto prom = brdf::prom_table(f);
    const double bound = fx::error_bound_lsb(frac);
    for (int n : {3, 77, 512, 1000}) {
      const double a = brdf::a_of_n(n);
      for (int32_t code = 0; code <= 65536; code += 7) {
        const double want = brdf::quadratic_clamped(std::ldexp(code, -16), a) * 65536.0;
        const uint32_t got = fx::spec(prom[n], cos_bits(code), frac);
        if (std::fabs(got - want) > bound)
          FAIL("frac " << frac << ", n = " << n << ", code " << code << ": " << got << " vs " << want);
        if (got != spec_rational(prom[n], code, frac)) FAIL("frac " << frac << " rational mismatch");
      }
    }
  }
}

TEST_CASE("the PROM format check rejects what cannot hold a(1000)") {
  CHECK(brdf::check_prom_format({24, 14}).empty());
  CHECK(brdf::check_prom_format({23, 14}).find("word_bits") != std::string::npos);
  CHECK(brdf::check_prom_format({9, 0}).find("a(1000)") != std::string::npos);
  CHECK(brdf::check_prom_format({24, 25}).find("frac_bits") != std::string::npos);
  CHECK(brdf::check_prom_format({24, -1}).find("frac_bits") != std::string::npos);
  CHECK(brdf::check_prom_format({32, 14}).find("word_bits") != std::string::npos);
  CHECK(brdf::check_prom_format({0, 0}).find("word_bits") != std::string::npos);
}
