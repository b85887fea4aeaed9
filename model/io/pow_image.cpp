#include "brdf/pow_image.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "brdf/prom_image.h"

namespace brdf::pow {
namespace {

using ordered_json = nlohmann::ordered_json;

int hex_digits(int bits) { return (bits + 3) / 4; }

std::string hex_word(uint64_t value, int digits) {
  std::string out(static_cast<size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i, value >>= 4) out[i] = "0123456789abcdef"[value & 0xf];
  return out;
}

std::string log2_name(const PowConfig& c) { return std::string(c.id) + "_log2.hex"; }
std::string exp2_name(const PowConfig& c) { return std::string(c.id) + "_exp2.hex"; }
std::string manifest_name(const PowConfig& c) { return std::string(c.id) + ".json"; }

// The RTL's parameters of brdf_pow, by name.
ordered_json rtl_parameters(const PowConfig& c) {
  ordered_json p;
  p["Degree"] = c.degree;
  p["Log2Index"] = c.log2_index;
  p["Log2Frac"] = c.log2_frac;
  p["Exp2InFrac"] = c.exp2_in_frac;
  p["Exp2Index"] = c.exp2_index;
  p["Exp2Frac"] = c.exp2_frac;
  return p;
}

ordered_json table_entry(const TableFields& tf, const std::string& name, const std::string& text,
                         const char* function) {
  ordered_json t;
  t["file"] = name;
  t["function"] = function;
  t["depth"] = tf.depth();
  t["word_bits"] = tf.word_bits();
  t["index_bits"] = tf.index;
  t["rem_bits"] = tf.rem;
  t["frac_bits"] = tf.frac;
  ordered_json fields;
  fields["c0"] = std::to_string(tf.c0_bits - 1) + ":0";
  fields["c1"] = std::to_string(tf.c0_bits + tf.c1_bits - 1) + ":" + std::to_string(tf.c0_bits);
  if (tf.c2_bits > 0)
    fields["c2"] = std::to_string(tf.word_bits() - 1) + ":" +
                   std::to_string(tf.c0_bits + tf.c1_bits) +
                   " (magnitude of a negative coefficient)";
  t["fields"] = fields;
  t["bytes"] = text.size();
  t["sha256"] = sha256_hex(text);
  return t;
}

}  // namespace

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string parse_hex_image(const std::string& path, const std::string& text, int word_bits,
                            size_t depth, const char* per_line, std::vector<uint64_t>& words) {
  words.clear();
  size_t line_no = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos)
      return path + ": line " + std::to_string(line_no + 1) + ": no final newline";
    const std::string line = text.substr(start, end - start);
    ++line_no;
    if (line.size() != static_cast<size_t>(hex_digits(word_bits)) ||
        line.find_first_not_of("0123456789abcdef") != std::string::npos)
      return path + ": line " + std::to_string(line_no) + ": expected " +
             std::to_string(hex_digits(word_bits)) + " lowercase hex digits, got '" + line +
             "'";
    const uint64_t w = std::stoull(line, nullptr, 16);
    if (word_bits < 64 && (w >> word_bits) != 0)
      return path + ": line " + std::to_string(line_no) + ": word " + line + " wider than " +
             std::to_string(word_bits) + " bits";
    words.push_back(w);
    start = end + 1;
  }
  if (words.size() != depth)
    return path + ": " + std::to_string(words.size()) + " lines; expected exactly " +
           std::to_string(depth) + " (" + per_line + ")";
  return {};
}

std::string hex_image(const std::vector<uint64_t>& words, int word_bits) {
  std::string out;
  for (uint64_t w : words) out += hex_word(w, hex_digits(word_bits)) + "\n";
  return out;
}

std::string table_hex(const TableFields& tf, const std::vector<uint64_t>& words) {
  return hex_image(words, tf.word_bits());
}

std::vector<std::pair<std::string, std::string>> pow_image_set(const PowConfig& cfg) {
  const PowTables t = pow_tables(cfg);
  const TableFields lf = log2_fields(cfg), ef = exp2_fields(cfg);
  std::string log2 = table_hex(lf, t.log2), exp2 = table_hex(ef, t.exp2);
  ordered_json m;
  m["description"] =
      "Tables of the log2/exp2 pow unit (rtl/brdf_pow.v), configuration " + std::string(cfg.id) +
      ": segments of log2(1 + x) and 1 - 2^(-x) on [0, 1), interpolated with degree " +
      std::to_string(cfg.degree);
  m["generator"] = "brdf-promgen --pow (model/tools/promgen.cpp) from model/golden/brdf/pow_unit.h";
  m["config"] = cfg.id;
  m["rtl_parameters"] = rtl_parameters(cfg);
  m["latency"] = cfg.latency;
  m["rounding"] =
      "c0[i] = round(F(i / 2^S) * 2^F), c2 = round(-2 (F(x_i) - 2 F(x_i + h/2) + F(x_i+1)) * 2^F), "
      "c1 = c0[i+1] - c0[i] + c2, c0[2^S] = F(1) * 2^F exactly; to nearest, ties away from zero";
  m["log2"] = table_entry(lf, log2_name(cfg), log2, "log2(1 + x)");
  m["exp2"] = table_entry(ef, exp2_name(cfg), exp2, "1 - 2^(-x)");
  return {{log2_name(cfg), std::move(log2)},
          {exp2_name(cfg), std::move(exp2)},
          {manifest_name(cfg), m.dump(2) + "\n"}};
}

std::string pow_config_index(const std::vector<PowConfig>& configs) {
  std::string out;
  for (const PowConfig& c : configs) out += std::string(c.id) + "\n";
  return out;
}

LoadedPowTables load_checked_pow_tables(const PowConfig& cfg, const std::string& dir) {
  LoadedPowTables r;
  const std::string mpath = dir + "/" + manifest_name(cfg);
  r.log2_path = dir + "/" + log2_name(cfg);
  r.exp2_path = dir + "/" + exp2_name(cfg);
  const std::optional<std::string> mtext = read_file(mpath);
  if (!mtext) {
    r.error = mpath + ": cannot read (" + std::strerror(errno) + "); expected the tables' manifest";
    return r;
  }
  const ordered_json m = ordered_json::parse(*mtext, nullptr, false);
  if (m.is_discarded() || !m.is_object()) {
    r.error = mpath + ": expected a JSON object";
    return r;
  }
  if (!m.contains("config") || m["config"] != cfg.id) {
    r.error = mpath + ": field config: expected \"" + std::string(cfg.id) + "\"";
    return r;
  }
  if (!m.contains("rtl_parameters") || m["rtl_parameters"] != rtl_parameters(cfg)) {
    r.error = mpath + ": field rtl_parameters: expected " + rtl_parameters(cfg).dump();
    return r;
  }
  const struct {
    const char* key;
    const std::string& path;
    TableFields tf;
    std::vector<uint64_t>& words;
  } tables[] = {{"log2", r.log2_path, log2_fields(cfg), r.tables.log2},
                {"exp2", r.exp2_path, exp2_fields(cfg), r.tables.exp2}};
  for (const auto& [key, path, tf, words] : tables) {
    const std::optional<std::string> text = read_file(path);
    if (!text) {
      r.error = path + ": cannot read (" + std::strerror(errno) + "); expected the " + key +
                " table's $readmemh image";
      return r;
    }
    if (std::string why = parse_hex_image(path, *text, tf.word_bits(), tf.depth(),
                                          "one word per segment", words);
        !why.empty()) {
      r.error = std::move(why);
      return r;
    }
    const std::string got = sha256_hex(*text);
    if (!m.contains(key) || !m[key].is_object() || !m[key].contains("sha256") ||
        m[key]["sha256"] != got) {
      r.error = path + ": SHA-256 " + got + " differs from " + key + ".sha256 in " + mpath;
      return r;
    }
  }
  return r;
}

}  // namespace brdf::pow
