// The tables of a Verilated brdf_pow (rtl/brdf_pow.v, docs/pow.md). Each of
// its two ROMs is a brdf_prom with no file, so at the model's first
// evaluation each asks the DPI import brdf_prom_image_file() for its image
// (verilated_block.h): a detail::ImageOffer with a chooser answers, and
// pow_rom_of_scope tells from the asking scope which ROM it is, of which
// lane ("g_lane[L]" in tb/exhaustive/brdf_pow_lanes.v; lane 0 without).
//
//   const brdf::verilated::PromImage log2 = PromImage::of_text(table_hex(...)), exp2 = ...;
//   brdf::verilated::detail::ImageOffer offer([&](const char* scope) {
//     const brdf::verilated::PowRom rom = brdf::verilated::pow_rom_of_scope(scope);
//     return rom.table == PowTable::kLog2 ? log2.path() : exp2.path();
//   });
//   model.eval();  // the first evaluation reads both
#pragma once

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "verilated_block.h"

namespace brdf::verilated {

enum class PowTable { kNone, kLog2, kExp2 };

struct PowRom {
  int lane = 0;
  PowTable table = PowTable::kNone;
};

// The instances are named log2 and exp2 in brdf_pow.v, g_lane[L] in the lanes.
inline PowRom pow_rom_of_scope(const char* scope) {
  PowRom rom;
  if (const char* at = std::strstr(scope, "g_lane[")) rom.lane = std::atoi(at + 7);
  if (std::strstr(scope, ".log2.") != nullptr)
    rom.table = PowTable::kLog2;
  else if (std::strstr(scope, ".exp2.") != nullptr)
    rom.table = PowTable::kExp2;
  return rom;
}

// One unit (not the lanes) started as start_model starts a block, its two
// ROMs given log2 and exp2. Throws unless each asked for its table.
template <typename Model>
void start_pow_unit(Model& m, const PromImage& log2, const PromImage& exp2) {
  int tables = 0;
  start_model(m, [&](const char* scope) {
    const PowRom rom = pow_rom_of_scope(scope);
    if (rom.table == PowTable::kNone) return std::string();
    ++tables;
    return rom.table == PowTable::kLog2 ? log2.path() : exp2.path();
  });
  if (tables != 2) throw std::runtime_error("the model's two ROMs did not each ask for a table");
}

}  // namespace brdf::verilated
