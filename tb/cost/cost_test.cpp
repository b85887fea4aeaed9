// The cost sweep's own parts: the configurations file, the accuracy figures
// against brdf::code_errors, the input-precision figures, the nextpnr report
// parser, the best of the seeds, the Pareto front and the report's columns.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>

#include "brdf/cli.h"
#include "brdf/error_sweep.h"
#include "brdf/fixed.h"
#include "brdf/methods.h"
#include "brdf/pow_unit.h"
#include "brdf/seg_unit.h"
#include "brdf/prom.h"
#include "code_accuracy.h"
#include "config.h"
#include "flow.h"
#include "pareto.h"
#include "precision.h"
#include "report.h"
#include "results.h"

namespace {

namespace fmt = brdf::fmt;
using namespace brdf::cost;
using brdf::cli::parse_n_list;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string parse_error(const std::string& text) {
  std::string error;
  parse_configs(text, "c.txt", error);
  return error;
}

// A block row, then the line given: both parsed.
std::vector<HwConfig> block_and_row(const std::string& line) {
  std::string error;
  std::vector<HwConfig> c = parse_configs("a 0 16 24 14\n" + line, "c.txt", error);
  REQUIRE(error.empty());
  REQUIRE(c.size() == 2);
  return c;
}

// Each (configs.txt text, the one-line error it gives).
template <size_t N>
void check_parse_errors(const std::pair<const char*, const char*> (&cases)[N]) {
  for (const auto& [text, expected] : cases) {
    CAPTURE(text);
    CHECK(parse_error(text) == expected);
  }
}

// Rows without the keys pipeline= and outreg=, with either or both, in
// either order: a, p, q, s, t, u, v.
std::vector<HwConfig> key_rows() {
  std::string error;
  const std::vector<HwConfig> c = parse_configs(
      "a 0 16 24 14\n"
      "p 1 16 24 14 pipeline=1\n"
      "q 1 16 24 14 block pipeline=0\n"
      "s 1 16 24 14 stream pipeline=1 outreg=1\n"
      "t 1 16 24 14 stream outreg=0 pipeline=1\n"
      "u 1 16 24 14 stream\n"
      "v 1 16 24 14 stream outreg=1\n",
      "c.txt", error);
  REQUIRE(error.empty());
  REQUIRE(c.size() == 7);
  return c;
}

}  // namespace

TEST_CASE("the committed configs.txt parses, the paper first") {
  std::string error;
  const std::vector<HwConfig> c = parse_configs(read_file(BRDF_COST_CONFIGS), "configs.txt", error);
  REQUIRE(error.empty());
  REQUIRE(c.size() >= 4);
  CHECK(c[0].id == "paper");
  CHECK(c[0].k == 0);
  CHECK(c[0].default_widths());
  CHECK(c[0].cos_bits() == fmt::kCosBits);
  CHECK(c[0].out_bits() == fmt::kOutBits);
  CHECK(c[0].latency() == fmt::kLatency);
  for (int k = 1; k <= 3; ++k) {
    const HwConfig* q = find_config(c, "k" + std::to_string(k));
    REQUIRE(q);
    CHECK(q->k == k);
    CHECK(q->latency() == fmt::kLatency + k);
    CHECK(q->default_widths());
  }
}

TEST_CASE("configs.txt errors name the line and the field") {
  // (configs.txt text, the error it gives)
  const std::pair<const char*, const char*> cases[] = {
      {"# only a comment\n", "c.txt: expected at least one configuration"},
      {"a 0 16 24\n",
       "c.txt: line 1: expected 'id squarings cos_frac a_word a_frac [design] [pipeline=P] "
       "[outreg=0|1]', got 'a 0 16 24'"},
      {"a 0 16 24 14 stream x\n",
       "c.txt: line 1: expected 'id squarings cos_frac a_word a_frac [design] [pipeline=P] "
       "[outreg=0|1]', got 'a 0 16 24 14 stream x'"},
      {"a 0 16 24 14 9\n", "c.txt: line 1: design: expected block or stream, got '9'"},
      {"a 0 16 24 14\ns 1 16 24 14 stream\n",
       "c.txt: line 2: design: a stream row needs a block row of the same squarings, widths and "
       "pipeline before it"},
      {"s 0 16 24 14 stream\na 0 16 24 14\n",
       "c.txt: line 1: design: a stream row needs a block row of the same squarings, widths and "
       "pipeline before it"},
      {"a 0 18 24 14\ns 0 18 24 14 stream\n",
       "c.txt: line 2: design: brdf_stream has the default widths only (16 24 14), got 18 24 14"},
      {"a 0 16 24 14\n\nb 4 16 24 14\n", "c.txt: line 3: squarings: expected 0..3, got 4"},
      {"a 0 7 24 14\n", "c.txt: line 1: cos_frac: expected 8..20, got 7"},
      {"a-b 0 16 24 14\n", "c.txt: line 1: id: expected letters, digits and _, got 'a-b'"},
      {"a 0 16 24 14\na 1 16 24 14\n", "c.txt: line 2: id: 'a' is defined twice"},
      {"a 0 20 30 20\n",
       "c.txt: line 1: a_word: the product a (c^2 - c) needs 70 bits, more than 64"},
      {"a 0 18 24 14 pipeline=1\n",
       "c.txt: line 1: pipeline: the pipelined block has the default widths only (16 24 14)"},
  };
  check_parse_errors(cases);
  // The PROM format's own check: a(1000) = 786.4 needs 10 integer bits.
  CHECK(parse_error("a 0 16 20 12\n").rfind("c.txt: line 1: ", 0) == 0);
  CHECK(parse_error("a 0 16 20 12\n").size() > std::string("c.txt: line 1: ").size());
}

TEST_CASE("a stream row is the block of the same widths, placed and routed in its wrapper") {
  std::string error;
  const std::vector<HwConfig> c =
      parse_configs("a 0 16 24 14\nb 3 16 24 14 block\ns 3 16 24 14 stream\n", "c.txt", error);
  REQUIRE(error.empty());
  REQUIRE(c.size() == 3);
  CHECK(c[1].design == Design::kBlock);
  CHECK(c[2].design == Design::kStream);
  CHECK(std::string(design_name(c[2].design)) == "stream");
  CHECK(block_of(c, c[2]) == &c[1]);
  CHECK(block_of(c, c[0]) == &c[0]);
  // The committed file: each stream row has its block, and JSON keeps the design.
  const std::vector<HwConfig> committed =
      parse_configs(read_file(BRDF_COST_CONFIGS), "configs.txt", error);
  REQUIRE(error.empty());
  int streams = 0;
  for (const HwConfig& s : committed) {
    if (s.design != Design::kStream) continue;
    ++streams;
    REQUIRE(block_of(committed, s));
    CHECK(block_of(committed, s)->design == Design::kBlock);
    const HwConfig back = config_from_json(to_json(s), "x");
    CHECK(back.design == Design::kStream);
    CHECK(back.same_block(s));
  }
  CHECK(streams >= 1);
  nlohmann::json j = to_json(c[0]);
  j["design"] = "pipe";
  CHECK_THROWS_WITH(config_from_json(j, "f.json: config"),
                    "f.json: config.design: expected block, stream, pow or seg, got 'pipe'");
}

TEST_CASE("pipeline= and outreg= set the RTL's Pipeline and OutReg, checked") {
  const std::vector<HwConfig> c = key_rows();
  CHECK((c[0].pipeline == 0 && !c[0].out_reg));
  CHECK((c[1].pipeline == 1 && !c[1].out_reg && c[1].design == Design::kBlock));
  CHECK((c[2].pipeline == 0 && c[2].design == Design::kBlock));
  CHECK((c[3].pipeline == 1 && c[3].out_reg && c[3].design == Design::kStream));
  CHECK((c[4].pipeline == 1 && !c[4].out_reg));
  CHECK((c[5].pipeline == 0 && !c[5].out_reg));
  CHECK((c[6].pipeline == 0 && c[6].out_reg && c[6].design == Design::kStream));
  // A stream row's block is the one of the same pipeline.
  CHECK(block_of(c, c[3]) == &c[1]);
  CHECK(block_of(c, c[5]) == &c[2]);
  CHECK_FALSE(c[1].same_block(c[2]));
  CHECK_FALSE(c[3].same_design(c[4]));
  CHECK(c[3].same_design(c[3]));
  // The latencies: format.h's of (k, pipeline), and one more edge for the
  // stream's registered source port.
  CHECK(c[2].latency() == fmt::latency(1));
  CHECK(c[1].latency() == fmt::latency(1, 1));
  CHECK(c[1].latency() == 11);
  CHECK(c[3].latency() == 12);
  CHECK(c[4].latency() == 11);
  // JSON keeps both.
  const HwConfig back = config_from_json(to_json(c[3]), "x");
  CHECK(back.pipeline == 1);
  CHECK(back.out_reg);
  CHECK(back.same_design(c[3]));
  nlohmann::json j = to_json(c[1]);
  j["out_reg"] = true;
  CHECK_THROWS_WITH(config_from_json(j, "f.json: config"),
                    "f.json: config: outreg: a parameter of brdf_stream, for a stream row only");
  j = to_json(c[1]);
  j.erase("pipeline");
  CHECK_THROWS_WITH(config_from_json(j, "f.json: config"),
                    "f.json: config.pipeline: expected an integer, missing");

  // (configs.txt text, the error it gives)
  const std::pair<const char*, const char*> cases[] = {
      {"a 0 16 24 14 pipeline=x\n", "c.txt: line 1: pipeline: expected 0..1, got 'x'"},
      {"a 0 16 24 14 pipeline=-1\n", "c.txt: line 1: pipeline: expected 0..1, got '-1'"},
      {"a 0 16 24 14 pipeline=2\n", "c.txt: line 1: pipeline: expected 0..1, got '2'"},
      {"a 0 16 24 14 pipeline=\n", "c.txt: line 1: pipeline: expected 0..1, got ''"},
      {"a 0 16 24 14 pipeline=1 pipeline=2\n", "c.txt: line 1: pipeline: given twice"},
      {"a 0 16 24 14\ns 0 16 24 14 stream outreg=2\n",
       "c.txt: line 2: outreg: expected 0 or 1, got '2'"},
      {"a 0 16 24 14 outreg=1\n",
       "c.txt: line 1: outreg: a parameter of brdf_stream, for a stream row only"},
      {"a 0 16 24 14 depth=3\n",
       "c.txt: line 1: key: expected pipeline=P or outreg=0|1, got 'depth=3'"},
      {"a 0 16 24 14 pipeline=1 stream\n",
       "c.txt: line 1: expected 'id squarings cos_frac a_word a_frac [design] [pipeline=P] "
       "[outreg=0|1]', got 'a 0 16 24 14 pipeline=1 stream'"},
      {"a 0 16 24 14\np pow lin5 pipeline=1\n",
       "c.txt: line 2: expected 'id pow POW_ID', got 'p pow lin5 pipeline=1'"},
      // A stream row of pipeline 1 needs a block row of pipeline 1.
      {"a 0 16 24 14\ns 0 16 24 14 stream pipeline=1\n",
       "c.txt: line 2: design: a stream row needs a block row of the same squarings, widths and "
       "pipeline before it"},
  };
  check_parse_errors(cases);
}

TEST_CASE("Yosys sets the harness's Pipeline and OutReg exactly when the row does") {
  const std::vector<HwConfig> c = key_rows();
  const std::string k0 = " -set CosW 18 -set AW 24 -set AFrac 14 -set OutW 17 -set Squarings 0";
  const std::string k1 = " -set CosW 18 -set AW 24 -set AFrac 14 -set OutW 17 -set Squarings 1";
  const std::string block = " -set Design \"block\"", stream = " -set Design \"stream\"";
  const std::string expected[] = {
      block + k0 + " -set PromFile \"w/a.hex\"",
      block + k1 + " -set PromFile \"w/p.hex\" -set Pipeline 1",
      block + k1 + " -set PromFile \"w/q.hex\"",
      stream + k1 + " -set PromFile \"w/s.hex\" -set Pipeline 1 -set OutReg 1",
      stream + k1 + " -set PromFile \"w/t.hex\" -set Pipeline 1",
      stream + k1 + " -set PromFile \"w/u.hex\"",
      stream + k1 + " -set PromFile \"w/v.hex\" -set OutReg 1",
  };
  for (size_t i = 0; i < c.size(); ++i) {
    CAPTURE(c[i].id);
    const HarnessParams h = harness_params(c[i], "w");
    CHECK(h.error.empty());
    CHECK(h.params == expected[i]);
    REQUIRE(h.images.size() == 1);
    CHECK(h.images[0].first == "w/" + c[i].id + ".hex");
  }
}

TEST_CASE("a pow row names a configuration of the pow unit, with its own latency") {
  std::string error;
  const std::vector<HwConfig> c = block_and_row("p pow lin5\n");
  CHECK(c[1].design == Design::kPow);
  CHECK(c[1].pow_id == "lin5");
  CHECK(c[1].latency() == brdf::pow::find_pow_config("lin5")->latency);
  CHECK(c[1].latency() == 10);
  const HwConfig back = config_from_json(to_json(c[1]), "x");
  CHECK(back.design == Design::kPow);
  CHECK(back.pow_id == "lin5");
  CHECK(parse_error("a 0 16 24 14\np pow\n") == "c.txt: line 2: expected 'id pow POW_ID', got 'p pow'");
  CHECK(parse_error("a 0 16 24 14\np pow lin5 x\n") ==
        "c.txt: line 2: expected 'id pow POW_ID', got 'p pow lin5 x'");
  CHECK(parse_error("a 0 16 24 14\np pow lin9\n") ==
        "c.txt: line 2: POW_ID: expected one of lin5, quad4, quad6, got 'lin9'");
  CHECK(parse_error("p pow lin5\n") == "c.txt: line 1: design: the first configuration must be a block");
  // The committed file sweeps every configuration of the pow unit.
  const std::vector<HwConfig> committed =
      parse_configs(read_file(BRDF_COST_CONFIGS), "configs.txt", error);
  REQUIRE(error.empty());
  for (const brdf::pow::PowConfig& pc : brdf::pow::pow_configs()) {
    const bool swept = std::any_of(committed.begin(), committed.end(), [&](const HwConfig& h) {
      return h.design == Design::kPow && h.pow_id == pc.id;
    });
    CHECK(swept);
  }
}

TEST_CASE("a seg row is the segmented quadratic, with its own latency and PROM image") {
  std::string error;
  const std::vector<HwConfig> c = block_and_row("s seg  # a comment\n");
  CHECK(c[1].design == Design::kSeg);
  CHECK(std::string(design_name(c[1].design)) == "seg");
  CHECK(c[1].latency() == brdf::seg::kLatency);
  CHECK(c[1].latency() == 4);
  CHECK(c[1].default_widths());
  const HwConfig back = config_from_json(to_json(c[1]), "x");
  CHECK(back.design == Design::kSeg);
  CHECK(back.same_design(c[1]));
  CHECK_FALSE(back.same_design(c[0]));
  // (configs.txt text, the error it gives): one line each.
  const std::pair<const char*, const char*> cases[] = {
      {"a 0 16 24 14\nseg8 seg extra\n", "c.txt: line 2: expected 'id seg', got 'seg8 seg extra'"},
      {"a 0 16 24 14\nseg8 seg pipeline=1\n",
       "c.txt: line 2: expected 'id seg', got 'seg8 seg pipeline=1'"},
      {"seg8 seg\n", "c.txt: line 1: design: the first configuration must be a block"},
      {"a 0 16 24 14\ns seg\ns seg\n", "c.txt: line 3: id: 's' is defined twice"},
      // A lone id is a block line short of its fields, whatever its name.
      {"seg\n",
       "c.txt: line 1: expected 'id squarings cos_frac a_word a_frac [design] [pipeline=P] "
       "[outreg=0|1]', got 'seg'"},
  };
  check_parse_errors(cases);
  // The harness: Design "seg" and the PROM image, the same text as the
  // committed rom/seg/seg8.hex.
  const HarnessParams h = harness_params(c[1], "w");
  CHECK(h.error.empty());
  CHECK(h.params == " -set Design \"seg\" -set PromFile \"w/s.hex\"");
  REQUIRE(h.images.size() == 1);
  CHECK(h.images[0].first == "w/s.hex");
  CHECK(h.images[0].second == read_file(BRDF_COST_SEG_HEX));
  // The committed file has the row, not first (ctest's quick run stays the paper's).
  const std::vector<HwConfig> committed =
      parse_configs(read_file(BRDF_COST_CONFIGS), "configs.txt", error);
  REQUIRE(error.empty());
  const HwConfig* seg8 = find_config(committed, "seg8");
  REQUIRE(seg8);
  CHECK(seg8->design == Design::kSeg);
  CHECK(committed[0].design == Design::kBlock);
}

TEST_CASE("an n list is increasing, within 1..1000, and its errors say so") {
  std::string error;
  CHECK(parse_n_list("1,2,100,1000", error) == std::vector<int>{1, 2, 100, 1000});
  CHECK(error.empty());
  for (const char* bad : {"", "0", "1001", "5,3", "2,2", "1,x", "1,"}) {
    error.clear();
    CHECK(parse_n_list(bad, error).empty());
    CHECK(error.rfind("--n-list: expected", 0) == 0);
  }
}

TEST_CASE("the quadratic methods are named as comparison_methods names them") {
  CHECK(quadratic_method_id(0) == "paper");
  CHECK(quadratic_method_id(2) == "squarings_k2");
}

TEST_CASE("code_accuracy gives brdf::code_errors' figures bit for bit at UQ1.16") {
  const std::vector<uint32_t> prom = brdf::prom_table();
  for (const int n : {1, 2, 7, 100, 300, 512, 1000}) {
    std::vector<uint32_t> out(brdf::kCosCodes);
    for (uint32_t c = 0; c < out.size(); ++c) out[c] = brdf::fixed::spec(prom[n], c);
    const std::vector<double> ideal = ideal_at(fmt::kCosFrac, n);
    CHECK(ideal == brdf::ideal_at_codes(n));
    const CodeAccuracy a = code_accuracy(out, ideal, fmt::kCosFrac, fmt::kOutFrac, n);
    const brdf::CodeFigures f = brdf::code_errors(ideal, [&](uint32_t c) { return out[c]; });
    CHECK(a.rel == f.errors.worst_rel);
    CHECK(a.abs == f.errors.worst_abs);
    CHECK(a.monotonic == f.monotonic);
    CHECK(a.monotonic);
    // Rounding the input can only add error.
    CHECK(a.rel_rounded >= a.rel);
  }
}

TEST_CASE("code_accuracy finds a drop, the step and the input's rounding") {
  const int f = 10, n = 100;
  std::vector<uint32_t> out(1025);
  for (uint32_t c = 0; c < out.size(); ++c) out[c] = brdf::methods::pow_fixed(c << 6, n) >> 6;
  const std::vector<double> ideal = ideal_at(f, n);
  CodeAccuracy a = code_accuracy(out, ideal, f, f, n);
  CHECK(a.monotonic);
  // An exact pow rounded to the output's LSB: the step is t^n's own, the
  // error from rounding the input about half of it.
  CHECK(a.max_step == Approx(exact_step(n, f)).epsilon(0.02));
  CHECK(a.rel_rounded == Approx(rounding_error(n, f)).epsilon(0.05));
  out[700] = out[701] + 1;  // a planted drop from code 700 to 701
  a = code_accuracy(out, ideal, f, f, n);
  CHECK_FALSE(a.monotonic);
  CHECK(a.first_drop == 700);
}

TEST_CASE("accumulate keeps the worst of each range and where it lies") {
  RangeAccuracy r;
  CodeAccuracy a;
  a.rel = 0.02, a.abs = 0.1, a.rel_rounded = 0.03;
  accumulate(r, 512, a);
  a.rel = 0.01, a.abs = 0.2, a.rel_rounded = 0.04, a.monotonic = false, a.first_drop = 9;
  accumulate(r, 1000, a);
  CHECK(r.rel_512.value == 0.02);
  CHECK(r.rel_512.n == 512);
  CHECK(r.rel_1000.value == 0.02);
  CHECK(r.abs.value == 0.2);
  CHECK(r.abs.n == 1000);
  CHECK(r.rel_rounded_512.value == 0.03);
  CHECK(r.rel_rounded_1000.value == 0.04);
  CHECK_FALSE(r.monotonic);
  CHECK(r.first_drop_n == 1000);
  CHECK(r.first_drop_code == 9);
  CHECK(r.ns == std::vector<int>{512, 1000});
  CHECK(r.max_step.count(512) == 1);
  CHECK(r.max_step.count(1000) == 1);
}

TEST_CASE("the input-precision figures: 1.5 % per LSB at n = 1000 and 16 bits") {
  CHECK(analytic_step(1000, 16) == 1000.0 / 65536);
  CHECK(exact_step(1000, 16) == Approx(0.0154).epsilon(0.01));
  CHECK(exact_step(1000, 16) > analytic_step(1000, 16));
  CHECK(rounding_error(1000, 16) == Approx(exact_step(1000, 16) / 2).epsilon(0.02));
  CHECK(analytic_bits(1000, 0.01) == 17);
  CHECK(analytic_bits(1000, 0.005) == 18);
  CHECK(analytic_bits(64, 0.01) == 13);
  CHECK(bits_needed(1000, 0.01, exact_step) == 17);
  CHECK(bits_needed(1000, 0.005, exact_step) == 18);
  CHECK(bits_needed(1000, 0.005, rounding_error) == 17);
  // Below the bits needed the highlight falls between two codes.
  CHECK(std::isinf(exact_step(1000, 8)));
  for (const int n : step_ns())
    for (const double x : {0.01, 0.005, 0.001}) {
      const int f = bits_needed(n, x, exact_step);
      CHECK(exact_step(n, f) <= x);
      CHECK(exact_step(n, f - 1) > x);
      CHECK(std::abs(f - analytic_bits(n, x)) <= 1);
    }
}

TEST_CASE("the nextpnr report parser reads the committed report and names what is wrong") {
  std::string error;
  const auto f = parse_nextpnr_report(read_file(BRDF_COST_TESTDATA "/up5k_report.json"), "r.json",
                                      "clk_i", error);
  REQUIRE(f);
  CHECK(error.empty());
  CHECK(f->clock == "clk_i$SB_IO_IN_$glb_clk");
  CHECK(f->fmax_mhz == Approx(56.744).epsilon(1e-4));
  CHECK(f->lc == 285);
  CHECK(f->lc_available == 5280);
  CHECK(f->dsp == 5);
  CHECK(f->ram == 6);
  CHECK_FALSE(parse_nextpnr_report("[]", "r.json", "clk_i", error));
  CHECK(error == "r.json: expected nextpnr's JSON report (an object), got no valid JSON");
  CHECK_FALSE(parse_nextpnr_report(R"({"fmax": {"clk_i$a": {"achieved": 50}, "clk_i$b":
      {"achieved": 60}}})",
                                   "r.json", "clk_i", error));
  CHECK(error == "r.json: fmax: expected one clock named clk_i..., found 2");
  CHECK_FALSE(
      parse_nextpnr_report(R"({"fmax": {"clk_i": {"achieved": 50}}})", "r.json", "clk_i", error));
  CHECK(error == "r.json: utilization: expected an object of cell types");
  CHECK_FALSE(parse_nextpnr_report(R"({"fmax": {"clk_i": {"achieved": 50}}, "utilization":
      {"ICESTORM_LC": {"used": 0, "available": 10}, "ICESTORM_RAM": {"used": 0}}})",
                                   "r.json", "clk_i", error));
  CHECK(error == "r.json: utilization.ICESTORM_LC.used: expected logic cells, got 0");
  CHECK_FALSE(parse_nextpnr_report(R"({"fmax": {"clk_i": {"achieved": 50}}, "utilization":
      {"ICESTORM_LC": {"used": 5, "available": 10}}})",
                                   "r.json", "clk_i", error));
  CHECK(error == "r.json: utilization.ICESTORM_RAM.used: expected a count");
  // An HX8K lists no DSP: none used.
  const auto hx = parse_nextpnr_report(R"({"fmax": {"clk_i": {"achieved": 50}}, "utilization":
      {"ICESTORM_LC": {"used": 5, "available": 10}, "ICESTORM_RAM": {"used": 2}}})",
                                       "r.json", "clk_i", error);
  REQUIRE(hx);
  CHECK(hx->dsp == 0);
  CHECK(hx->ram == 2);
}

TEST_CASE("a design too large for the device is told apart from a failed tool") {
  const std::string log =
      "Info: Device utilisation:\n"
      "Info: \t         ICESTORM_LC:   324/ 5280     6%\n"
      "Info: \t        ICESTORM_DSP:     9/    8   112%\n"
      "ERROR: Unable to place cell 'dut.prod_d_SB_MAC16_O_DSP', no BELs remaining to implement "
      "cell type 'ICESTORM_DSP'\n";
  CHECK(resource_overflow(log) == "9 of 8 ICESTORM_DSP");
  CHECK(resource_overflow("ERROR: Failed to open JSON file x.json\n").empty());
}

TEST_CASE("first_error_line finds the tool's ERROR line") {
  CHECK(first_error_line("Info: x\nERROR: no such module\nERROR: second\n") ==
        "ERROR: no such module");
  CHECK(first_error_line("Info: x\nh.v:0: ERROR: Can't find object for defparam `Pipeline`!\n") ==
        "h.v:0: ERROR: Can't find object for defparam `Pipeline`!");
  CHECK(first_error_line("Warning: x\nInfo: no ERROR: here\n").empty());
}

TEST_CASE("the best of the seeds is the highest Fmax, the first of equals") {
  CHECK(best_run({{1, 50.0, 0}, {2, 60.0, 0}, {3, 55.0, 0}}) == 1);
  CHECK(best_run({{1, 56.7, 0}, {2, 52.9, 0}, {3, 56.7, 0}}) == 0);
  CHECK(best_run({{7, 40.0, 0}}) == 0);
  CHECK(default_seeds() == std::vector<int>{1, 2, 3});
  std::string error;
  CHECK(brdf::cli::parse_increasing_list("1,2,3", 1, kSeedMax, "--seeds", "seeds", error) ==
        std::vector<int>{1, 2, 3});
  CHECK(error.empty());
  // (the list, the item the message names)
  const std::vector<std::pair<std::string, std::string>> bad{
      {"", ""}, {"0", "0"}, {"2,1", "1"}, {"1,1", "1"}, {"1,x", "x"}, {"1,", ""},
      {"2147483648", "2147483648"}};
  for (const auto& [list, item] : bad) {
    error.clear();
    CHECK(brdf::cli::parse_increasing_list(list, 1, kSeedMax, "--seeds", "seeds", error).empty());
    CHECK(error == "--seeds: expected increasing seeds in 1..2147483647 separated by commas, got '" +
                       item + "'");
  }
}

TEST_CASE("a place-and-route file keeps every seed's Fmax and is checked on reading") {
  PnrRecord r;
  r.config.id = "a";
  r.device = "up5k";
  r.freq_target_mhz = 100;
  r.seeds = {1, 2, 3};
  r.runs = {{1, 50.0, 0.5}, {2, 60.0, 0.5}, {3, 55.0, 0.5}};
  r.best_seed = 2;
  r.figures = PnrFigures{"clk_i", 60.0, 300, 5280, 5, 6};
  const PnrRecord back = pnr_record_from_json(to_json(r), "p.json");
  CHECK(back.seeds == r.seeds);
  REQUIRE(back.runs.size() == 3);
  CHECK(back.runs[2].seed == 3);
  CHECK(back.runs[2].fmax_mhz == 55.0);
  CHECK(back.best_seed == 2);
  REQUIRE(back.figures);
  CHECK(back.figures->fmax_mhz == 60.0);
  nlohmann::json j = to_json(r);
  j["best_seed"] = 3;
  CHECK_THROWS_WITH(pnr_record_from_json(j, "p.json"),
                    "p.json: best_seed: expected the seed of the highest Fmax, 2, with "
                    "figures.fmax_mhz its Fmax");
  j = to_json(r);
  j["figures"]["fmax_mhz"] = 55.0;
  CHECK_THROWS_WITH(pnr_record_from_json(j, "p.json"),
                    "p.json: best_seed: expected the seed of the highest Fmax, 2, with "
                    "figures.fmax_mhz its Fmax");
  j = to_json(r);
  j["seeds"] = {1, 2};
  CHECK_THROWS_WITH(pnr_record_from_json(j, "p.json"),
                    "p.json: runs: expected one run per seed of seeds, in their order");
  j["seeds"] = {2, 1};
  CHECK_THROWS_WITH(pnr_record_from_json(j, "p.json"),
                    "p.json: seeds: expected increasing seeds above 0, got 1");
  // A design that does not fit has no runs.
  r.runs.clear();
  r.best_seed = 0;
  r.figures.reset();
  r.does_not_fit = "9 of 8 ICESTORM_DSP";
  const PnrRecord no_fit = pnr_record_from_json(to_json(r), "p.json");
  CHECK(no_fit.does_not_fit == "9 of 8 ICESTORM_DSP");
  CHECK_FALSE(no_fit.figures);
}

TEST_CASE("brdf-cost pnr records run_flow's result, without runs when it does not fit") {
  HwConfig c;
  c.id = "a";
  FlowOptions o;
  o.freq_mhz = 90;
  o.seeds = {1, 2};
  FlowResult r;
  r.pnr = PnrFigures{"clk_i", 60.0, 300, 5280, 5, 6};
  r.runs = {{1, 50.0, 0.5}, {2, 60.0, 0.25}};
  r.best_seed = 2;
  r.synth_seconds = 3.0;
  r.pnr_seconds = 0.75;
  const PnrRecord p = pnr_record(c, *find_device("up5k"), o, r);
  CHECK(p.config.id == "a");
  CHECK(p.device == "up5k");
  CHECK(p.freq_target_mhz == 90.0);
  CHECK(p.seeds == std::vector<int>{1, 2});
  REQUIRE(p.runs.size() == 2);
  CHECK((p.runs[1].seed == 2 && p.runs[1].fmax_mhz == 60.0 && p.runs[1].seconds == 0.25));
  CHECK(p.best_seed == 2);
  REQUIRE(p.figures);
  CHECK(p.figures->lc == 300);
  CHECK(p.does_not_fit.empty());
  CHECK(p.synth_seconds == 3.0);
  CHECK(p.pnr_seconds == 0.75);
  // A design that does not fit after a seed placed: the file has no runs.
  r.pnr.reset();
  r.runs.resize(1);
  r.best_seed = 1;
  r.does_not_fit = "9 of 8 ICESTORM_DSP";
  const PnrRecord no_fit = pnr_record(c, *find_device("hx8k"), o, r);
  CHECK(no_fit.device == "hx8k");
  CHECK(no_fit.runs.empty());
  CHECK(no_fit.best_seed == 0);
  CHECK_FALSE(no_fit.figures);
  CHECK(no_fit.does_not_fit == "9 of 8 ICESTORM_DSP");
  CHECK(pnr_record_from_json(to_json(no_fit), "p.json").does_not_fit == "9 of 8 ICESTORM_DSP");
}

TEST_CASE("the Pareto front keeps exactly the points nothing beats") {
  // (cost, error)
  const std::vector<std::pair<double, double>> p{{10, 0.03},   {12, 0.015}, {11, 0.03},
                                                 {14, 0.007},  {14, 0.008}, {20, 0.007},
                                                 {16, 0.0035}, {16, 0.0035}};
  const std::vector<bool> front = pareto_front(p);
  CHECK(front == std::vector<bool>{true, true, false, true, false, false, true, true});
  CHECK(pareto_front({}).empty());
  // Within 1 %, errors tie: the cheaper point wins.
  const std::vector<std::pair<double, double>> q{
      {75, 0.03158}, {92, 0.03157}, {97, 0.0149}, {111, 0.0149}};
  CHECK(pareto_front(q) == std::vector<bool>{true, true, true, false});
  CHECK(pareto_front(q, 0.01) == std::vector<bool>{true, false, true, false});
  CHECK(pareto_front({{1, 1}}) == std::vector<bool>{true});
}

namespace {

// A work folder for brdf-cost report with known figures: four blocks of
// k = 0..3 at the default widths (their accuracy from software.json), each
// placed and routed at seeds 1, 2, 3 on both devices but the last, which has
// no HX8K run. fmax[id] = {hx8k seeds, up5k seeds}.
struct ReportFixture {
  std::string work = BRDF_COST_TEST_WORK "/report";
  std::string configs = work + "/configs.txt";
  std::string out = work + "/out";
};

RangeAccuracy fixture_accuracy(double rel, double abs) {
  RangeAccuracy a;
  a.ns = {1, 1000};
  a.rel_512 = {rel, 512};
  a.rel_1000 = {rel, 1000};
  a.abs = {abs, 1};
  a.rel_rounded_512 = {2 * rel, 512};
  a.rel_rounded_1000 = {2 * rel, 1000};
  return a;
}

void write_pnr(const ReportFixture& f, const HwConfig& c, const std::string& device,
               const std::vector<int>& seeds, const std::vector<double>& fmax) {
  PnrRecord r;
  r.config = c;
  r.device = device;
  r.freq_target_mhz = 100;
  r.seeds = seeds;
  for (size_t i = 0; i < seeds.size(); ++i) r.runs.push_back({seeds[i], fmax[i], 1.0});
  r.best_seed = r.runs[best_run(r.runs)].seed;
  r.figures = PnrFigures{"clk_i", r.runs[best_run(r.runs)].fmax_mhz, 300 + 100 * c.k, 5280, 5, 6};
  REQUIRE(write_json(f.work + "/pnr/" + c.id + "-" + device + ".json", to_json(r)).empty());
}

ReportFixture write_fixture() {
  ReportFixture f;
  std::filesystem::remove_all(f.work);
  std::filesystem::create_directories(f.work);
  const std::string text =
      "a 0 16 24 14\nb 1 16 24 14\nc 2 16 24 14\nd 3 16 24 14\ne 0 16 24 14 stream outreg=1\n";
  std::ofstream(f.configs) << text;
  const std::vector<std::pair<double, double>> errors{
      {0.03, 0.28}, {0.015, 0.12}, {0.007, 0.05}, {0.0035, 0.025}};
  nlohmann::json sw = {{"rows", nlohmann::json::array()}};
  for (int k = 0; k < 4; ++k)
    sw["rows"].push_back({{"id", quadratic_method_id(k)},
                          {"name", "quadratic k" + std::to_string(k)},
                          {"hardware", "a PROM"},
                          {"k", k},
                          {"accuracy", to_json(fixture_accuracy(errors[k].first, errors[k].second))}});
  REQUIRE(write_json(f.work + "/software.json", sw).empty());
  std::string error;
  const std::vector<HwConfig> c = parse_configs(text, f.configs, error);
  REQUIRE(c.size() == 5);
  const std::vector<int> seeds{1, 2, 3};
  write_pnr(f, c[0], "hx8k", seeds, {45, 44, 43});
  write_pnr(f, c[1], "hx8k", seeds, {46, 46, 41});
  write_pnr(f, c[2], "hx8k", seeds, {30, 31, 29});
  write_pnr(f, c[0], "up5k", seeds, {55, 60, 58});
  write_pnr(f, c[1], "up5k", seeds, {50, 48, 49});
  write_pnr(f, c[2], "up5k", seeds, {52, 55, 55});
  write_pnr(f, c[3], "up5k", seeds, {40, 38, 39});
  write_pnr(f, c[4], "up5k", seeds, {50, 49, 48});
  return f;
}

int run_report(const ReportFixture& f, std::string& error) {
  ReportOptions o;
  o.work = f.work;
  o.configs = f.configs;
  o.out = f.out;
  o.png = false;
  return write_report(o, error);
}

// sweep.csv as column -> value, per row id.
std::map<std::string, std::map<std::string, std::string>> read_sweep(const std::string& path) {
  std::istringstream in(read_file(path));
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::istringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    REQUIRE(cells.size() == header.size());
    for (size_t i = 0; i < cells.size(); ++i) rows[cells[0]][header[i]] = cells[i];
  }
  return rows;
}

}  // namespace

TEST_CASE("the report gives each seed's Fmax, the throughput and its Pareto fronts") {
  const ReportFixture f = write_fixture();
  std::string error;
  REQUIRE(run_report(f, error) == 0);
  CHECK(error.empty());
  auto rows = read_sweep(f.out + "/sweep.csv");
  REQUIRE(rows.count("d"));
  // (row, column, the cell it must hold)
  const std::tuple<const char*, const char*, const char*> cells[] = {
      // The best seed's Fmax, every seed's, the winner (the first of equals).
      {"a", "up5k_fmax_mhz", "60"}, {"a", "up5k_fmax_seeds", "55/60/58"},
      {"a", "up5k_best_seed", "2"}, {"c", "up5k_fmax_seeds", "52/55/55"},
      {"c", "up5k_best_seed", "2"}, {"b", "hx8k_best_seed", "1"},
      {"d", "hx8k_fmax_seeds", ""}, {"d", "hx8k_best_seed", ""},
      // Latency from the best Fmax; throughput = Fmax, one result a clock.
      {"a", "up5k_latency_ns", "66.6666667"}, {"a", "up5k_throughput_mps", "60"},
      {"c", "hx8k_throughput_mps", "31"}, {"d", "hx8k_throughput_mps", ""},
      {"b", "pipeline", "0"}, {"b", "out_reg", "0"},
      // Against throughput (more is better): on the UP5K c (55, 0.7 %) beats
      // b (50, 1.5 %); on the HX8K b (46, 1.5 %) beats a (45, 3 %).
      {"a", "pareto_rel_mps", "up5k"}, {"b", "pareto_rel_mps", "hx8k"},
      {"c", "pareto_rel_mps", "hx8k up5k"}, {"d", "pareto_rel_mps", "up5k"},
      {"b", "pareto_abs_mps", "hx8k"}, {"a", "pareto_abs_mps", "up5k"},
      // Against latency every row is on the front of each device it ran on.
      {"b", "pareto_rel_ns", "hx8k up5k"}, {"d", "pareto_rel_ns", "up5k"},
  };
  for (const auto& [row, column, cell] : cells) {
    CAPTURE(row, column);
    CHECK(rows[row][column] == cell);
  }
  // A stream row with OutReg = 1: its block's latency and one edge more.
  CHECK(rows["a"]["latency_cycles"] == "4");
  CHECK((rows["e"]["latency_cycles"] == "5" && rows["e"]["out_reg"] == "1"));
  CHECK(rows["e"]["up5k_latency_ns"] == "100");
  const std::string md = read_file(f.out + "/report.md");
  CHECK(md.find("Place and route: nextpnr's seeds 1, 2, 3 for every row and device; Fmax is the "
                "best of them.") != std::string::npos);
  CHECK(md.find("(the design in the timing harness), the best of seeds 1, 2, 3 ((sN): the seed "
                "that gave it)") != std::string::npos);
  CHECK(md.find("| 60.0 (s2) | 66.7 ◆ | 60.0 |") != std::string::npos);
  CHECK(md.find("- rel against throughput, hx8k: b (1.5 %, 46.0 Mres/s), c (0.7 %, 31.0 Mres/s)") !=
        std::string::npos);

  // Rows placed at other seeds do not compare: one line, exit 2.
  std::string error2;
  HwConfig d;
  d.id = "d";
  d.k = 3;
  write_pnr(f, d, "up5k", {1}, {40});
  CHECK(run_report(f, error2) == 2);
  CHECK(error2 == f.work + "/pnr/d-up5k.json: seeds: expected 1,2,3 as in " + f.work +
                      "/pnr/a-hx8k.json, got 1");
}

namespace {

// The RTL stage's file of a rival's row, with known figures.
void write_rtl(const ReportFixture& f, const HwConfig& c, double rel, double abs) {
  const nlohmann::json j = {{"tool", "brdf-cost-rtl"},
                            {"config", to_json(c)},
                            {"latency_cycles", c.latency()},
                            {"golden_checked", true},
                            {"accuracy", to_json(fixture_accuracy(rel, abs))},
                            {"speed", nullptr}};
  REQUIRE(write_json(f.work + "/rtl/" + c.id + ".json", j).empty());
}

}  // namespace

TEST_CASE("the segmented quadratic is a family of its own: its points, its columns, its runs") {
  ReportFixture f = write_fixture();
  // The fixture's blocks a..d, a pow row and a seg row: on the UP5K the
  // seg row (4 cycles at 50 MHz, 80 ns, 0.04 %) beats every block and the
  // pow unit (10 cycles at 40 MHz, 250 ns, 0.5 %) from 1.5 % down; the
  // paper's block (a, 66.7 ns) stays faster at 3 %.
  const std::string text = read_file(f.configs) + "p pow lin5\ns seg\n";
  std::ofstream(f.configs) << text;
  std::string error;
  const std::vector<HwConfig> c = parse_configs(text, f.configs, error);
  REQUIRE(c.size() == 7);
  const std::vector<int> seeds{1, 2, 3};
  write_rtl(f, c[5], 0.005, 0.003);
  write_rtl(f, c[6], 0.0004, 0.0013);
  write_pnr(f, c[5], "up5k", seeds, {40, 39, 38});
  write_pnr(f, c[6], "up5k", seeds, {48, 50, 49});
  write_pnr(f, c[5], "hx8k", seeds, {70, 71, 72});
  write_pnr(f, c[6], "hx8k", seeds, {40, 41, 42});
  ReportOptions o;
  o.work = f.work;
  o.configs = f.configs;
  o.out = f.out;
  o.plot_dir = BRDF_COST_PLOT_DIR;
  o.gnuplot = BRDF_COST_GNUPLOT;
  REQUIRE(write_report(o, error) == 0);
  CHECK(error.empty());
  auto rows = read_sweep(f.out + "/sweep.csv");
  CHECK(rows["s"]["design"] == "seg");
  CHECK(rows["s"]["k"] == "");
  CHECK(rows["s"]["latency_cycles"] == "4");
  CHECK(rows["s"]["up5k_latency_ns"] == "80");
  CHECK(rows["s"]["accuracy_source"] == "RTL = golden");
  CHECK(rows["s"]["pareto_rel_ns"] == "hx8k up5k");
  // Its own points file (its colour in the plots); the others keep theirs.
  const std::string seg_points = read_file(f.work + "/plot/points_seg_up5k.csv");
  CHECK(seg_points.find("\ns,80,") != std::string::npos);
  CHECK(read_file(f.work + "/plot/points_up5k.csv").find("\ns,") == std::string::npos);
  CHECK(read_file(f.work + "/plot/points_pow_up5k.csv").find("\np,250,") != std::string::npos);
  CHECK(read_file(f.work + "/plot/plot_vars.gp").find(" points_seg_hx8k.csv ") != std::string::npos);
  CHECK(std::filesystem::file_size(f.out + "/pareto_latency.png") > 0);
  const std::string md = read_file(f.out + "/report.md");
  CHECK(md.find("## The paper's block against the log2/exp2 pow unit and the segmented "
                "quadratic") != std::string::npos);
  CHECK(md.find("| target rel | hx8k block | hx8k pow | hx8k seg | up5k block | up5k pow | up5k "
                "seg | (latency)") != std::string::npos);
  CHECK(md.find("| 0.04 % | none | none | s 95.2 ns | none | none | s 80.0 ns |") !=
        std::string::npos);
  CHECK(md.find("- **up5k, latency**, the faster for a target of worst rel: at 3 % the block "
                "(a 66.7 ns against p 250.0 ns and s 80.0 ns); from 1.5 % to 0.04 % the "
                "segmented quadratic (s 80.0 ns, no other family's row meets it).\n") !=
        std::string::npos);
  // Equal costs: the first family, the block, then the pow unit.
  CHECK(md.find("- **hx8k, area**, the smaller for a target of worst rel: at 3 % the block (a 300 "
                "against p 300 and s 300); from 1.5 % to 0.5 % the pow unit (p 300 against s "
                "300); from 0.35 % to 0.04 % the segmented quadratic") != std::string::npos);
  CHECK(md.find("| s | — | seg: 8 segments, 96 sets of n |") != std::string::npos);
}

