// brdf-cost-rtl-<id> for a pow row of the cost sweep: the Verilated
// brdf_pow (rtl/brdf_pow.v) of one configuration of brdf::pow::pow_configs(),
// with that configuration's tables (computed, as brdf-promgen --pow writes
// them), each output compared with the golden pow unit
// (brdf::pow::PowEvaluator): the stage of rtl_unit.h.
//
// The configuration is compiled in: BRDF_COST_ID, BRDF_COST_POW_ID.
#include <cstdio>
#include <memory>
#include <string>

#include "Vbrdf_pow.h"
#include "brdf/cli.h"
#include "brdf/pow_image.h"
#include "brdf/pow_unit.h"
#include "brdf/verilated_block.h"
#include "brdf/verilated_pow.h"
#include "config.h"
#include "rtl_unit.h"

namespace {

namespace pw = brdf::pow;
namespace vl = brdf::verilated;
using brdf::cost::HwConfig;
using PowRtl = brdf::cost::UnitRtl<Vbrdf_pow>;

const std::string kTool = std::string("brdf-cost-rtl-") + BRDF_COST_ID;

// The unit's two tables as image text. Every model reads images of its own:
// a PromImage is a pipe, read once.
struct Tables {
  explicit Tables(const pw::PowConfig& cfg, const pw::PowTables& t)
      : log2(pw::table_hex(pw::log2_fields(cfg), t.log2)),
        exp2(pw::table_hex(pw::exp2_fields(cfg), t.exp2)) {}
  std::string log2, exp2;
};

}  // namespace

int main(int argc, char** argv) {
  // Progress and results in order when stdout is a pipe.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  HwConfig cfg;
  cfg.id = BRDF_COST_ID;
  cfg.design = brdf::cost::Design::kPow;
  cfg.pow_id = BRDF_COST_POW_ID;
  const pw::PowConfig* pc = pw::find_pow_config(cfg.pow_id);
  if (!pc) return brdf::cli::fail(kTool, 2, "no pow configuration '" + cfg.pow_id + "' (rebuild)");
  const pw::PowEvaluator golden(*pc, pw::pow_tables(*pc));
  const Tables tables(*pc, golden.tables());
  const auto stage = brdf::cost::unit_stage(
      kTool, "the golden pow unit",
      [&] {
        return std::make_unique<PowRtl>([&](Vbrdf_pow& top) {
          vl::start_pow_unit(top, vl::PromImage::of_text(tables.log2),
                             vl::PromImage::of_text(tables.exp2));
        });
      },
      [&](uint32_t n, uint32_t cos) { return golden(n, cos).spec; });
  return brdf::cost::run_unit_stage(
      stage, cfg,
      "The cost sweep's configuration " + cfg.id +
          " in the Verilated RTL: the log2/exp2 pow unit " + cfg.pow_id +
          ": latency, accuracy over every cos code of every n, Verilator cycles/s.",
      argc, argv);
}
