// The configuration the bit-exact engines model: the block with k squaring
// stages and its PROM image (the committed rom/a_coeffs_k<K>.hex or a user's
// own, checked against its manifest), or a log2/exp2 pow unit of
// brdf/pow_unit.h with its committed tables (docs/pow.md), or the segmented
// quadratic with its committed PROM (docs/seg.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "brdf/pow_image.h"
#include "brdf/pow_unit.h"
#include "brdf/prom_image.h"
#include "brdf/seg_image.h"

namespace brdf::render {

struct BlockConfig {
  std::string name;   // "paper", "k1" .. "k3", a pow id, "seg8", or the user's image file
  bool pow = false;   // a pow unit, not the block
  bool seg = false;   // the segmented quadratic, not the block
  int squarings = 0;  // the block's k
  // The block: the image every engine reads, and its path (the RTL's $readmemh).
  LoadedProm image;
  std::string prom_path;
  // The pow unit: its configuration, tables and the files they came from.
  pow::PowConfig pow_config{};
  pow::LoadedPowTables pow_tables;
  std::shared_ptr<const pow::PowEvaluator> pow_golden;
  // The segmented quadratic: its PROM, checked, and the file it came from.
  seg::LoadedSegTable seg_table;
  // spec is proven monotonic in cos for this configuration (the exhaustive
  // runs for the committed images, brdf-accuracy --pow for the pow units):
  // only then are fragments culled.
  bool monotonic = false;

  // Clock edges from a sample to its result in the RTL and SystemC model.
  int latency() const;
  // The golden function of the raw n_i and cos_i bits.
  uint32_t golden(uint32_t n, uint32_t cos_bits) const;
  // Its row in docs/cost/sweep.csv ("paper", "k2", "pow_lin5"); empty for
  // a user's image.
  std::string sweep_id() const;
};

// The committed image set's directory (rom/), as the build names it.
std::string rom_dir();

// The configuration the options name: a user's image (prom, its manifest
// beside it; squarings, when >= 0, must agree with it), the committed image
// of squarings k (0 when < 0), the pow unit pow_id, or (seg) the segmented
// quadratic. "" on success, else one line naming the option or file and
// what was expected.
std::string load_config(const std::string& prom, int squarings, const std::string& pow_id,
                        bool seg, BlockConfig& out);

// A name of the sheet's list (docs/render.md): "paper" or "k0" .. "k3", a
// pow id, or "seg8". "" on success, else what was expected.
std::string load_named_config(const std::string& name, BlockConfig& out);

}  // namespace brdf::render
