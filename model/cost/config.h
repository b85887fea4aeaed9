// The hardware configurations of the cost sweep (model/cost/configs.txt): the
// block's width parameters, its number of squaring stages, and the design
// placed and routed: the block alone, the block in its stream wrapper, the
// rival, the log2/exp2 pow unit (rtl/brdf_pow.v) of one precision, or the
// segmented quadratic (rtl/brdf_seg.v).
#pragma once

#include <string>
#include <vector>

#include "brdf/format.h"
#include "brdf/prom.h"

namespace brdf::cost {

// What a configuration places and routes. A stream row has no RTL run of
// its own: the wrapper passes the block's results bit for bit (the stream
// lockstep and the formal scoreboard prove it), so its accuracy and latency
// are those of the block row of the same widths.
// A pow row is the log2/exp2 unit of brdf::pow::pow_configs() named pow_id,
// with the block's ports and its own latency: a rival on the same fronts.
// A seg row is the segmented quadratic of brdf/seg_unit.h (its one
// configuration, seg::kConfigId's PROM), also with the block's ports and
// its own latency: a third family on the fronts.
enum class Design { kBlock, kStream, kPow, kSeg };
const char* design_name(Design d);  // "block", "stream", "pow", "seg"

struct HwConfig {
  std::string id;
  int k = 0;                        // squaring stages
  int cos_frac = fmt::kCosFrac;     // cos_i: SQ1.cos_frac
  int a_word = fmt::kAWordDefault;  // the a field of the PROM word
  int a_frac = fmt::kAFracDefault;
  Design design = Design::kBlock;
  std::string pow_id;  // kPow: the pow unit's configuration
  // brdf_block's Pipeline (a stream row: the wrapper's own, which hands it
  // to its block); 0 is the block without it. Key pipeline=P.
  int pipeline = 0;
  bool out_reg = false;  // brdf_stream's OutReg, stream rows only; key outreg=0|1

  int cos_bits() const { return cos_frac + 2; }  // CosW: sign + 1 integer bit
  // The RTL rounds spec_o to the input's fraction bits: UQ1.cos_frac.
  int out_frac() const { return cos_frac; }
  int out_bits() const { return cos_frac + 1; }  // OutW
  int latency() const;
  PromFormat prom_format() const { return {a_word, a_frac}; }
  // The widths the golden functions model (fixed.h: cos and output UQ1.16).
  bool golden_widths() const { return cos_frac == fmt::kCosFrac; }
  // The widths of the paper's block: k = 0 at these is the paper itself.
  bool default_widths() const {
    return cos_frac == fmt::kCosFrac && a_word == fmt::kAWordDefault &&
           a_frac == fmt::kAFracDefault;
  }
  bool same_block(const HwConfig& o) const {
    return k == o.k && cos_frac == o.cos_frac && a_word == o.a_word && a_frac == o.a_frac &&
           pipeline == o.pipeline;
  }
  // The same design with the same parameters (the id aside).
  bool same_design(const HwConfig& o) const {
    return same_block(o) && design == o.design && pow_id == o.pow_id && out_reg == o.out_reg;
  }
};

// The largest pipeline=P a configuration takes: brdf_block's Pipeline.
constexpr int kPipelineMax = fmt::kMaxPipeline;

// Empty when the RTL and the golden PROM tables can build c; otherwise why
// not, one line naming the field.
std::string check_config(const HwConfig& c);

// The lines of a configs.txt ('#' starts a comment; blank lines are
// skipped): "id squarings cos_frac a_word a_frac [design] [pipeline=P]
// [outreg=0|1]", design block (the default) or stream, outreg on a stream
// row only; or "id pow POW_ID" for the pow unit of that configuration (k 0,
// the default widths); or "id seg" for the segmented quadratic (k 0, the
// default widths). The first must be a block, and every stream row
// needs a block row of the same widths and pipeline before it. error:
// "<file>: line <n>: <field>: expected ..., got ...".
std::vector<HwConfig> parse_configs(const std::string& text, const std::string& file,
                                    std::string& error);

// The configuration named id, or nullptr.
const HwConfig* find_config(const std::vector<HwConfig>& configs, const std::string& id);

// The first block row with c's widths and pipeline (c itself for a block),
// or nullptr.
const HwConfig* block_of(const std::vector<HwConfig>& configs, const HwConfig& c);

// The golden method of brdf::methods::comparison_methods() that is the
// quadratic with k squarings ("paper", "squarings_k1", ...).
std::string quadratic_method_id(int k);

}  // namespace brdf::cost
