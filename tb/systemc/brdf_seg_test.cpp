// Unit tests of the SystemC segmented quadratic (BrdfSeg, rtl/brdf_seg.v):
// the PROM refuses bad images, a sample moves one stage per rising edge and
// leaves after 4 (every register checked against the golden stages), reset
// clears every register at once, and the flags (range, zero, one) ride
// with their sample and force 0 and 1.0 whatever the PROM holds. Each test
// case runs in a process of its own, as brdf_sc_test.cpp's.
#include "brdf_sc/brdf_seg.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/seg_image.h"
#include "brdf/seg_unit.h"
#include "clocked_harness.h"

#ifndef BRDF_ROM_DIR
#error "BRDF_ROM_DIR: the directory of the committed PROM images, set by CMake"
#endif

namespace {

using brdf::sc::BrdfSeg;
using brdf::sc::SegStageValues;
namespace fmt = brdf::fmt;
namespace seg = brdf::seg;

seg::LoadedSegTable committed_seg() {
  seg::LoadedSegTable image = seg::load_checked_seg_table(BRDF_ROM_DIR "/seg");
  REQUIRE(image.error.empty());
  return image;
}

// BrdfSeg on the harness's signals, and a second one (another image) on
// them with outputs of its own; reset once.
struct SegHarness : brdf::sc_test::ClockedHarness {
  BrdfSeg dut;
  sc_core::sc_signal<bool> valid2{"valid2"}, range2{"range2"};
  brdf::sc_test::SpecSignal spec2{"spec2"};
  std::unique_ptr<BrdfSeg> dut2;

  explicit SegHarness(const seg::LoadedSegTable& image, const seg::LoadedSegTable* second = nullptr)
      : dut("dut", image) {
    bind(dut, out_valid, spec, range_err);
    if (second) {
      dut2 = std::make_unique<BrdfSeg>("dut2", *second);
      bind(*dut2, valid2, spec2, range2);
    }
    rst_n.write(false);
    edge();
    rst_n.write(true);
  }
};

// The golden unit's answer for raw input bits.
seg::SegResult golden(const std::vector<uint64_t>& table, uint32_t n, uint32_t cos) {
  return seg::seg_unit(table, n, cos);
}

// Every register of the stage values, false when one is not 0.
bool all_zero(const SegStageValues& s) {
  return s.n_q == 0 && !s.range_err_q1 && s.s_q == fmt::kCosOne && !s.valid_q1 && s.data_q == 0 &&
         s.v_q2 == 0 && !s.zero_q2 && !s.one_q2 && !s.valid_q2 && !s.range_err_q2 && s.qm_q3 == 0 &&
         s.v_q3 == 0 && s.c0_q3 == 0 && !s.zero_q3 && !s.one_q3 && !s.valid_q3 && !s.range_err_q3 &&
         s.spec_q == 0 && !s.valid_q4 && !s.range_err_q4;
}

TEST_CASE("the segmented quadratic's PROM refuses an image that failed its check or does not fit") {
  seg::LoadedSegTable image = committed_seg();
  SECTION("failed check") {
    seg::LoadedSegTable bad = image;
    bad.error = "seg8.hex: 1023 lines; expected exactly 1024";
    CHECK_THROWS_WITH(BrdfSeg("dut", bad), "seg8.hex: 1023 lines; expected exactly 1024");
  }
  SECTION("short") {
    image.words.pop_back();
    CHECK_THROWS_WITH(BrdfSeg("dut", image), "segmented PROM image: expected 1024 words, got 1023");
  }
  SECTION("word too wide") {
    image.words[7] = uint64_t{1} << seg::kWordBits;
    CHECK_THROWS_WITH(BrdfSeg("dut", image), "segmented PROM image: word 7 does not fit 54 bits");
  }
  SECTION("missing directory") {
    CHECK_THROWS_WITH(BrdfSeg("dut", std::string(BRDF_ROM_DIR "/missing")),
                      Catch::Contains("missing") && Catch::Contains("cannot read"));
  }
}

TEST_CASE("a sample of the segmented quadratic moves one stage per edge and leaves after 4") {
  const seg::LoadedSegTable image = committed_seg();
  SegHarness h(image);
  const uint32_t n = 500, cos = 0x0ff00;  // u = 500 / 256: segment 5
  const uint32_t c = brdf::fixed::rg2_saturate(brdf::fixed::decode_cos(cos));
  const seg::Addressed ad = seg::address_stage(n, seg::one_minus(c));
  const seg::Coeffs k = seg::unpack(image.words[ad.address]);
  const uint32_t qm = seg::mul1_stage(k.a, k.bm, ad.v);
  const seg::SegResult want = golden(image.words, n, cos);
  REQUIRE(want.spec != 0);
  REQUIRE(want.spec != fmt::kOutOne);

  h.drive(true, n, cos);
  h.edge();
  h.drive(false, 3, 0x1ffff);  // a bubble behind it, with other data
  SegStageValues s = h.dut.stages();
  CHECK(s.valid_q1);
  CHECK(s.n_q == n);
  CHECK(s.s_q == seg::one_minus(c));
  CHECK_FALSE(h.out_valid.read());
  h.edge();
  s = h.dut.stages();
  CHECK(s.valid_q2);
  CHECK_FALSE(s.valid_q1);
  CHECK(s.data_q == image.words[ad.address]);
  CHECK(s.v_q2 == ad.v);
  CHECK_FALSE(s.zero_q2);
  CHECK_FALSE(s.one_q2);
  CHECK_FALSE(h.out_valid.read());
  h.edge();
  s = h.dut.stages();
  CHECK(s.valid_q3);
  CHECK(s.qm_q3 == qm);
  CHECK(s.v_q3 == ad.v);
  CHECK(s.c0_q3 == k.c);
  CHECK_FALSE(h.out_valid.read());
  h.edge();
  s = h.dut.stages();
  CHECK(s.valid_q4);
  CHECK(h.out_valid.read());
  CHECK(s.spec_q == want.spec);
  CHECK(h.spec.read() == want.spec);
  CHECK_FALSE(h.range_err.read());
  h.edge();  // the bubble: n = 3, cos above 1.0 (one)
  CHECK_FALSE(h.out_valid.read());
  CHECK(h.spec.read() == fmt::kOutOne);
}

TEST_CASE("reset clears every register of the segmented quadratic at once, without a clock edge") {
  SegHarness h(committed_seg());
  // Every stage busy with data that sets every register: n out of range,
  // cos at 1.0 (one) and at 0 (zero), a sample in the middle of a segment.
  const uint32_t samples[][2] = {{0, 0x10000}, {1023, 0}, {700, 0x0ff80}, {40, 0x0f000}};
  for (const auto& v : samples) {
    h.drive(true, v[0], v[1]);
    h.edge();
  }
  SegStageValues s = h.dut.stages();
  CHECK(s.valid_q4);
  CHECK(s.range_err_q4);
  CHECK(s.range_err_q3);
  CHECK(s.zero_q3);
  CHECK(s.spec_q == fmt::kOutOne);
  CHECK(s.data_q != 0);
  CHECK(s.qm_q3 != 0);
  CHECK(s.n_q == 40);
  h.rst_n.write(false);
  h.settle();
  CHECK(all_zero(h.dut.stages()));
  CHECK_FALSE(h.out_valid.read());
  CHECK(h.spec.read() == 0);
  CHECK_FALSE(h.range_err.read());
  // Held in reset, edges change nothing.
  h.drive(true, 500, 0x0ff00);
  h.edge();
  CHECK(all_zero(h.dut.stages()));
}

TEST_CASE("the segmented quadratic's flags ride with their sample and force 0 and 1.0") {
  // Every word all ones in one model, all zeros in a second beside it: the
  // flags and the clamp alone decide the ends (all ones would give 1.0
  // without the zero flag, all zeros 0 without the one flag).
  seg::LoadedSegTable ones = committed_seg(), zeros = committed_seg();
  for (uint64_t& w : ones.words) w = (uint64_t{1} << seg::kWordBits) - 1;
  for (uint64_t& w : zeros.words) w = 0;
  SegHarness h(ones, &zeros);
  struct Case {
    uint32_t n, cos, spec;
    bool range_err;
  };
  const Case cases[] = {
      {0, 0x10000, fmt::kOutOne, true},     // c = 1.0: one; n = 0 out of range
      {1001, 0x20000, 0, true},             // cos negative: c = 0, zero
      {500, 0x1ffff, fmt::kOutOne, false},  // cos above 1.0 saturates: one
      {1000, 0x0e000, 0, false},            // u = 125 beyond U_8: zero
      {1, 0, 0, false},                     // c = 0: zero
  };
  for (size_t i = 0; i < std::size(cases) + seg::kLatency - 1; ++i) {
    if (i < std::size(cases))
      h.drive(true, cases[i].n, cases[i].cos);
    else
      h.drive(false, 0, 0);
    h.edge();
    if (i + 1 < seg::kLatency) {
      CHECK_FALSE(h.out_valid.read());
      CHECK_FALSE(h.valid2.read());
      continue;
    }
    const Case& c = cases[i + 1 - seg::kLatency];
    INFO("n " << c.n << " cos " << c.cos);
    for (const BrdfSeg* m : {&h.dut, h.dut2.get()}) {
      const bool zero_prom = m == h.dut2.get();
      INFO((zero_prom ? "all zeros" : "all ones"));
      CHECK((zero_prom ? h.valid2 : h.out_valid).read());
      CHECK((zero_prom ? h.spec2 : h.spec).read() == c.spec);
      CHECK((zero_prom ? h.range2 : h.range_err).read() == c.range_err);
      CHECK(m->evaluate(c.n, c.cos).spec == c.spec);
      CHECK(m->evaluate(c.n, c.cos).range_err == c.range_err);
    }
  }
}

TEST_CASE(
    "the segmented quadratic's model equals the golden unit on the committed image's hard cases") {
  const seg::LoadedSegTable image = committed_seg();
  SegHarness h(image);
  // Each boundary of u for n = 1, 63, 64, 1000, one code either side.
  std::vector<uint32_t> codes = {0, 1, 0x0ffff, 0x10000, 0x10001, 0x1ffff, 0x20000, 0x3ffff};
  for (uint32_t n : {1u, 63u, 64u, 1000u})
    for (uint32_t b : seg::kBoundaries) {
      const uint32_t s = (b << seg::kBoundaryShift) / n;  // x = n s near the boundary
      for (int d = -1; d <= 1; ++d)
        if (s + d <= 0x10000) codes.push_back(0x10000 - s - d);
    }
  for (uint32_t n : {0u, 1u, 63u, 64u, 65u, 1000u, 1001u})
    for (uint32_t cos : codes) {
      const seg::SegResult want = golden(image.words, n, cos);
      const BrdfSeg::Result got = h.dut.evaluate(n, cos);
      INFO("n " << n << " cos " << cos);
      CHECK(got.spec == want.spec);
      CHECK(got.range_err == want.range_err);
    }
}

}  // namespace
