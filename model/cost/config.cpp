#include "config.h"

#include <cctype>
#include <sstream>
#include <stdexcept>

#include "brdf/squarings.h"

namespace brdf::cost {

namespace {

// cos_frac: the RTL's product a * (c^2 - c) has 1 + a_word + 2 cos_frac - 1
// bits and must fit the 64 bits a Verilated port or variable holds whole.
constexpr int kCosFracMin = 8;
constexpr int kCosFracMax = 20;
constexpr int kProductBitsMax = 64;

}  // namespace

const char* design_name(Design d) { return d == Design::kStream ? "stream" : "block"; }

std::string check_config(const HwConfig& c) {
  if (c.id.empty()) return "id: expected a name";
  for (const char ch : c.id)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_')
      return "id: expected letters, digits and _, got '" + c.id + "'";
  if (c.k < 0 || c.k > kMaxSquarings)
    return "squarings: expected 0.." + std::to_string(kMaxSquarings) + ", got " +
           std::to_string(c.k);
  if (c.cos_frac < kCosFracMin || c.cos_frac > kCosFracMax)
    return "cos_frac: expected " + std::to_string(kCosFracMin) + ".." +
           std::to_string(kCosFracMax) + ", got " + std::to_string(c.cos_frac);
  if (const std::string why = check_squarings_format(c.k, c.prom_format()); !why.empty())
    return why;
  if (1 + c.a_word + 2 * c.cos_frac - 1 > kProductBitsMax)
    return "a_word: the product a (c^2 - c) needs " + std::to_string(c.a_word + 2 * c.cos_frac) +
           " bits, more than " + std::to_string(kProductBitsMax);
  return {};
}

std::vector<HwConfig> parse_configs(const std::string& text, const std::string& file,
                                    std::string& error) {
  std::vector<HwConfig> out;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::istringstream fields(line);
    HwConfig c;
    std::string design, extra;
    if (!(fields >> c.id)) continue;
    const std::string where = file + ": line " + std::to_string(number) + ": ";
    if (!(fields >> c.k >> c.cos_frac >> c.a_word >> c.a_frac) || (fields >> design >> extra)) {
      error = where + "expected 'id squarings cos_frac a_word a_frac [design]', got '" + line + "'";
      return {};
    }
    if (design == "stream") {
      c.design = Design::kStream;
    } else if (!design.empty() && design != "block") {
      error = where + "design: expected block or stream, got '" + design + "'";
      return {};
    }
    if (const std::string why = check_config(c); !why.empty()) {
      error = where + why;
      return {};
    }
    if (find_config(out, c.id)) {
      error = where + "id: '" + c.id + "' is defined twice";
      return {};
    }
    if (c.design == Design::kStream && !c.default_widths()) {
      error = where + "design: brdf_stream has the default widths only (16 24 14), got " +
              std::to_string(c.cos_frac) + " " + std::to_string(c.a_word) + " " +
              std::to_string(c.a_frac);
      return {};
    }
    if (c.design != Design::kBlock && !block_of(out, c)) {
      error = where + "design: a " + design_name(c.design) +
              " row needs a block row of the same squarings and widths before it";
      return {};
    }
    out.push_back(c);
  }
  if (out.empty()) error = file + ": expected at least one configuration";
  return out;
}

const HwConfig* find_config(const std::vector<HwConfig>& configs, const std::string& id) {
  for (const HwConfig& c : configs)
    if (c.id == id) return &c;
  return nullptr;
}

const HwConfig* block_of(const std::vector<HwConfig>& configs, const HwConfig& c) {
  if (c.design == Design::kBlock) return &c;
  for (const HwConfig& b : configs)
    if (b.design == Design::kBlock && b.same_block(c)) return &b;
  return nullptr;
}

std::string quadratic_method_id(int k) {
  return k == 0 ? "paper" : "squarings_k" + std::to_string(k);
}

}  // namespace brdf::cost
