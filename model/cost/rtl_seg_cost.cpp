// brdf-cost-rtl-<id> for a seg row of the cost sweep: the Verilated
// brdf_seg (rtl/brdf_seg.v, the segmented quadratic) with its PROM
// (seg::seg_table(), as brdf-promgen --seg writes rom/seg/seg8.hex), each
// output compared with the golden seg::seg_unit: the stage of rtl_unit.h.
//
// The configuration is compiled in: BRDF_COST_ID.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "Vbrdf_seg.h"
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
  const std::string image = brdf::pow::hex_image(table, brdf::seg::kWordBits);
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
      "The cost sweep's configuration " + cfg.id + " in the Verilated RTL: the segmented "
          "quadratic: latency, accuracy over every cos code of every n, Verilator cycles/s.",
      argc, argv);
}
