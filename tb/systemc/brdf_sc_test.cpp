// Unit tests of the SystemC model: the PROM refuses bad images, one sample
// moves one stage per rising edge (as StageValues shows), reset clears every
// stage at once. SystemC elaborates once per process, so ctest runs each
// test case in a process of its own (catch_discover_tests). Catch2's own
// main runs them: sc_start needs no sc_main, and Catch2's prebuilt library
// spares this file the compile of Catch2 itself.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <systemc>

#include "brdf/fixed.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"
#include "brdf_sc/brdf_block.h"

#ifndef BRDF_ROM_DIR
#error "BRDF_ROM_DIR: the directory of the committed PROM images, set by CMake"
#endif

namespace {

using brdf::sc::BrdfBlock;
namespace fmt = brdf::fmt;
namespace fixed = brdf::fixed;

brdf::LoadedProm committed_image() {
  brdf::LoadedProm image = brdf::load_checked_prom(BRDF_ROM_DIR "/a_coeffs.hex");
  REQUIRE(image.error.empty());
  return image;
}

// The block on plain signals, clocked by hand: one call of edge() is one
// rising edge followed by a falling one.
struct Harness {
  sc_core::sc_signal<bool> clk{"clk"}, rst_n{"rst_n"}, in_valid{"in_valid"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kNBits>> n{"n"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kCosBits>> cos{"cos"};
  sc_core::sc_signal<bool> out_valid{"out_valid"}, range_err{"range_err"};
  sc_core::sc_signal<sc_dt::sc_uint<fmt::kOutBits>> spec{"spec"};
  BrdfBlock dut;

  explicit Harness(const brdf::LoadedProm& image) : dut("dut", image) {
    dut.clk(clk);
    dut.rst_n(rst_n);
    dut.in_valid(in_valid);
    dut.n(n);
    dut.cos(cos);
    dut.out_valid(out_valid);
    dut.spec(spec);
    dut.range_err(range_err);
  }
  void settle() { sc_core::sc_start(1, sc_core::SC_NS); }
  void edge() {
    clk.write(true);
    settle();
    clk.write(false);
    settle();
  }
  void drive(bool valid, uint32_t n_in, uint32_t cos_in) {
    in_valid.write(valid);
    n.write(n_in);
    cos.write(cos_in);
  }
};

TEST_CASE("the PROM refuses an image that failed its check or does not fit") {
  brdf::LoadedProm image = committed_image();
  SECTION("failed check") {
    brdf::LoadedProm bad = image;
    bad.error = "x.hex: 1023 lines; expected exactly 1024";
    CHECK_THROWS_WITH(brdf::sc::Prom("prom", bad), "x.hex: 1023 lines; expected exactly 1024");
  }
  SECTION("short") {
    brdf::LoadedProm bad = image;
    bad.words.pop_back();
    CHECK_THROWS_WITH(brdf::sc::Prom("prom", bad), "PROM image: expected 1024 words, got 1023");
  }
  SECTION("word too wide") {
    brdf::LoadedProm bad = image;
    bad.words[5] = 1u << fmt::kAWordDefault;
    CHECK_THROWS_WITH(brdf::sc::Prom("prom", bad), "PROM image: word 5 does not fit 24 bits");
  }
}

TEST_CASE("the block refuses a missing image with load_checked_prom's reason") {
  CHECK_THROWS_WITH(BrdfBlock("dut", std::string(BRDF_ROM_DIR "/missing.hex")),
                    Catch::Contains("missing.hex") && Catch::Contains("cannot read"));
}

TEST_CASE("the block reads the committed image by its path") {
  CHECK_NOTHROW(BrdfBlock("dut", std::string(BRDF_ROM_DIR "/a_coeffs.hex")));
}

TEST_CASE("one sample moves one stage per rising edge") {
  const brdf::LoadedProm image = committed_image();
  Harness h(image);
  h.rst_n.write(false);
  h.edge();
  h.rst_n.write(true);

  const uint32_t n = 1000, cos = 0x0fff0;  // a(1000) = 786.4, t = 0.99976
  const uint32_t c = fixed::rg2_saturate(fixed::decode_cos(cos));
  const uint32_t a = image.words[n];
  h.drive(true, n, cos);
  h.edge();
  h.drive(false, 3, 0x3ffff);  // a bubble behind it, with other data
  brdf::sc::StageValues s = h.dut.stages();
  CHECK(s.valid[0]);
  CHECK(s.rg1 == n);
  CHECK_FALSE(s.range[0]);
  CHECK(s.rg2[0] == c);

  h.edge();
  s = h.dut.stages();
  CHECK(s.valid[1]);
  CHECK_FALSE(s.valid[0]);
  CHECK(s.rg1 == 3);
  CHECK(s.rg2[0] == 0);
  CHECK(s.prom_a == a);
  CHECK(s.mul1 == uint64_t{c} * c);
  CHECK(s.rg2[1] == c);
  CHECK(s.add1 == static_cast<int64_t>(uint64_t{c} * c) - (int64_t{c} << fmt::kCosFrac));

  h.edge();
  s = h.dut.stages();
  CHECK(s.valid[2]);
  CHECK(s.rg2[2] == c);
  CHECK(s.mul2 == fixed::mul2(a, fixed::add1(fixed::mul1(c), c)));
  CHECK(s.add2 == fixed::add2(s.mul2, c, fmt::kAFracDefault));
  CHECK_FALSE(h.out_valid.read());

  h.edge();
  s = h.dut.stages();
  CHECK(s.valid[3]);
  CHECK(s.spec == fixed::spec(a, cos));
  CHECK(h.out_valid.read());
  CHECK(h.spec.read() == fixed::spec(a, cos));
  CHECK_FALSE(h.range_err.read());
  CHECK(h.spec.read() > 0);  // the sample is in the highlight, not clamped
}

TEST_CASE("with 2 squaring stages a sample squares twice and leaves after 6 edges") {
  const brdf::LoadedProm image = brdf::load_checked_prom(BRDF_ROM_DIR "/a_coeffs_k2.hex");
  REQUIRE(image.error.empty());
  REQUIRE(image.squarings == 2);
  Harness h(image);
  CHECK(h.dut.squarings() == 2);
  CHECK(h.dut.latency() == 6);
  h.rst_n.write(false);
  h.edge();
  h.rst_n.write(true);

  const uint32_t n = 1000, cos = 0x0fff0;
  const uint32_t word = image.words[n];
  REQUIRE(fixed::squarings_j(word, 2) == 2);  // n = 1000 uses both stages
  const uint32_t y0 = fixed::spec(fixed::squarings_a(word), cos);
  h.drive(true, n, cos);
  h.edge();
  h.drive(false, 3, 0x3ffff);
  for (int i = 0; i < 3; ++i) h.edge();
  brdf::sc::StageValues s = h.dut.stages();
  CHECK(s.valid[3]);
  CHECK(s.spec == y0);  // the clamp's register: the quadratic, before squaring
  CHECK(s.j[1] == 2);   // j beside it
  CHECK_FALSE(h.out_valid.read());

  h.edge();
  s = h.dut.stages();
  CHECK(s.valid[4]);
  CHECK(s.sq[0] == fixed::square_stage(y0));
  CHECK(s.j[2] == 2);
  CHECK_FALSE(h.out_valid.read());

  h.edge();
  s = h.dut.stages();
  CHECK(s.valid[5]);
  CHECK(s.sq[1] == fixed::square_stage(fixed::square_stage(y0)));
  CHECK(h.out_valid.read());
  CHECK(h.spec.read() == fixed::spec_squarings(2, word, cos));
  CHECK(h.spec.read() != y0);  // the stages did square
}

TEST_CASE("reset clears every stage at once, without a clock edge") {
  Harness h(committed_image());
  h.rst_n.write(true);
  for (uint32_t i = 0; i < fmt::kLatency; ++i) {
    h.drive(true, 1001 + i, 0x0fff0 + i);  // out of range n: range flags set
    h.edge();
  }
  REQUIRE(h.out_valid.read());
  REQUIRE(h.range_err.read());
  REQUIRE(h.spec.read() != 0);

  h.rst_n.write(false);
  h.settle();
  const brdf::sc::StageValues s = h.dut.stages();
  for (int i = 0; i < fmt::kLatency; ++i) {
    CHECK_FALSE(s.valid[i]);
    CHECK_FALSE(s.range[i]);
  }
  CHECK(s.rg1 == 0);
  CHECK(s.rg2[0] == 0);
  CHECK(s.rg2[1] == 0);
  CHECK(s.rg2[2] == 0);
  CHECK(s.prom_a == 0);
  CHECK(s.mul1 == 0);
  CHECK(s.mul2 == 0);
  CHECK(s.spec == 0);
  CHECK_FALSE(h.out_valid.read());
  CHECK_FALSE(h.range_err.read());
  CHECK(h.spec.read() == 0);

  h.edge();  // a clock edge in reset loads nothing
  CHECK(h.dut.stages().rg1 == 0);
}

}  // namespace

// No SystemC banner in the test output: set before main, as SystemC prints
// it when the first module is built.
[[maybe_unused]] const bool kNoBanner = setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0) == 0;

// libsystemc refers to sc_main, which its own main would call; Catch2's main
// runs instead, so this is never called.
int sc_main(int /*argc*/, char* /*argv*/[]) { return 1; }
