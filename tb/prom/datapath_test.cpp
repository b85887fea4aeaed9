// The datapath description (brdf/datapath.h) against the files and models it
// names: each file list exists and holds its top's file and only existing
// ones, each configuration's images exist, the latencies are the formats'
// and the pow unit's, and each configuration's golden model is its own.
#include "brdf/datapath.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/pow_unit.h"
#include "brdf/seg_unit.h"
#include "brdf/squarings.h"

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = fs::path(BRDF_RTL_DIR).parent_path();

// The .v files a file list names, in its order: not its comments, nor its
// options (+incdir+, -y, +libext+.v).
std::vector<std::string> listed_sources(const fs::path& list) {
  std::ifstream in(list);
  std::vector<std::string> files;
  for (std::string line; std::getline(in, line);)
    if (line.size() > 2 && line.compare(line.size() - 2, 2, ".v") == 0 &&
        line.rfind("//", 0) != 0 && line[0] != '+' && line[0] != '-')
      files.push_back(line);
  return files;
}

}  // namespace

TEST_CASE("datapaths: each file list names its top's file and only existing files") {
  REQUIRE(brdf::datapaths().size() == 4);
  for (const brdf::Datapath& d : brdf::datapaths()) {
    INFO(d.id << ": " << d.file_list);
    REQUIRE(fs::is_regular_file(kRoot / d.file_list));
    const std::vector<std::string> files = listed_sources(kRoot / d.file_list);
    CHECK(std::find(files.begin(), files.end(), "rtl/" + d.top + ".v") != files.end());
    for (const std::string& f : files) CHECK(fs::is_regular_file(kRoot / f));
  }
}

TEST_CASE("datapaths: each configuration's images exist") {
  for (const brdf::Datapath& d : brdf::datapaths())
    for (const brdf::Datapath::Configuration& c : d.configurations) {
      REQUIRE(!c.images.empty());
      for (const std::string& image : c.images) {
        INFO(d.id << " " << c.value << ": " << image);
        CHECK(fs::is_regular_file(kRoot / image));
      }
    }
}

TEST_CASE("datapaths: the latencies are the formats', the pow unit's and the segmented quadratic's") {
  // The block in both Pipeline settings, the stream wrapper with the paper's.
  for (const auto& [id, max_pipeline] : {std::pair{"block", 1}, std::pair{"stream", 0}}) {
    const brdf::Datapath& d = brdf::find_datapath(id);
    REQUIRE(d.configurations.size() == (brdf::fmt::kMaxSquarings + 1) * (max_pipeline + 1));
    for (int p = 0; p <= max_pipeline; ++p)
      for (int k = 0; k <= brdf::fmt::kMaxSquarings; ++k)
        CHECK(d.configuration(brdf::block_configuration(k, p)).latency ==
              brdf::fmt::latency(k, p));
  }
  CHECK(brdf::find_datapath("block").configuration("0p").latency == 9);
  CHECK(brdf::find_datapath("block").configuration("3p").latency == 15);
  const brdf::Datapath& pow = brdf::find_datapath("pow");
  REQUIRE(pow.configurations.size() == brdf::pow::pow_configs().size());
  for (const brdf::pow::PowConfig& c : brdf::pow::pow_configs())
    CHECK(pow.configuration(c.id).latency == c.latency);
  CHECK(brdf::find_datapath("seg").configuration("seg8").latency == brdf::seg::kLatency);
}

TEST_CASE("datapaths: each configuration's golden model is its own") {
  namespace fixed = brdf::fixed;
  // The pipelined block ("<k>p") gives the paper's block's results.
  for (const std::string p : {"", "p"}) {
    for (int k = 0; k <= brdf::fmt::kMaxSquarings; ++k) {
      const brdf::DatapathGolden g =
          brdf::golden_of(brdf::find_datapath("block"), std::to_string(k) + p);
      const std::vector<uint32_t> table = brdf::prom_table_squarings(k);
      for (const uint32_t n : {0u, 1u, 2u, 77u, 512u, 1000u, 1001u, 1023u})
        for (const uint32_t cos : {0x00000u, 0x08000u, 0x0f000u, 0x0ffffu, 0x10000u, 0x3ffffu}) {
          const brdf::DatapathResult r = g(n, cos);
          CHECK(r.spec == fixed::spec_squarings(k, table[n], cos));
          CHECK(r.range_err == fixed::range_error(n));
        }
      // cos = 1.0 gives 1.0 at every n; n = 0 is out of range.
      CHECK(g(512, static_cast<uint32_t>(brdf::fmt::kCosOne)).spec ==
            static_cast<uint32_t>(brdf::fmt::kCosOne));
      CHECK(g(0, 0).range_err);
    }
  }
  for (const brdf::pow::PowConfig& c : brdf::pow::pow_configs()) {
    const brdf::DatapathGolden g = brdf::golden_of(brdf::find_datapath("pow"), c.id);
    const brdf::pow::PowEvaluator unit(c, brdf::pow::pow_tables(c));
    for (const uint32_t n : {0u, 1u, 300u, 1000u})
      for (const uint32_t cos : {0x00000u, 0x0c000u, 0x0ffffu, 0x10000u}) {
        INFO(c.id << " n " << n << " cos " << cos);
        CHECK(g(n, cos).spec == unit(n, cos).spec);
        CHECK(g(n, cos).range_err == unit(n, cos).range_err);
      }
  }
}

TEST_CASE("datapaths: an unknown datapath or configuration is refused by name") {
  CHECK_THROWS_WITH(brdf::find_datapath("fast"),
                    "no datapath 'fast'; expected one of block stream pow seg");
  CHECK_THROWS_WITH(brdf::find_datapath("block").configuration("4"),
                    "block: no configuration Squarings = '4'");
  CHECK_THROWS_WITH(brdf::golden_of(brdf::find_datapath("pow"), "lin9"),
                    "pow: no configuration Config = 'lin9'");
}
