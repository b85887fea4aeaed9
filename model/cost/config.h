// The hardware configurations of the cost sweep (model/cost/configs.txt): the
// block's width parameters and its number of squaring stages.
#pragma once

#include <string>
#include <vector>

#include "brdf/format.h"
#include "brdf/prom.h"

namespace brdf::cost {

struct HwConfig {
  std::string id;
  int k = 0;                        // squaring stages
  int cos_frac = fmt::kCosFrac;     // cos_i: SQ1.cos_frac
  int a_word = fmt::kAWordDefault;  // the a field of the PROM word
  int a_frac = fmt::kAFracDefault;

  int cos_bits() const { return cos_frac + 2; }  // CosW: sign + 1 integer bit
  // The RTL rounds spec_o to the input's fraction bits: UQ1.cos_frac.
  int out_frac() const { return cos_frac; }
  int out_bits() const { return cos_frac + 1; }  // OutW
  int latency() const { return fmt::kLatency + k; }
  PromFormat prom_format() const { return {a_word, a_frac}; }
  // The widths the golden functions model (fixed.h: cos and output UQ1.16).
  bool golden_widths() const { return cos_frac == fmt::kCosFrac; }
  // The widths of the paper's block: k = 0 at these is the paper itself.
  bool default_widths() const {
    return cos_frac == fmt::kCosFrac && a_word == fmt::kAWordDefault &&
           a_frac == fmt::kAFracDefault;
  }
};

// Empty when the RTL and the golden PROM tables can build c; otherwise why
// not, one line naming the field.
std::string check_config(const HwConfig& c);

// The lines of a configs.txt ('#' starts a comment; blank lines are
// skipped). error: "<file>: line <n>: <field>: expected ..., got ...".
std::vector<HwConfig> parse_configs(const std::string& text, const std::string& file,
                                    std::string& error);

// The configuration named id, or nullptr.
const HwConfig* find_config(const std::vector<HwConfig>& configs, const std::string& id);

// The golden method of brdf::methods::comparison_methods() that is the
// quadratic with k squarings ("paper", "squarings_k1", ...).
std::string quadratic_method_id(int k);

}  // namespace brdf::cost
