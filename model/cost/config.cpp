#include "config.h"

#include <cctype>
#include <sstream>
#include <stdexcept>

#include "brdf/cli.h"
#include "brdf/pow_unit.h"
#include "brdf/seg_unit.h"
#include "brdf/squarings.h"

namespace brdf::cost {

namespace {

// cos_frac: the RTL's product a * (c^2 - c) has 1 + a_word + 2 cos_frac - 1
// bits and must fit the 64 bits a Verilated port or variable holds whole.
constexpr int kCosFracMin = 8;
constexpr int kCosFracMax = 20;
constexpr int kProductBitsMax = 64;

}  // namespace

const char* design_name(Design d) {
  switch (d) {
    case Design::kStream:
      return "stream";
    case Design::kPow:
      return "pow";
    case Design::kSeg:
      return "seg";
    case Design::kBlock:
      break;
  }
  return "block";
}

int HwConfig::latency() const {
  if (design == Design::kPow) {
    const pow::PowConfig* p = pow::find_pow_config(pow_id);
    return p ? p->latency : 0;
  }
  if (design == Design::kSeg) return seg::kLatency;
  // The project's one definition of latency (format.h); a stream row's
  // registered source port (OutReg = 1) adds one edge to its block's.
  return fmt::latency(k, pipeline) + (design == Design::kStream && out_reg ? 1 : 0);
}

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
  if (c.pipeline < 0 || c.pipeline > kPipelineMax)
    return "pipeline: expected 0.." + std::to_string(kPipelineMax) + ", got " +
           std::to_string(c.pipeline);
  if (c.pipeline != 0 && c.design == Design::kPow)
    return "pipeline: a parameter of brdf_block and brdf_stream, not of the pow unit";
  if (c.pipeline != 0 && c.design == Design::kSeg)
    return "pipeline: a parameter of brdf_block and brdf_stream, not of the segmented quadratic";
  if (c.pipeline != 0 && (c.cos_frac != fmt::kCosFrac || c.a_word != fmt::kAWordDefault ||
                          c.a_frac != fmt::kAFracDefault))
    return "pipeline: the pipelined block has the default widths only (16 24 14)";
  if (c.out_reg && c.design != Design::kStream)
    return "outreg: a parameter of brdf_stream, for a stream row only";
  return {};
}

namespace {

constexpr const char* kBlockLine =
    "expected 'id squarings cos_frac a_word a_frac [design] [pipeline=P] [outreg=0|1]'";

// One key=value of a block or stream line into c: empty, or what was
// expected. seen: the keys given so far on the line.
std::string read_key(const std::string& token, HwConfig& c, std::string& seen) {
  const size_t eq = token.find('=');
  const std::string key = token.substr(0, eq), value = token.substr(eq + 1);
  if (key != "pipeline" && key != "outreg")
    return "key: expected pipeline=P or outreg=0|1, got '" + token + "'";
  if (seen.find(" " + key + " ") != std::string::npos) return key + ": given twice";
  seen += " " + key + " ";
  if (key == "pipeline") {
    const auto p = cli::parse_unsigned(value, kPipelineMax);
    if (!p)
      return "pipeline: expected 0.." + std::to_string(kPipelineMax) + ", got '" + value + "'";
    c.pipeline = static_cast<int>(*p);
    return {};
  }
  const auto r = cli::parse_unsigned(value, 1);
  if (!r) return "outreg: expected 0 or 1, got '" + value + "'";
  c.out_reg = *r == 1;
  return {};
}

// The fields of one line after its id into c: empty, or what was expected.
std::string read_fields(std::istringstream& fields, const std::string& line, HwConfig& c) {
  std::string second, extra;
  // The second field names a pow or seg row.
  if (!(std::istringstream(line) >> second >> second)) second.clear();
  if (second == "seg") {
    if (!(fields >> second) || (fields >> extra)) return "expected 'id seg', got '" + line + "'";
    c.design = Design::kSeg;
    return {};
  }
  if (second == "pow") {
    if (!(fields >> second >> c.pow_id) || (fields >> extra))
      return "expected 'id pow POW_ID', got '" + line + "'";
    c.design = Design::kPow;
    if (!pow::find_pow_config(c.pow_id)) {
      std::string ids;
      for (const pow::PowConfig& p : pow::pow_configs())
        ids += (ids.empty() ? "" : ", ") + std::string(p.id);
      return "POW_ID: expected one of " + ids + ", got '" + c.pow_id + "'";
    }
    return {};
  }
  if (!(fields >> c.k >> c.cos_frac >> c.a_word >> c.a_frac))
    return std::string(kBlockLine) + ", got '" + line + "'";
  // Then the design, if given, then the keys.
  std::string token, seen;
  for (bool first = true; fields >> token; first = false) {
    if (token.find('=') != std::string::npos) {
      if (const std::string why = read_key(token, c, seen); !why.empty()) return why;
    } else if (!first || !seen.empty()) {
      return std::string(kBlockLine) + ", got '" + line + "'";
    } else if (token == "stream") {
      c.design = Design::kStream;
    } else if (token != "block") {
      return "design: expected block or stream, got '" + token + "'";
    }
  }
  return {};
}

}  // namespace

std::vector<HwConfig> parse_configs(const std::string& text, const std::string& file,
                                    std::string& error) {
  std::vector<HwConfig> out;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::istringstream fields(line);
    HwConfig c;
    if (!(fields >> c.id)) continue;
    const std::string where = file + ": line " + std::to_string(number) + ": ";
    std::string why = read_fields(fields, line, c);
    if (why.empty()) why = check_config(c);
    if (why.empty() && find_config(out, c.id)) why = "id: '" + c.id + "' is defined twice";
    if (why.empty() && c.design == Design::kStream && !c.default_widths())
      why = "design: brdf_stream has the default widths only (" + std::to_string(fmt::kCosFrac) +
            " " + std::to_string(fmt::kAWordDefault) + " " + std::to_string(fmt::kAFracDefault) +
            "), got " + std::to_string(c.cos_frac) + " " + std::to_string(c.a_word) + " " +
            std::to_string(c.a_frac);
    if (why.empty() && c.design == Design::kStream && !block_of(out, c))
      why = "design: a stream row needs a block row of the same squarings, widths and pipeline "
            "before it";
    if (why.empty() && c.design != Design::kBlock && out.empty())
      why = "design: the first configuration must be a block";
    if (!why.empty()) {
      error = where + why;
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
