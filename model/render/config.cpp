#include "config.h"

#include "brdf/datapath.h"
#include "brdf/fixed.h"
#include "brdf/format.h"
#include "brdf/pow_image.h"
#include "brdf/squarings.h"

namespace brdf::render {
namespace {

std::string committed_prom(int k) { return rom_dir() + "/" + prom_basename(k) + ".hex"; }

std::string config_name(int k) { return k == 0 ? "paper" : "k" + std::to_string(k); }

// The block's image, checked: its manifest, and the widths the RTL is
// Verilated with (format.h).
std::string load_block(const std::string& path, const std::string& option, BlockConfig& out) {
  out.pow = false;
  out.prom_path = path;
  out.image = load_checked_prom(path);
  if (!out.image.error.empty()) return option + out.image.error;
  if (out.image.format.word_bits != fmt::kAWordDefault ||
      out.image.format.frac_bits != fmt::kAFracDefault)
    return option + path + ": word_bits " + std::to_string(out.image.format.word_bits) +
           ", frac_bits " + std::to_string(out.image.format.frac_bits) + "; expected " +
           std::to_string(fmt::kAWordDefault) + " and " + std::to_string(fmt::kAFracDefault) +
           " (the widths the RTL is built with)";
  out.squarings = out.image.squarings;
  return "";
}

std::string load_pow(const std::string& id, BlockConfig& out) {
  const pow::PowConfig* cfg = pow::find_pow_config(id);
  if (!cfg) {
    std::string ids;
    for (const pow::PowConfig& c : pow::pow_configs())
      ids += std::string(ids.empty() ? "" : ", ") + c.id;
    return "--pow " + id + ": no such configuration; expected one of " + ids;
  }
  out.pow = true;
  out.name = id;
  out.pow_config = *cfg;
  out.pow_tables = pow::load_checked_pow_tables(*cfg, rom_dir() + "/pow");
  if (!out.pow_tables.error.empty()) return "--pow " + id + ": " + out.pow_tables.error;
  const pow::PowTables want = pow::pow_tables(*cfg);
  if (out.pow_tables.tables.log2 != want.log2 || out.pow_tables.tables.exp2 != want.exp2)
    return "--pow " + id + ": " + out.pow_tables.log2_path +
           ": the tables differ from pow_tables(" + id + ")";
  out.pow_golden = std::make_shared<pow::PowEvaluator>(*cfg, out.pow_tables.tables);
  out.monotonic = true;  // docs/pow.md: proven for every n by brdf-accuracy --pow
  return "";
}

std::string load_seg(BlockConfig& out) {
  out.seg = true;
  out.name = seg::kConfigId;
  out.seg_table = seg::load_checked_seg_table(rom_dir() + "/seg");
  if (!out.seg_table.error.empty()) return "--seg: " + out.seg_table.error;
  if (out.seg_table.words != seg::seg_table())
    return "--seg: " + out.seg_table.path + ": the PROM differs from seg_table()";
  out.monotonic = true;  // docs/seg.md: by construction, and every code of every n
  return "";
}

}  // namespace

std::string rom_dir() { return BRDF_RENDER_ROM_DIR; }

int BlockConfig::latency() const {
  if (pow) return find_datapath("pow").configuration(pow_config.id).latency;
  if (seg) return find_datapath("seg").configuration(seg::kConfigId).latency;
  return find_datapath("block").configuration(block_configuration(squarings, 0)).latency;
}

uint32_t BlockConfig::golden(uint32_t n, uint32_t cos_bits) const {
  if (pow) return (*pow_golden)(n, cos_bits).spec;
  if (seg) return seg::seg_unit(seg_table.words, n, cos_bits).spec;
  return fixed::spec_squarings(squarings, image.words[n], cos_bits, image.format.word_bits,
                               image.format.frac_bits);
}

std::string BlockConfig::sweep_id() const {
  if (pow) return std::string("pow_") + pow_config.id;
  if (seg) return seg::kConfigId;
  return prom_path == committed_prom(squarings) ? config_name(squarings) : "";
}

std::string load_config(const std::string& prom, int squarings, const std::string& pow_id,
                        bool seg, BlockConfig& out) {
  if (seg) {
    if (!prom.empty() || squarings >= 0 || !pow_id.empty())
      return "--seg: the segmented quadratic has its own PROM and no squarings (--prom, "
             "--squarings, --pow)";
    return load_seg(out);
  }
  if (!pow_id.empty()) {
    if (!prom.empty() || squarings >= 0)
      return "--pow " + pow_id +
             ": a pow unit has no PROM image and no squarings (--prom, "
             "--squarings)";
    return load_pow(pow_id, out);
  }
  if (prom.empty()) {
    const int k = squarings < 0 ? 0 : squarings;
    out.name = config_name(k);
    out.monotonic = true;  // the exhaustive runs: every code of every n, every k
    return load_block(committed_prom(k), "", out);
  }
  if (const std::string why = load_block(prom, "--prom ", out); !why.empty()) return why;
  if (squarings >= 0 && squarings != out.squarings)
    return "--prom " + prom + ": its manifest says squarings " + std::to_string(out.squarings) +
           "; --squarings " + std::to_string(squarings) + " expected the same";
  out.name = prom;
  // Proven monotonic only as the committed image of its k.
  const LoadedProm committed = load_checked_prom(committed_prom(out.squarings));
  out.monotonic = committed.error.empty() && committed.words == out.image.words;
  return "";
}

std::string load_named_config(const std::string& name, BlockConfig& out) {
  for (int k = 0; k <= fmt::kMaxSquarings; ++k)
    if (name == config_name(k) || name == "k" + std::to_string(k))
      return load_config("", k, "", false, out);
  if (pow::find_pow_config(name)) return load_config("", -1, name, false, out);
  if (name == seg::kConfigId) return load_config("", -1, "", true, out);
  std::string ids = "paper, k1, k2, k3";
  for (const pow::PowConfig& c : pow::pow_configs()) ids += std::string(", ") + c.id;
  ids += std::string(", ") + seg::kConfigId;
  return "--compare: no configuration '" + name + "'; expected " + ids;
}

}  // namespace brdf::render
