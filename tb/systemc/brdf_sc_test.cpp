// Unit tests of the SystemC model: the PROM refuses bad images, one sample
// moves one stage per rising edge (as StageValues shows), reset clears every
// stage at once; the pipelined block (Pipeline = 1) takes 9 + 2k edges and
// gives the paper's results. SystemC elaborates once per process, so ctest runs each
// test case in a process of its own (catch_discover_tests). Catch2's own
// main runs them: sc_start needs no sc_main, and Catch2's prebuilt library
// spares this file the compile of Catch2 itself.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <systemc>
#include <vector>

#include "brdf/fixed.h"
#include "brdf/prom.h"
#include "brdf/prom_image.h"
#include "brdf/squarings.h"
#include "brdf_sc/brdf_block.h"
#include "clocked_harness.h"

#ifndef BRDF_ROM_DIR
#error "BRDF_ROM_DIR: the directory of the committed PROM images, set by CMake"
#endif

namespace {

using brdf::sc::BrdfBlock;
namespace fmt = brdf::fmt;
namespace fixed = brdf::fixed;

// The committed image of k squaring stages.
brdf::LoadedProm committed_image(int k = 0) {
  brdf::LoadedProm image =
      brdf::load_checked_prom(BRDF_ROM_DIR "/" + brdf::prom_basename(k) + ".hex");
  REQUIRE(image.error.empty());
  REQUIRE(image.squarings == k);
  return image;
}

using brdf::sc_test::SpecSignal;

// A further block on a harness's clock and inputs, with outputs of its own.
struct Unit {
  sc_core::sc_signal<bool> out_valid, range_err;
  SpecSignal spec;
  BrdfBlock block;
  Unit(const std::string& name, const brdf::LoadedProm& image, int pipeline)
      : out_valid((name + "_out_valid").c_str()),
        range_err((name + "_range_err").c_str()),
        spec((name + "_spec").c_str()),
        block(name.c_str(), image, pipeline) {}
};

// The block on the harness's signals; add() puts more blocks beside it.
struct Harness : brdf::sc_test::ClockedHarness {
  BrdfBlock dut;
  std::vector<std::unique_ptr<Unit>> units;

  explicit Harness(const brdf::LoadedProm& image, int pipeline = 0) : dut("dut", image, pipeline) {
    bind(dut, out_valid, spec, range_err);
  }
  Unit& add(const std::string& name, const brdf::LoadedProm& image, int pipeline) {
    units.push_back(std::make_unique<Unit>(name, image, pipeline));
    Unit& u = *units.back();
    bind(u.block, u.out_valid, u.spec, u.range_err);
    return u;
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
  const brdf::LoadedProm image = committed_image(2);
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

// The pipelined block (Pipeline = 1): four of them, k = 0 .. 3, on one
// clock. One valid sample, then bubbles: each block's out_valid is high for
// exactly one cycle, after 9 + 2k edges, with the golden result. Every n is
// in range: range_err stays low throughout, the cycles after the reset
// included (RG1's reset value 0 is no sample).
TEST_CASE("the pipelined block puts a sample out after 9 + 2k edges for every k") {
  std::vector<brdf::LoadedProm> images;
  for (int k = 0; k <= fmt::kMaxSquarings; ++k) images.push_back(committed_image(k));
  Harness h(images[0], 1);
  for (int k = 1; k <= fmt::kMaxSquarings; ++k) h.add("p1_k" + std::to_string(k), images[k], 1);
  std::vector<BrdfBlock*> blocks{&h.dut};
  std::vector<sc_core::sc_signal<bool>*> valid{&h.out_valid}, range{&h.range_err};
  std::vector<SpecSignal*> spec{&h.spec};
  for (const auto& u : h.units) {
    blocks.push_back(&u->block);
    valid.push_back(&u->out_valid);
    range.push_back(&u->range_err);
    spec.push_back(&u->spec);
  }
  h.rst_n.write(false);
  h.edge();
  h.rst_n.write(true);

  const uint32_t n = 1000, cos = 0x0fff0;
  h.drive(true, n, cos);
  std::vector<int> at(blocks.size(), 0), pulses(blocks.size(), 0), range_errs(blocks.size(), 0);
  std::vector<uint32_t> got(blocks.size(), 0);
  for (int edge = 1; edge <= fmt::kLatencyMax + 3; ++edge) {
    h.edge();
    h.drive(false, 3, 0x3ffff);  // bubbles, with other data
    for (size_t k = 0; k < blocks.size(); ++k) {
      range_errs[k] += range[k]->read();
      if (!valid[k]->read()) continue;
      at[k] = edge;
      ++pulses[k];
      got[k] = static_cast<uint32_t>(spec[k]->read());
    }
  }
  for (int k = 0; k <= fmt::kMaxSquarings; ++k) {
    INFO("k = " << k);
    CHECK(blocks[k]->pipeline() == 1);
    CHECK(blocks[k]->latency() == 9 + 2 * k);
    CHECK(pulses[k] == 1);
    CHECK(at[k] == 9 + 2 * k);
    CHECK(got[k] == fixed::spec_squarings(k, images[k].words[n], cos));
    CHECK(range_errs[k] == 0);
  }
  CHECK(got[3] != got[0]);  // the stages did square
}

// Each k's pipelined block beside the paper's, on one stimulus: every code
// class of n (out of range, the ends, the middle) and of cos (negative, 0,
// the LSBs, 1.0 and above), back to back, with bubbles. Sample i is
// sampled at edge i; each block shows its result latency - 1 edges later.
TEST_CASE("the pipelined block gives the paper's results cycle for cycle after its latency") {
  Harness h(committed_image(0), 1);
  h.add("p0_k0", committed_image(0), 0);
  for (int k = 1; k <= fmt::kMaxSquarings; ++k) {
    h.add("p1_k" + std::to_string(k), committed_image(k), 1);
    h.add("p0_k" + std::to_string(k), committed_image(k), 0);
  }
  struct Out {
    bool valid, range_err;
    uint32_t spec;
    bool operator==(const Out& o) const {
      return valid == o.valid && range_err == o.range_err && spec == o.spec;
    }
  };
  // outs[b][e]: block b's outputs after edge e (b: the dut, then the units).
  std::vector<std::vector<Out>> outs(1 + h.units.size());
  auto record = [&] {
    outs[0].push_back(
        {h.out_valid.read(), h.range_err.read(), static_cast<uint32_t>(h.spec.read())});
    for (size_t u = 0; u < h.units.size(); ++u)
      outs[u + 1].push_back({h.units[u]->out_valid.read(), h.units[u]->range_err.read(),
                             static_cast<uint32_t>(h.units[u]->spec.read())});
  };
  h.rst_n.write(false);
  h.edge();
  record();
  h.rst_n.write(true);
  const uint32_t ns[] = {0, 1, 2, 3, 500, 777, 999, 1000, 1001, 1023};
  const uint32_t coses[] = {0x00000, 0x00001, 0x00002, 0x08000, 0x0c000, 0x0f000, 0x0ff00, 0x0fff0,
                            0x0fffe, 0x0ffff, 0x10000, 0x10001, 0x1ffff, 0x20000, 0x3ffff};
  int samples = 0;
  for (const uint32_t n : ns)
    for (const uint32_t cos : coses) {
      h.drive(samples % 7 != 6, n, cos);
      h.edge();
      record();
      ++samples;
    }
  h.drive(false, 0, 0);
  for (int i = 0; i < fmt::kLatencyMax; ++i) {
    h.edge();
    record();
  }
  // Sample i (1 .. samples) at edge i: its result after edge i + latency - 1.
  const std::vector<BrdfBlock*> pairs[2] = {
      {&h.dut, &h.units[1]->block, &h.units[3]->block, &h.units[5]->block},
      {&h.units[0]->block, &h.units[2]->block, &h.units[4]->block, &h.units[6]->block}};
  int nonzero = 0;
  for (int k = 0; k <= fmt::kMaxSquarings; ++k) {
    const size_t piped = k == 0 ? 0 : 2 * k, paper = 2 * k + 1;
    const int lp = pairs[0][k]->latency(), l0 = pairs[1][k]->latency();
    REQUIRE(lp == l0 + 5 + k);
    for (int i = 1; i <= samples; ++i) {
      INFO("k = " << k << ", sample " << i);
      CHECK(outs[piped][i + lp - 1] == outs[paper][i + l0 - 1]);
      nonzero += outs[piped][i + lp - 1].spec != 0;
    }
  }
  CHECK(nonzero > 4 * 20);  // results, not only clamped zeros
}

// The pipelined block's registers by name: its own path's, the flags'
// lines and the output stages'.
std::vector<std::pair<std::string, uint64_t>> pipelined_registers(const brdf::sc::StageValues& s,
                                                                  int latency, int k) {
  const brdf::sc::PipeStageValues& p = s.pipe;
  std::vector<std::pair<std::string, uint64_t>> r = {{"n_loaded", p.n_loaded},
                                                     {"e_q2", p.e_q2},
                                                     {"m_lo_q3", p.m_lo_q3},
                                                     {"m_hi_q3", p.m_hi_q3},
                                                     {"m_q4", p.m_q4},
                                                     {"p00", p.p00},
                                                     {"p01", p.p01},
                                                     {"p10", p.p10},
                                                     {"p11", p.p11},
                                                     {"sum", p.sum},
                                                     {"carry", p.carry},
                                                     {"chunks_q7", p.chunks_q7},
                                                     {"candidates_q8", p.candidates_q8},
                                                     {"spec_q", s.spec},
                                                     {"rg1", s.rg1},
                                                     {"rg2", s.rg2[0]},
                                                     {"prom_a", s.prom_a}};
  for (int i = 0; i < 4; ++i) r.emplace_back("c_line[" + std::to_string(i) + "]", p.c_line[i]);
  for (int i = 0; i < 2; ++i) r.emplace_back("a_line[" + std::to_string(i) + "]", p.a_line[i]);
  for (int i = 0; i < brdf::sc::kJCopiesPipelined + 2 * k; ++i)
    r.emplace_back("j[" + std::to_string(i) + "]", p.j[i]);
  for (int i = 0; i < k; ++i) {
    const std::string sq = "sq" + std::to_string(i + 1) + ".";
    r.emplace_back(sq + "lo_q", p.sq_lo[i]);
    r.emplace_back(sq + "hi_q", p.sq_hi[i]);
    r.emplace_back(sq + "y_in_q", p.sq_y_in[i]);
    r.emplace_back(sq + "y_q", s.sq[i]);
  }
  for (int i = 0; i < latency; ++i) {
    r.emplace_back("valid[" + std::to_string(i) + "]", s.valid[i]);
    r.emplace_back("range[" + std::to_string(i) + "]", s.range[i]);
  }
  return r;
}

// Every register of the pipelined block (k = 3) holds a sample, not 0, and
// falls to 0 when rst_n does, without a clock edge. The samples, all with n
// out of range, have t near 1 (a result that squares), but the one in
// stage 3: 1 - t is below 2^-12 there, and MUL1's upper piece 0, so
// that one has t near 0.75.
TEST_CASE("reset clears every stage of the pipelined block at once") {
  const int k = fmt::kMaxSquarings;
  Harness h(committed_image(k), 1);
  h.rst_n.write(true);
  const int latency = h.dut.latency();
  for (int i = 0; i < latency; ++i) {
    // Sample i sits in stage latency - i once all are in.
    const bool in_stage_3 = latency - i == 3;
    h.drive(true, 1001 + static_cast<uint32_t>(i), in_stage_3 ? 0x0c123u : 0x0fff0u + i);
    h.edge();
  }
  REQUIRE(h.out_valid.read());
  REQUIRE(h.range_err.read());
  for (const auto& [name, value] : pipelined_registers(h.dut.stages(), h.dut.latency(), k)) {
    INFO(name << " before the reset");
    CHECK(value != 0);
  }

  h.rst_n.write(false);
  h.settle();
  for (const auto& [name, value] : pipelined_registers(h.dut.stages(), h.dut.latency(), k)) {
    INFO(name << " in reset");
    CHECK(value == 0);
  }
  CHECK_FALSE(h.out_valid.read());
  CHECK_FALSE(h.range_err.read());
  CHECK(h.spec.read() == 0);
}

// The pipelined squaring stage (both halves: y'^2 in pieces, joined and
// rounded) against the paper's squarer, at every y of 0 .. 1.0, every j and
// every stage: with sc_exhaustive_p1_k0, which proves the quadratic path,
// and sc_exhaustive_k1..k3, which prove the paper's squarers, the proof of
// the pipelined block's every k.
TEST_CASE("the pipelined squaring stage equals the paper's at every y and j of every stage") {
  for (int stage = 1; stage <= fmt::kMaxSquarings; ++stage) {
    const std::string name = std::to_string(stage);
    const brdf::sc::Squarer paper(("paper" + name).c_str(), stage);
    const brdf::sc::SplitSquarer piped(("piped" + name).c_str(), stage);
    int differ = 0, squared = 0;
    for (uint32_t j = 0; j <= fmt::kMaxSquarings; ++j)
      for (uint32_t y = 0; y <= fmt::kOutOne; ++y) {
        const brdf::sc::Spec want = paper.eval(y, j);
        differ += piped.eval(y, j) != want;
        squared += want != y;
      }
    INFO("stage " << stage);
    CHECK(differ == 0);
    CHECK(squared > 60000);  // the stages that square did
  }
}

TEST_CASE("the block refuses a pipeline other than 0 or 1") {
  CHECK_THROWS_WITH(BrdfBlock("dut", committed_image(), 2), "pipeline 2; expected 0..1");
}

}  // namespace

// No SystemC banner in the test output: set before main, as SystemC prints
// it when the first module is built.
[[maybe_unused]] const bool kNoBanner = setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0) == 0;

// libsystemc refers to sc_main, which its own main would call; Catch2's main
// runs instead, so this is never called.
int sc_main(int /*argc*/, char* /*argv*/[]) { return 1; }
