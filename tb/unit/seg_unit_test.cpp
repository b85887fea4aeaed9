// The segmented quadratic's golden model (brdf/seg_unit.h, docs/seg.md):
// each stage on inputs whose results follow from the definitions by hand
// or from exact (128-bit) arithmetic written here, the set map against its
// definition, the fit's checks and the faults they catch, and the unit's
// properties and accuracy at every cos code of every n.
#include "brdf/seg_unit.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/format.h"

namespace sg = brdf::seg;
namespace fmt = brdf::fmt;

namespace {

// REQUIRE at a cost only when it fails: the loops below test millions of codes.
#define SEG_REQUIRE(cond)       \
  do {                          \
    if (!(cond)) REQUIRE(cond); \
  } while (false)

const std::vector<uint64_t>& table() {
  static const std::vector<uint64_t> t = sg::seg_table();
  return t;
}

// Every n under the plain build; a spread of them under the sanitizers
// (the same code paths; their time counts twice in CI).
std::vector<int> all_n() {
  std::vector<int> ns;
  for (int n = 1; n <= fmt::kNMax; n += BRDF_SEG_QUICK ? 37 : 1) ns.push_back(n);
  if (ns.back() != fmt::kNMax) ns.push_back(fmt::kNMax);
  return ns;
}

}  // namespace

TEST_CASE("seg: the formats fit together") {
  // Every segment is at most 2.0 wide, so v fits UQ1.15.
  for (int i = 0; i < sg::kSegments; ++i)
    CHECK(((sg::kBoundaries[i + 1] - sg::kBoundaries[i]) << sg::kBoundaryShift) >> sg::kVShift <=
          (1u << sg::kVBits));
  CHECK(static_cast<uint64_t>(fmt::kNMax) * (fmt::kCosOne - 1) < (uint64_t{1} << sg::kXBits));
  CHECK(sg::kWordBits == 54);
  CHECK(sg::set_of(fmt::kNMax) == sg::kSets - 1);
  CHECK(sg::kSets <= (1 << sg::kSetBits));
  CHECK(sg::kCShift == 28);
  CHECK(sg::kOutShift == 30);
}

TEST_CASE("seg: the set of n, by hand and against its definition") {
  CHECK(sg::set_of(1) == 1);
  CHECK(sg::set_of(63) == 63);
  CHECK(sg::set_of(64) == 64);
  CHECK(sg::set_of(71) == 64);
  CHECK(sg::set_of(72) == 65);
  CHECK(sg::set_of(127) == 71);
  CHECK(sg::set_of(128) == 72);
  CHECK(sg::set_of(143) == 72);
  CHECK(sg::set_of(512) == 88);
  CHECK(sg::set_of(1000) == 95);
  CHECK(sg::n_range(0).lo > sg::n_range(0).hi);
  CHECK(sg::n_range(64).lo == 64);
  CHECK(sg::n_range(64).hi == 71);
  CHECK(sg::n_range(95).lo == 960);
  CHECK(sg::n_range(95).hi == 1000);
  // Above 63: the leading one and the three bits below it, in order.
  for (uint32_t n = 64; n <= 1000; ++n) {
    const int e = static_cast<int>(std::floor(std::log2(static_cast<double>(n))));
    const uint32_t m = (n >> (e - 3)) & 7;
    CHECK(sg::set_of(n) == 64 + 8 * static_cast<uint32_t>(e - 6) + m);
  }
}

TEST_CASE("seg: the address stage by hand") {
  // c = 1.0: s = 0, the one flag.
  sg::Addressed a = sg::address_stage(1000, 0);
  CHECK(a.one);
  CHECK_FALSE(a.zero);
  CHECK(a.address == 95u * 8);
  // c = 0: s = 1.0, the zero flag; the multiplier sees 0.
  a = sg::address_stage(5, 65536);
  CHECK(a.zero);
  CHECK(a.address == 5u * 8);
  // n = 1000, one LSB below 1.0: x = 1000, segment 0, v = 500.
  a = sg::address_stage(1000, 1);
  CHECK(a.address == 95u * 8);
  CHECK(a.v == 500);
  // n = 8, s = 0.5: u = 4.0, segment 6 (3.875 .. 5.5), v = 0.125 in UQ1.15.
  a = sg::address_stage(8, 32768);
  CHECK(a.address == 8u * 8 + 6);
  CHECK(a.v == 4096);
  CHECK_FALSE(a.zero);
  // n = 16, s = 0.5: u = 8 >= 7.5, the tail.
  CHECK(sg::address_stage(16, 32768).zero);
  // Exactly on a boundary: u = 0.375 is segment 1 with v = 0.
  a = sg::address_stage(3, 8192);  // x = 24576 = 3 << 13
  CHECK((a.address & 7) == 1);
  CHECK(a.v == 0);
}

TEST_CASE("seg: MUL1 and MUL2 against exact arithmetic") {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200000; ++i) {
    const uint32_t A = rng() & 0xffff, bm = rng() & 0x7ffff, c = rng() & 0x7ffff;
    const uint32_t v = rng() & 0xffff;
    const bool zero = (rng() & 15) == 0, one = (rng() & 15) == 0;
    const __int128 qm_exact = ((static_cast<__int128>(bm) << 13) - static_cast<__int128>(A) * v) &
                              ((static_cast<__int128>(1) << 32) - 1);
    const uint32_t qm = sg::mul1_stage(A, bm, v);
    SEG_REQUIRE(static_cast<__int128>(qm) == qm_exact);
    __int128 p = (static_cast<__int128>(c) << 28) - static_cast<__int128>(qm) * v +
                 (static_cast<__int128>(1) << 29);
    __int128 y = p >= 0 ? p / (static_cast<__int128>(1) << 30)
                        : -((-p + (static_cast<__int128>(1) << 30) - 1) >> 30);
    const __int128 expect = one ? 65536 : zero ? 0 : y < 0 ? 0 : y > 65536 ? 65536 : y;
    SEG_REQUIRE(static_cast<__int128>(sg::mul2_stage(qm, v, c, zero, one)) == expect);
  }
}

TEST_CASE("seg: the fit is exact where t^n is a quadratic (n = 1, 2)") {
  for (int set : {1, 2})
    for (int seg = 0; seg < sg::kSegments; ++seg) {
      const sg::RealFit f = sg::fit_segment(set, seg);
      if (f.used) CHECK(f.error < 1e-12);
    }
  // n = 1 reaches u < 1: three segments; every set from 8 on reaches all.
  int used = 0;
  for (int seg = 0; seg < sg::kSegments; ++seg) used += sg::fit_segment(1, seg).used;
  CHECK(used == 3);
  for (int seg = 0; seg < sg::kSegments; ++seg) CHECK(sg::fit_segment(8, seg).used);
}

TEST_CASE("seg: the table passes its checks, and they catch a planted fault") {
  REQUIRE(sg::check_seg_table(table()).empty());
  // Segment 3 of set 70 starting above segment 2's end: C raised.
  std::vector<uint64_t> t = table();
  const size_t at = 70 * 8 + 3;
  sg::Coeffs k = sg::unpack(t[at]);
  k.c += 4096;
  t[at] = sg::pack(k);
  CHECK(sg::check_seg_table(t) == "set 70 segment 3: starts above the previous segment's end");
  // The same segment turning up within itself: A at its largest.
  t = table();
  k = sg::unpack(t[at]);
  k.a = 0xffff;
  t[at] = sg::pack(k);
  CHECK(sg::check_seg_table(t).find("set 70 segment 3: increases within the segment") == 0);
  t.pop_back();
  CHECK(sg::check_seg_table(t).find("1023 words") != std::string::npos);
}

TEST_CASE("seg: monotonic, in [0, 1.0], exactly 0 and 1.0 at the ends, at every code") {
  for (int n : all_n()) {
    uint32_t prev = 0;
    for (uint32_t c = 0; c <= static_cast<uint32_t>(fmt::kCosOne); ++c) {
      const uint32_t s = sg::seg_spec(table(), static_cast<uint32_t>(n), c);
      SEG_REQUIRE(s <= fmt::kOutOne);
      SEG_REQUIRE(s >= prev);
      prev = s;
    }
    SEG_REQUIRE(sg::seg_spec(table(), static_cast<uint32_t>(n), 0) == 0);
    SEG_REQUIRE(sg::seg_spec(table(), static_cast<uint32_t>(n), fmt::kCosOne) == fmt::kOutOne);
  }
  // The raw codes: cos <= 0 gives 0, cos >= 1.0 gives 1.0; n = 0 acts as 1
  // and n > 1000 as 1000, with the range flag.
  for (uint32_t n : {0u, 1u, 500u, 1000u, 1001u, 1023u}) {
    for (uint32_t cos : {0x20000u, 0x3ffffu, 0x00000u}) CHECK(sg::seg_unit(table(), n, cos).spec == 0);
    for (uint32_t cos : {0x10000u, 0x1ffffu}) CHECK(sg::seg_unit(table(), n, cos).spec == 65536);
    CHECK(sg::seg_unit(table(), n, 0x0c000).range_err == brdf::fixed::range_error(n));
  }
  CHECK(sg::seg_unit(table(), 0, 0x0c000).spec == sg::seg_unit(table(), 1, 0x0c000).spec);
  CHECK(sg::seg_unit(table(), 1023, 0x0fff0).spec == sg::seg_unit(table(), 1000, 0x0fff0).spec);
}

TEST_CASE("seg: within 0.1 % where cos^n >= 0.56 and 0.01 everywhere, at every code") {
  double worst_rel = 0, worst_abs = 0;
  for (int n : all_n())
    for (uint32_t c = 0; c <= static_cast<uint32_t>(fmt::kCosOne); ++c) {
      const double exact = std::pow(static_cast<double>(c) / fmt::kCosOne, n);
      const double got = static_cast<double>(sg::seg_spec(table(), n, c)) / fmt::kOutOne;
      const double abs = std::fabs(got - exact);
      worst_abs = std::max(worst_abs, abs);
      if (exact >= 0.56) worst_rel = std::max(worst_rel, abs / exact);
    }
  INFO("worst relative " << worst_rel << ", absolute " << worst_abs);
  CHECK(worst_rel <= 0.001);
  CHECK(worst_abs <= 0.01);
}
