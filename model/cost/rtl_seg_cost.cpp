// brdf-cost-rtl-<id> for a seg row of the cost sweep: the Verilated
// brdf_seg (rtl/brdf_seg.v, the segmented quadratic) with its PROM
// (seg::seg_table(), as brdf-promgen --seg writes rom/seg/seg8.hex), each
// output compared with the golden seg::seg_unit: the stage of rtl_unit.h.
//
// The configuration is compiled in: BRDF_COST_ID.
#include <climits>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "Vbrdf_seg.h"
#include "brdf/cli.h"
#include "brdf/pow_image.h"
#include "brdf/seg_unit.h"
#include "brdf/verilated_block.h"
#include "config.h"
#include "rtl_unit.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // in order when stdout is a pipe
  brdf::cost::HwConfig cfg;
  cfg.id = BRDF_COST_ID;
  cfg.design = brdf::cost::Design::kSeg;
  const std::vector<uint64_t> table = brdf::seg::seg_table();
  // Every model reads an image of its own: a PromImage is a pipe, read once.
  // --fault-prom flips a bit of the RTL's image only, not of the golden's.
  std::string image = brdf::pow::hex_image(table, brdf::seg::kWordBits), fault;
  brdf::cost::StageExtras extras;
  extras.add = [&](brdf::cli::App& app) {
    app.add_option("--fault-prom", fault, "flip bit BIT of the RTL's PROM word ADDR (ADDR:BIT)");
  };
  extras.check = [&]() -> std::string {
    if (fault.empty()) return {};
    const auto f = brdf::cli::parse_unsigned_pair(fault, ':', INT32_MAX);
    if (!f || f->first >= table.size() || f->second >= static_cast<uint64_t>(brdf::seg::kWordBits))
      return "--fault-prom: expected ADDR:BIT, ADDR 0.." + std::to_string(table.size() - 1) +
             ", BIT 0.." + std::to_string(brdf::seg::kWordBits - 1) + ", got '" + fault + "'";
    std::vector<uint64_t> faulty = table;
    faulty[f->first] ^= uint64_t{1} << f->second;
    image = brdf::pow::hex_image(faulty, brdf::seg::kWordBits);
    return {};
  };
  const auto start = [&](Vbrdf_seg& top) {
    const auto prom = brdf::verilated::PromImage::of_text(image);
    if (brdf::verilated::start_model(top, [&](const char*) { return prom.path(); }) != 1)
      throw std::runtime_error("the model's PROM did not ask for its image");
  };
  const auto stage = brdf::cost::unit_stage(
      std::string("brdf-cost-rtl-") + BRDF_COST_ID, "the golden seg::seg_unit",
      [&] { return std::make_unique<brdf::cost::UnitRtl<Vbrdf_seg>>(start); },
      [&](uint32_t n, uint32_t cos) { return brdf::seg::seg_unit(table, n, cos).spec; });
  return brdf::cost::run_unit_stage(
      stage, cfg,
      "The cost sweep's configuration " + cfg.id +
          " in the Verilated RTL: the segmented "
          "quadratic: latency, accuracy over every cos code of every n, Verilator cycles/s.",
      argc, argv, extras);
}
