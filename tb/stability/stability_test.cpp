// The numerical-stability suite of the golden model (docs/stability.md): one
// test case per named hard case, for every squarings count k = 0..3 where it
// applies, with expected values derived independently of the datapath (exact
// 128-bit integer arithmetic, __float128), the static bound of every
// intermediate width, and the exhaustive check that every intermediate stays
// within its width at every (n, cos code, k).
#include <quadmath.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "brdf/coeff.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/prom_image.h"
#include "brdf/shading.h"
#include "brdf/squarings.h"

namespace fx = brdf::fixed;
namespace fmt = brdf::fmt;

namespace {

constexpr int kAF = fmt::kAFracDefault;
constexpr int kAW = fmt::kAWordDefault;
constexpr int32_t kOne = fmt::kCosOne;
constexpr int32_t kMinCode = -(1 << (fmt::kCosBits - 1));  // -131072
constexpr int32_t kMaxCode = (1 << (fmt::kCosBits - 1)) - 1;  // 131071

uint32_t bits_of(int32_t code) { return static_cast<uint32_t>(code) & ((1u << fmt::kCosBits) - 1); }

// The committed PROM image of a k-stage block, as the RTL and SystemC read it.
const std::vector<uint32_t>& image(int k) {
  static std::vector<uint32_t> words[fmt::kMaxSquarings + 1];
  if (words[k].empty()) {
    const brdf::LoadedProm p =
        brdf::load_checked_prom(std::string(BRDF_ROM_DIR "/") + brdf::prom_basename(k) + ".hex");
    REQUIRE(p.error.empty());
    REQUIRE(p.squarings == k);
    words[k] = p.words;
  }
  return words[k];
}
uint32_t a_field(int k, int n) { return fx::squarings_a(image(k)[n]); }
uint32_t j_field(int k, int n) { return fx::squarings_j(image(k)[n], k); }

// The expected output, from the formula and not from the datapath's parts:
// y0 = max(0, round-half-up(a_q t^2 + (1 - a_q) t)) in output LSBs with
// a_q = A / 2^AF and t = clamp(code, 0, 2^16) / 2^16, then j times
// y = round-half-up(y^2 / 2^16); all in exact 128-bit integers.
uint32_t expected(uint32_t a_word, uint32_t j, int32_t code) {
  const __int128 c = std::clamp<int32_t>(code, 0, kOne);
  const __int128 one_a = __int128{1} << kAF;
  const __int128 num = __int128{a_word} * c * c + (one_a - a_word) * c * kOne;
  const __int128 den = one_a * kOne;
  __int128 y = num < 0 ? 0 : (2 * num + den) / (2 * den);
  for (uint32_t i = 0; i < j; ++i) y = (2 * y * y + kOne) / (2 * __int128{kOne});
  return static_cast<uint32_t>(y);
}
uint32_t expected_at(int k, int n, int32_t code) { return expected(a_field(k, n), j_field(k, n), code); }
uint32_t golden(int k, int n, int32_t code) { return fx::spec_squarings(k, image(k)[n], bits_of(code)); }

// The smallest code at which the quadratic with a word A > 2^AF is >= 0:
// A c + (2^AF - A) 2^16 >= 0, i.e. c >= (A - 2^AF) 2^16 / A.
int32_t zero_crossing(uint32_t a_word) {
  const int64_t num = (int64_t{a_word} - (int64_t{1} << kAF)) * kOne;
  return static_cast<int32_t>((num + a_word - 1) / a_word);
}

// Bits an integer range needs: unsigned for lo >= 0, else two's complement.
int bits_needed(__int128 lo, __int128 hi) {
  int b = 1;
  if (lo >= 0) {
    while ((__int128{1} << b) <= hi) ++b;
  } else {
    while (-(__int128{1} << (b - 1)) > lo || (__int128{1} << (b - 1)) <= hi) ++b;
  }
  return b;
}

const int kAllK[] = {0, 1, 2, 3};

}  // namespace

// ---- n: the ends of the exponent range -------------------------------------

TEST_CASE("golden: n=1 a is exactly 0, the output is cos at every code, every k") {
  CHECK(brdf::a_of_n(1.0) == 0.0);
  CHECK(brdf::quadratic_clamped(0.375, brdf::a_of_n(1.0)) == 0.375);
  for (int k : kAllK) {
    INFO("k = " << k);
    // Address 0 (n_i = 0, range error) reads the word of n = 1.
    for (int addr : {0, 1}) {
      REQUIRE(a_field(k, addr) == 0);
      REQUIRE(j_field(k, addr) == 0);
    }
    for (int32_t code = kMinCode; code <= kMaxCode; ++code) {
      if (golden(k, 1, code) != static_cast<uint32_t>(std::clamp(code, 0, kOne)))
        FAIL("k " << k << " code " << code << ": " << golden(k, 1, code));
    }
  }
}

TEST_CASE("golden: n to 1+ a tends to 0 with no NaN and no cancellation") {
  // Formula (7) literally, in 113-bit quad: the cancellation of t^(n-1) - 1
  // costs at most ~55 of its bits here, leaving more than double's 53.
  double previous = 0.0;
  for (int e = 52; e >= 1; --e) {
    const __float128 nq = 1 + ldexpq(1, -e);
    const __float128 t = sqrtq((nq - 1) / nq);
    const __float128 ref = (powq(t, nq - 1) - 1) / (t - 1);
    const double a = brdf::a_of_n(static_cast<double>(nq));
    INFO("n = 1 + 2^-" << e);
    REQUIRE(std::isfinite(a));
    REQUIRE(a > previous);  // strictly positive and increasing: no collapse to 0
    REQUIRE(std::fabs(a - static_cast<double>(ref)) <= 8e-16 * static_cast<double>(ref));
    previous = a;
  }
  CHECK(brdf::a_of_n(std::nextafter(1.0, 2.0)) > 0.0);
  CHECK(brdf::a_of_n(std::nextafter(1.0, 2.0)) < 1e-13);
}

TEST_CASE("golden: n=2 a is exactly 1, the output is round(cos^2) at every code, every k") {
  CHECK(brdf::a_of_n(2.0) == 1.0);
  CHECK(brdf::quadratic(0.1, 1.0) == 0.1 * 0.1);
  CHECK(std::fabs(brdf::quadratic_clamped(0.1, 1.0) - 0.01) <= 0.1 * std::numeric_limits<double>::epsilon());
  for (int k : kAllK) {
    INFO("k = " << k);
    for (int32_t code = kMinCode; code <= kMaxCode; ++code) {
      const uint64_t c = static_cast<uint64_t>(std::clamp(code, 0, kOne));
      if (golden(k, 2, code) != static_cast<uint32_t>((2 * c * c + kOne) / (2 * kOne)))
        FAIL("k " << k << " code " << code << ": " << golden(k, 2, code));
    }
  }
}

TEST_CASE("golden: n=1000 the largest a, exact at the extreme intermediates, every k") {
  CHECK(a_field(0, 1000) == 12885010);
  for (int k : kAllK) {
    INFO("k = " << k);
    uint32_t a_max = 0;
    for (int n = 1; n <= fmt::kNMax; ++n) a_max = std::max(a_max, a_field(k, n));
    CHECK(a_field(k, 1000) == a_max);
    const uint32_t a = a_field(k, 1000);
    // The most negative product: c = 1/2, where c^2 - c = -1/4 exactly.
    const uint32_t half = kOne / 2;
    CHECK(fx::add1(fx::mul1(half), half) == -(int64_t{1} << 30));
    CHECK(fx::mul2(a, fx::add1(fx::mul1(half), half)) == -(int64_t{a} << 30));
    for (int32_t code : {1, 2, 255, int32_t{half}, kOne - 2, kOne - 1, kOne}) {
      INFO("code = " << code);
      CHECK(golden(k, 1000, code) == expected_at(k, 1000, code));
    }
  }
}

// ---- cos: the listed codes, for every n and k -------------------------------

TEST_CASE("golden: cos at 0, negative and the most negative code gives exactly 0, every n and k") {
  for (int k : kAllK) {
    for (int n = 0; n < fmt::kPromDepth; ++n) {
      for (int32_t code : {0, -1, -2, -kOne, -kOne - 1, kMinCode + 1, kMinCode}) {
        if (golden(k, n, code) != 0) FAIL("k " << k << " n " << n << " code " << code);
      }
    }
  }
  CHECK(brdf::quadratic_clamped(0.0, brdf::a_of_n(1000)) == 0.0);
  CHECK(brdf::quadratic_clamped(-1.0, brdf::a_of_n(1000)) == 0.0);
  CHECK(brdf::quadratic_clamped(-std::numeric_limits<double>::max(), 7.0) == 0.0);
}

TEST_CASE("golden: cos at 1.0, above 1.0 and the most positive code gives exactly 1.0, every n and k") {
  for (int k : kAllK) {
    for (int n = 0; n < fmt::kPromDepth; ++n) {
      for (int32_t code : {kOne, kOne + 1, 2 * kOne - 1, kMaxCode}) {
        if (golden(k, n, code) != fmt::kOutOne) FAIL("k " << k << " n " << n << " code " << code);
      }
    }
  }
  for (double a : {0.0, 1.0, brdf::a_of_n(3), brdf::a_of_n(1000)}) {
    CHECK(brdf::quadratic_clamped(1.0, a) == 1.0);
    CHECK(brdf::quadratic_clamped(1.5, a) == 1.0);
    CHECK(brdf::quadratic_clamped(std::numeric_limits<double>::infinity(), a) == 1.0);
  }
}

TEST_CASE("golden: cos at one LSB, two LSB, 1/2, 1.0 - 2 LSB and 1.0 - 1 LSB, exact for every n and k") {
  for (int k : kAllK) {
    for (int n = 0; n < fmt::kPromDepth; ++n) {
      for (int32_t code : {1, 2, kOne / 2 - 1, kOne / 2, kOne / 2 + 1, kOne - 2, kOne - 1}) {
        if (golden(k, n, code) != expected_at(k, n, code))
          FAIL("k " << k << " n " << n << " code " << code << ": " << golden(k, n, code)
                    << ", exact " << expected_at(k, n, code));
      }
    }
  }
  // Spot values that anchor the rational reference: n = 1 passes 1 LSB
  // through, n = 2 rounds 1 LSB^2 to 0 and (1 - 2^-16)^2 to 1 - 2 LSB.
  CHECK(expected_at(0, 1, 1) == 1);
  CHECK(expected_at(0, 2, 1) == 0);
  CHECK(expected_at(0, 2, kOne - 1) == static_cast<uint32_t>(kOne - 2));
}

TEST_CASE("golden: cos around the zero crossing 1 - 1/a is 0 below it and exact from it, every n and k") {
  int crossings = 0;
  for (int k : kAllK) {
    for (int n = 1; n <= fmt::kNMax; ++n) {
      const uint32_t a = a_field(k, n);
      if (a <= (1u << kAF)) continue;  // a <= 1: no negative lobe
      ++crossings;
      const int32_t z = zero_crossing(a);
      REQUIRE(z > 0);
      REQUIRE(z < kOne);
      uint32_t previous = 0;
      for (int32_t code = std::max(1, z - 3); code <= std::min(kOne, z + 3); ++code) {
        const uint32_t y = golden(k, n, code);
        if (code < z && y != 0) FAIL("k " << k << " n " << n << " code " << code << " below " << z);
        if (y != expected_at(k, n, code) || y < previous)
          FAIL("k " << k << " n " << n << " code " << code << ": " << y);
        previous = y;
      }
      // Below the crossing the clamp, not the rounding, makes the 0.
      if (z > 1) {
        const uint32_t c = static_cast<uint32_t>(z - 1);
        REQUIRE(fx::add2(fx::mul2(a, fx::add1(fx::mul1(c), c)), c, kAF) < (int64_t{1} << (kAF + 15)));
      }
    }
  }
  CHECK(crossings > 3000);  // nearly every n, every k, has a negative lobe
  // The double model: 0 just below 1 - 1/a, positive just above.
  const double a = brdf::a_of_n(1000);
  const double t0 = 1.0 - 1.0 / a;
  CHECK(brdf::quadratic_clamped(t0 * (1 - 1e-9), a) == 0.0);
  CHECK(brdf::quadratic_clamped(t0 * (1 + 1e-9), a) > 0.0);
}

TEST_CASE("golden: the cancellation in cos^2 - cos near 1 is exact in fixed point and bounded in double") {
  // Fixed: ADD1 equals -c (2^16 - c), the form without cancellation, at every c.
  for (uint32_t c = 0; c <= static_cast<uint32_t>(kOne); ++c) {
    if (fx::add1(fx::mul1(c), c) != -(int64_t{c} * (kOne - c))) FAIL("c " << c);
  }
  CHECK(fx::add1(fx::mul1(kOne - 1), kOne - 1) == -(kOne - 1));
  // Double: t + a t (t - 1) against __float128, for t = 1 - 2^-e and the
  // largest a: the error stays within a few ulp of t. The naive
  // a t^2 + (1 - a) t loses about log2(a) bits there: the check bites.
  const double a = brdf::a_of_n(1000);
  int naive_fails = 0;
  for (int e = 1; e <= 52; ++e) {
    const double t = 1.0 - std::ldexp(1.0, -e);
    const __float128 tq = t, aq = a;
    const __float128 exact = tq + aq * tq * (tq - 1);
    const double bound = 4 * std::numeric_limits<double>::epsilon() * (t + a * t * (1 - t));
    INFO("t = 1 - 2^-" << e);
    const double want = static_cast<double>(exact < 0 ? __float128{0} : exact);
    REQUIRE(std::fabs(brdf::quadratic_clamped(t, a) - want) <= bound);
    if (exact > 0) naive_fails += std::fabs(brdf::quadratic(t, a) - want) > bound;
  }
  CHECK(naive_fails > 0);
}

// ---- the double paths --------------------------------------------------------

TEST_CASE("golden: tiny and denormal cos into the double model give exact, finite results") {
  const double den = std::numeric_limits<double>::denorm_min();
  for (double t : {den, 4 * den, std::numeric_limits<double>::min(), 1e-300, 1e-160}) {
    INFO("t = " << t);
    // a = 0: t itself; a = 1: t^2 to within an ulp of t (t + t (t - 1)
    // rounds to 0 below the square root of the smallest double); a > 1:
    // the negative lobe, 0.
    CHECK(brdf::quadratic_clamped(t, 0.0) == t);
    CHECK(brdf::quadratic_clamped(t, 1.0) >= 0.0);
    CHECK(std::fabs(brdf::quadratic_clamped(t, 1.0) - t * t) <= t * std::numeric_limits<double>::epsilon());
    CHECK(brdf::quadratic_clamped(t, brdf::a_of_n(1000)) == 0.0);
    CHECK(brdf::ideal_spec(t, 1000) == 0.0);
    CHECK(brdf::ideal_spec(t, 1) == t);
    for (int j = 0; j <= fmt::kMaxSquarings; ++j) {
      const double y = brdf::squared_quadratic(t, 0.0, j);
      CHECK(std::isfinite(y));
      CHECK(y >= 0.0);
    }
  }
}

// ---- every n, every code, every k --------------------------------------------

TEST_CASE("golden: static bounds: every intermediate width holds its worst case with the stated margin, every k") {
  // Worst cases from the formats: the largest c any cos code saturates to,
  // the most negative c^2 - c (at c = 1/2), the largest a word of the image
  // and, independently of the image, the largest a the word width allows.
  const __int128 c_max = fx::rg2_saturate(fx::decode_cos(bits_of(kMaxCode)));
  REQUIRE(c_max == kOne);
  const __int128 half = c_max / 2;
  const __int128 diff_min = half * half - half * kOne;
  REQUIRE(diff_min == -(__int128{1} << 30));
  const int shift = kAF + fmt::kCosFrac;
  struct Row {
    const char* name;
    __int128 lo, hi;
    int declared, margin;  // width of format.h, unused bits at the worst case
  };
  for (int k : kAllK) {
    for (bool from_width : {false, true}) {
      __int128 a_max = 0;
      if (from_width) {
        a_max = (__int128{1} << kAW) - 1;
      } else {
        for (int n = 0; n < fmt::kPromDepth; ++n) a_max = std::max<__int128>(a_max, a_field(k, n));
      }
      const __int128 prod_min = a_max * diff_min;
      // The fitted a of a k-stage image is smaller (a for n / 2^j): k
      // spare bits in the a field and the product.
      const int spare = from_width ? 0 : k;
      const Row rows[] = {
          {"RG2 c", 0, c_max, fmt::kRg2Bits, 0},
          {"MUL1 c^2", 0, c_max * c_max, fmt::kSqBits, 1},
          {"ADD1 c^2-c", diff_min, 0, fmt::kDiffBits, 0},
          {"PROM a", 0, a_max, kAW, spare},
          {"MUL2 a(c^2-c)", prod_min, 0, fmt::kProdBits(kAW), 1 + spare},
          {"ADD2 sum", prod_min, (c_max << shift) + (__int128{1} << (shift - 1)), fmt::kProdBits(kAW), 1 + spare},
          {"CLAMP out", 0, ((c_max << shift) + (__int128{1} << (shift - 1))) >> shift, fmt::kOutBits, 0},
          {"SQUARE y^2+half", 0, c_max * c_max + c_max / 2, 2 * fmt::kOutBits, 1},
          {"SQUARE y", 0, (c_max * c_max + c_max / 2) >> fmt::kOutFrac, fmt::kOutBits, 0},
          {"PROM j", 0, k, fmt::squarings_j_bits(k), 0},
      };
      for (const Row& r : rows) {
        if (k == 0 && std::string(r.name) == "PROM j") continue;  // no j field
        INFO("k = " << k << (from_width ? ", a from the width" : ", a from the image") << ": " << r.name);
        CHECK(r.declared - bits_needed(r.lo, r.hi) == r.margin);
      }
    }
  }
  // The margins in bits are those of docs/stability.md; the clamp's upper
  // end is exactly 1.0, so no upper clamp is needed.
  CHECK(((c_max << shift) + (__int128{1} << (shift - 1))) >> shift == fmt::kOutOne);
}

// The range flags of one PROM word over every cos code (bit i: range i of
// docs/stability.md violated; 0 when all hold), the first failing code in
// *bad_code. clamp is the output stage, fx::clamp_out but for the test that
// shows the check bites.
template <typename Clamp>
uint32_t range_flags(int k, uint32_t word, Clamp clamp, int32_t* bad_code) {
  const int64_t sq_max = int64_t{kOne} * kOne;
  const int64_t diff_min = -(int64_t{1} << (fmt::kDiffBits - 1));
  const uint32_t a = fx::squarings_a(word);
  const uint32_t j = fx::squarings_j(word, k);
  const int64_t prod_min = -(int64_t{a} << (2 * fmt::kCosFrac - 2));  // a * min(c^2 - c)
  uint32_t previous = 0;
  uint32_t bad = 0;
  for (int32_t code = kMinCode; code <= kMaxCode; ++code) {
    const uint32_t c = fx::rg2_saturate(fx::decode_cos(bits_of(code)));
    const uint64_t sq = fx::mul1(c);
    const int64_t diff = fx::add1(sq, c);
    const int64_t prod = fx::mul2(a, diff);
    const int64_t sum = fx::add2(prod, c, kAF);
    uint32_t y = clamp(sum);
    uint32_t v = 0;
    v |= uint32_t{c > static_cast<uint32_t>(kOne)} << 0;
    v |= uint32_t{sq > static_cast<uint64_t>(sq_max)} << 1;
    v |= uint32_t{diff > 0 || diff < diff_min} << 2;
    v |= uint32_t{prod > 0 || prod < prod_min} << 3;
    v |= uint32_t{sum < prod_min || sum > (int64_t{c} << (kAF + 16)) + (int64_t{1} << (kAF + 15))} << 4;
    v |= uint32_t{y > fmt::kOutOne} << 5;
    for (uint32_t i = 1; i <= static_cast<uint32_t>(k) && i <= j; ++i) {
      const uint64_t s = uint64_t{y} * y + (1u << (fmt::kOutFrac - 1));
      v |= uint32_t{s > uint64_t{fmt::kOutOne} * fmt::kOutOne + fmt::kOutOne / 2} << 6;
      y = static_cast<uint32_t>(s >> fmt::kOutFrac);
      v |= uint32_t{y > fmt::kOutOne} << 7;
    }
    v |= uint32_t{y < previous} << 8;
    v |= uint32_t{y != fx::spec_squarings(k, word, bits_of(code))} << 9;
    if (v && !bad) *bad_code = code;
    bad |= v;
    previous = y;
  }
  return bad;
}

// Under the sanitizers (ten times slower) the exhaustive case takes every
// 16th n and n = 1000, at every code: the same code paths for ASan and
// UBSan; the plain build keeps every n.
#ifdef BRDF_SANITIZED_SUBSET
constexpr int kNStep = 16;
#else
constexpr int kNStep = 1;
#endif
static bool n_covered(int n) { return (n - fmt::kNMin) % kNStep == 0 || n == fmt::kNMax; }

TEST_CASE("golden: exhaustive: every intermediate stays in its range, the output in 0..1.0 and "
          "monotonic in cos, all n, all codes, every k") {
  for (int k : kAllK) image(k);  // loaded before the threads start
  struct Result {
    uint64_t samples = 0;
    std::string failure;
  };
  auto run = [](int k, int n_lo, int n_hi, Result& r) {
    for (int n = n_lo; n <= n_hi; ++n) {
      if (!n_covered(n)) continue;
      int32_t code = 0;
      const uint32_t bad =
          range_flags(k, image(k)[n], [](int64_t sum) { return fx::clamp_out(sum, kAF); }, &code);
      r.samples += kMaxCode - kMinCode + 1;
      if (bad && r.failure.empty()) {
        std::ostringstream s;
        s << "k " << k << " n " << n << ": range flags 0x" << std::hex << bad << std::dec
          << " first at code " << code;
        r.failure = s.str();
      }
    }
  };
  const unsigned threads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<Result> results(threads * 4);
  std::vector<std::thread> pool;
  for (int k : kAllK) {
    for (unsigned t = 0; t < threads; ++t) {
      const int lo = fmt::kNMin + static_cast<int>(t * fmt::kNMax / threads);
      const int hi = static_cast<int>((t + 1) * fmt::kNMax / threads);
      pool.emplace_back(run, k, lo, hi, std::ref(results[k * threads + t]));
    }
  }
  for (auto& th : pool) th.join();
  uint64_t samples = 0;
  for (const Result& r : results) {
    samples += r.samples;
    INFO(r.failure);
    CHECK(r.failure.empty());
  }
  uint64_t covered = 0;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) covered += n_covered(n);
  CHECK(covered == (kNStep == 1 ? 1000u : 64u));
  CHECK(samples == uint64_t{4} * covered * (1u << fmt::kCosBits));
}

TEST_CASE("golden: the exhaustive range check bites on an output stage without its clamp at 0") {
  // The negative lobe then wraps to huge codes: out of 0..1.0, not
  // monotonic, and different from the datapath. n = 1 has no lobe.
  auto no_clamp = [](int64_t sum) { return static_cast<uint32_t>(sum >> (kAF + 16)) & 0x1FFFF; };
  int32_t code = 0;
  const uint32_t bad = range_flags(0, image(0)[1000], no_clamp, &code);
  CHECK(bad == ((1u << 5) | (1u << 8) | (1u << 9)));
  CHECK(code == 1);
  CHECK(range_flags(0, image(0)[1], no_clamp, &code) == 0);
  // The exact reference notices a word off in one bit (bit 10 of a(1000)).
  int differ = 0;
  for (int32_t code = 1; code < kOne; ++code)
    differ += expected(a_field(0, 1000) ^ (1u << 10), 0, code) != golden(0, 1000, code);
  CHECK(differ > 50);  // of the 84 codes above the zero crossing
}
